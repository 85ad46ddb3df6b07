#pragma once
// The key to the reach map's colours in the 3D view: the four verdicts, each with its swatch and share
// of the poses judged, and how many are judged (the map fills in round by round). Shown while a map is.
#include "nullspace_studio/skills/reach_map.h"

#include <QWidget>

#include <array>

namespace nss::gui {

class ReachLegend : public QWidget
{
    Q_OBJECT
public:
    explicit ReachLegend(QWidget* parent = nullptr);
    void setMap(const ReachMap& map, const QString& robot);
    QString text() const;  // what it says, for tests and screen readers
    // A verdict's name as the operator reads it ("reached", "out of reach", "joint limits", "collision").
    static QString verdictText(Reach r);

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::array<long, 4> mCounts{};
    long mJudged = 0, mTotal = 0;
    QString mRobot;
};

// Puts the legend in the view's top right corner, as wide as it needs and the view allows.
void placeReachLegend(ReachLegend* legend, QWidget* view);

} // namespace nss::gui
