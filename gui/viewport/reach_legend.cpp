#include "viewport/reach_legend.h"

#include "panels/locale_text.h"
#include "viewport/reach_colours.h"

#include <QPainter>

#include <algorithm>

namespace nss::gui {
namespace {

// A share as the legend writes it: one decimal under 10% (0.4%), none above (74%).
QString shareText(long count, long of)
{
    const double share = of ? double(count) / double(of) : 0.0;
    return percent(share, share > 0 && share < 0.1 ? 1 : 0);
}

} // namespace

ReachLegend::ReachLegend(QWidget* parent) : QWidget(parent)
{
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAccessibleName(tr("Reach map colours"));
    setFixedSize(250, 104);
}

void placeReachLegend(ReachLegend* legend, QWidget* view)
{
    legend->setFixedWidth(std::clamp(view->width() - 20, 120, 250));
    legend->move(view->width() - legend->width() - 10, 10);
}

QString ReachLegend::verdictText(Reach r)
{
    switch (r) {
    case Reach::Reached: return tr("reached");
    case Reach::OutOfReach: return tr("out of reach");
    case Reach::JointLimits: return tr("joint limits");
    case Reach::Collision: return tr("collision");
    }
    return {};
}

void ReachLegend::setMap(const ReachMap& map, const QString& robot)
{
    for (Reach r : {Reach::Reached, Reach::OutOfReach, Reach::JointLimits, Reach::Collision}) mCounts[size_t(r)] = map.count(r);
    mJudged = long(map.judged);
    mTotal = long(map.points.size());
    mRobot = robot;
    setToolTip(text());
    update();
}

QString ReachLegend::text() const
{
    QStringList parts;
    for (Reach r : {Reach::Reached, Reach::OutOfReach, Reach::JointLimits, Reach::Collision})
        parts << tr("%1 %2").arg(verdictText(r), shareText(mCounts[size_t(r)], mJudged));
    const QString judged = mJudged < mTotal ? tr("%1 of %2 poses judged").arg(decimal(double(mJudged), 0), decimal(double(mTotal), 0))
                                            : tr("%1 poses").arg(decimal(double(mTotal), 0));
    return tr("Reach map (%1, %2): %3").arg(mRobot, judged, parts.join(QStringLiteral(", ")));
}

void ReachLegend::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 24, 30, 200));
    p.drawRoundedRect(rect(), 5, 5);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    const int line = (height() - 12) / 5;
    p.setPen(QColor(230, 230, 230));
    const QString judged = mJudged < mTotal ? tr("Reach: %1 of %2 poses judged").arg(decimal(double(mJudged), 0), decimal(double(mTotal), 0))
                                            : tr("Reach: %1 poses").arg(decimal(double(mTotal), 0));
    p.drawText(QRect(10, 6, width() - 20, line), Qt::AlignLeft | Qt::AlignVCenter,
               p.fontMetrics().elidedText(judged, Qt::ElideRight, width() - 20));
    int row = 0;
    for (Reach r : {Reach::Reached, Reach::OutOfReach, Reach::JointLimits, Reach::Collision}) {
        ++row;
        const QRect band(10, 6 + row * line, width() - 20, line);
        const osg::Vec4 c = reachColour(r);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor::fromRgbF(double(c.r()), double(c.g()), double(c.b())));
        p.drawRect(QRect(band.left(), band.center().y() - 5, 10, 10));
        p.setPen(QColor(230, 230, 230));
        p.drawText(band.adjusted(18, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, verdictText(r));
        p.drawText(band, Qt::AlignRight | Qt::AlignVCenter, shareText(mCounts[size_t(r)], mJudged));
    }
}

} // namespace nss::gui
