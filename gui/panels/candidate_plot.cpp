#include "panels/candidate_plot.h"

#include <QHelpEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

namespace nss::gui {

CandidatePlot::CandidatePlot(QWidget* parent) : QWidget(parent)
{
    setMinimumHeight(140);
    setCursor(Qt::PointingHandCursor);
}

void CandidatePlot::setBars(std::vector<Bar> bars, double required)
{
    mBars = std::move(bars);
    mRequired = required;
    update();
}

QRectF CandidatePlot::plotArea() const
{
    const QFontMetrics fm = fontMetrics();
    const double left = fm.horizontalAdvance(QLocale().toString(100) + QLocale().percent()) + 8;
    return QRectF(left, fm.height() + 4, width() - left - 6, height() - 2.5 * fm.height() - 10);
}

QRectF CandidatePlot::barRect(size_t i) const
{
    const QRectF a = plotArea();
    const double w = a.width() / double(std::max<size_t>(1, mBars.size()));
    const double h = mBars[i].inlierShare * a.height();
    return QRectF(a.left() + double(i) * w + 1, a.bottom() - h, std::max(1.0, w - 2), h);
}

int CandidatePlot::barAt(const QPointF& at) const
{
    const QRectF a = plotArea();
    if (mBars.empty() || at.x() < a.left() || at.x() >= a.right() || at.y() < a.top() - 4 || at.y() > a.bottom() + 4) return -1;
    return std::min(int(mBars.size()) - 1, int((at.x() - a.left()) / (a.width() / double(mBars.size()))));
}

QString CandidatePlot::describe(int bar) const
{
    if (bar < 0 || bar >= int(mBars.size())) return {};
    const Bar& b = mBars[size_t(bar)];
    const QString share = QLocale().toString(100 * b.inlierShare, 'f', 1) + QLocale().percent();
    const QString verdict = b.chosen ? tr("chosen") : b.accepted ? tr("accepted, not the simplest") : tr("explains too few poses");
    return tr("%1, %2 DoF: %3 of the poses explained (%4)").arg(b.name).arg(b.dof).arg(share, verdict);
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
    const QRectF a = plotArea();
    const QFontMetrics fm = fontMetrics();
    const QColor text = palette().color(QPalette::Text), faint = palette().color(QPalette::Mid);
    // The share axis: 0, 50 and 100%.
    for (int pct : {0, 50, 100}) {
        const double y = a.bottom() - pct / 100.0 * a.height();
        p.setPen(QPen(faint, 0.5));
        p.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
        p.setPen(text);
        p.drawText(QRectF(0, y - fm.height() / 2.0, a.left() - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QLocale().toString(pct) + QLocale().percent());
    }
    for (size_t i = 0; i < mBars.size(); ++i) {
        const Bar& b = mBars[i];
        const QColor c = b.chosen ? QColor(70, 140, 255) : b.accepted ? QColor(90, 170, 110) : QColor(150, 150, 150);
        p.fillRect(barRect(i), c);
    }
    // The DoF under each group of bars.
    p.setPen(text);
    for (size_t i = 0; i < mBars.size();) {
        size_t j = i;
        while (j < mBars.size() && mBars[j].dof == mBars[i].dof) ++j;
        const QRectF first = barRect(i), last = barRect(j - 1);
        p.drawText(QRectF(first.left(), a.bottom() + 2, last.right() - first.left(), fm.height()), Qt::AlignCenter,
                   QString::number(mBars[i].dof));
        i = j;
    }
    p.drawText(QRectF(a.left(), a.bottom() + 2 + fm.height(), a.width(), fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
               tr("DoF of %n candidate(s)", "", int(mBars.size())));
    // The required share: a model must reach this line to be accepted.
    const double y = a.bottom() - mRequired * a.height();
    p.setPen(QPen(QColor(220, 80, 60), 1.5, Qt::DashLine));
    p.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
    p.setPen(QColor(220, 80, 60));
    p.drawText(QRectF(a.left(), a.bottom() + 2 + fm.height(), a.width(), fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               tr("required: %1").arg(QLocale().toString(100 * mRequired, 'f', 0) + QLocale().percent()));
    // The chosen model named above its bar (kept inside the plot).
    for (size_t i = 0; i < mBars.size(); ++i) {
        if (!mBars[i].chosen) continue;
        const QRectF r = barRect(i);
        const double w = fm.horizontalAdvance(mBars[i].name) + 6;
        const double x = std::clamp(r.center().x() - w / 2, 0.0, double(width()) - w);
        p.setPen(QColor(70, 140, 255));
        p.drawText(QRectF(x, std::max(0.0, r.top() - fm.height() - 2), w, fm.height()), Qt::AlignCenter, mBars[i].name);
    }
}

void CandidatePlot::mouseReleaseEvent(QMouseEvent* e)
{
    const int bar = barAt(e->localPos());
    if (e->button() == Qt::LeftButton && bar >= 0) emit barClicked(bar);
}

bool CandidatePlot::event(QEvent* e)
{
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const QString text = describe(barAt(help->pos()));
        if (text.isEmpty()) QToolTip::hideText();
        else QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(e);
}

} // namespace nss::gui
