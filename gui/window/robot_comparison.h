#pragma once
// A second robot beside the first, for choosing the robot: the same take, skill and obstacles in a second
// 3D view that shares the first view's camera, the second robot placed beside the fixed object as Place
// Beside Object puts a robot, each with its own reach map, legend and share.
#include "robot/reach_mapper.h"
#include "robot/robot_presets.h"

#include <QWidget>

#include <memory>

class QLabel;

namespace nss::gui {

class ProjectDocument;
class ReachLegend;
class ReachMapper;
class RobotPreview;
class SceneBuilder;
class SceneView;

// A reach map shown in a view: the scene's surface coloured by it, the legend over the view saying it for
// `robot` (hidden without a map), the view repainted.
void showReachMap(SceneBuilder& scene, SceneView* view, ReachLegend* legend, std::shared_ptr<const ReachMap> map, const QString& robot);

class RobotComparison : public QWidget
{
    Q_OBJECT
public:
    // `first`: the robot of the main view, whose obstacles the second robot meets too.
    RobotComparison(ProjectDocument& doc, RobotPreview& first, SceneBuilder& firstScene, QWidget* parent = nullptr);
    ~RobotComparison() override;

    // Loads the second robot and shows it beside the fixed object; false (error() says why) on a bad
    // robot file or chain.
    bool setRobot(const RobotPreset& preset);
    // No second robot: the comparison hides.
    void clear();
    bool isActive() const;
    QString error() const { return mError; }
    // The reach map on or off, as View ▸ Reach Map says for both views.
    void setReachShown(bool on);
    // The caption over the view: the robot and its share of the skill reached.
    QString caption() const;

    RobotPreview& robot() { return *mRobot; }
    SceneBuilder& scene() { return *mScene; }
    SceneView* view() const { return mView; }
    ReachMapper& mapper() { return *mMapper; }
    ReachLegend* legend() const { return mLegend; }

signals:
    void reachUpdated();

private:
    ProjectDocument& mDoc;
    RobotPreview& mFirst;
    SceneBuilder& mFirstScene;
    std::unique_ptr<SceneBuilder> mScene;
    RobotPreview* mRobot;
    ReachMapper* mMapper;
    SceneView* mView;
    ReachLegend* mLegend;
    QLabel* mCaption;
    QString mError;
    bool mReach = true;
    ReachRequest mAsked;
    void rebuildScene();   // the take, the skill and the robot drawn again
    void followObstacles();  // the first robot's obstacles, where they stand in the world
    void requestReach();
    void refreshReach();
    bool eventFilter(QObject* watched, QEvent* event) override;  // keeps the legend in the view's corner
};

} // namespace nss::gui
