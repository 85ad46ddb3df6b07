#include "viewport/residual_legend.h"

#include "viewport/osg_shapes.h"

#include <QLinearGradient>
#include <QLocale>
#include <QPainter>

namespace nss::gui {

ResidualLegend::ResidualLegend(QWidget* parent) : QWidget(parent)
{
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setFixedSize(230, 46);
    setAccessibleName(tr("Residual colours"));
}

void ResidualLegend::setThresholds(double translationMm, double rotationDeg)
{
    mMm = translationMm, mDeg = rotationDeg;
    setToolTip(text());
    update();
}

QString ResidualLegend::text() const
{
    return tr("Demonstrated poses: green on the nullspace, red at %1 mm / %2° from it or more")
        .arg(QLocale().toString(mMm, 'g', 3), QLocale().toString(mDeg, 'g', 3));
}

void ResidualLegend::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 24, 30, 200));
    p.drawRoundedRect(rect(), 5, 5);
    const QRect bar(10, 8, width() - 20, 10);
    QLinearGradient g(bar.topLeft(), bar.topRight());
    for (int k = 0; k <= 10; ++k) {  // the view's own colour map
        const osg::Vec4 c = shapes::residualColour(k / 10.0);
        g.setColorAt(k / 10.0, QColor::fromRgbF(double(c.r()), double(c.g()), double(c.b())));
    }
    p.fillRect(bar, g);
    p.setPen(QColor(230, 230, 230));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    const QRect labels(10, 20, width() - 20, height() - 22);
    p.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, tr("on the set"));
    p.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, tr("%1 mm / %2°").arg(QLocale().toString(mMm, 'g', 3), QLocale().toString(mDeg, 'g', 3)));
}

} // namespace nss::gui
