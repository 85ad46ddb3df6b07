#include "panels/candidate_plot.h"

#include <QPainter>

namespace nss::gui {

CandidatePlot::CandidatePlot(QWidget* parent) : QWidget(parent) { setMinimumHeight(120); }

void CandidatePlot::setBars(std::vector<Bar> bars, double required)
{
    mBars = std::move(bars);
    mRequired = required;
    update();
}

void CandidatePlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    if (mBars.empty()) {
        p.setPen(palette().color(QPalette::Disabled, QPalette::Text));
        p.drawText(rect(), Qt::AlignCenter, tr("No fit yet"));
        return;
    }
    const int left = 8, right = width() - 8, top = 6, bottom = height() - 18;
    const double w = double(right - left) / double(mBars.size());
    for (size_t i = 0; i < mBars.size(); ++i) {
        const Bar& b = mBars[i];
        const double h = b.inlierShare * (bottom - top);
        QRectF r(left + i * w + 1, bottom - h, std::max(1.0, w - 2), h);
        QColor c = b.chosen ? QColor(70, 140, 255) : b.accepted ? QColor(90, 170, 110) : QColor(150, 150, 150);
        p.fillRect(r, c);
    }
    // The required share: a model must reach this line to be accepted.
    const double y = bottom - mRequired * (bottom - top);
    p.setPen(QPen(QColor(220, 80, 60), 1.5, Qt::DashLine));
    p.drawLine(QPointF(left, y), QPointF(right, y));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRect(left, bottom + 2, right - left, 16), Qt::AlignLeft | Qt::AlignVCenter,
               tr("%n candidate(s), by DoF", "", int(mBars.size())));
    p.drawText(QRect(left, bottom + 2, right - left, 16), Qt::AlignRight | Qt::AlignVCenter,
               tr("required: %1%").arg(100 * mRequired, 0, 'f', 0));
}

} // namespace nss::gui
