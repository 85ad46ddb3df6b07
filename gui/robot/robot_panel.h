#pragma once
// The robot panel: choose a robot and its tool (the tip link, and where the demonstrator's hand sits
// on it: offset and turn, as the command line's --tip and --tcp), place it beside the skill's fixed
// object, sample and solve poses of the skill, and step through them (each with its status: solved,
// or why not).
#include "robot/robot_presets.h"

#include "nullspace_studio/io/json_util.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace nss {
struct ReachMap;
}

namespace nss::gui {

class ProjectDocument;
class RobotPreview;
class SceneBuilder;

class RobotPanel : public QWidget
{
    Q_OBJECT
public:
    RobotPanel(ProjectDocument& doc, RobotPreview& preview, SceneBuilder& scene, QWidget* parent = nullptr);
    QComboBox* robotBox() const { return mRobot; }
    QSlider* slider() const { return mSlider; }
    QComboBox* tipBox() const { return mTip; }
    // The tool of the robot shown (saved with the project); false, with why in the status, when the
    // link is not on the robot below its base.
    bool setTool(const std::string& tip, const Pose& tcp);
    QString status() const;
    // The actions behind the buttons.
    bool chooseRobot(int index);
    void placeBeside();
    void solve();
    // An obstacle (an upright box) between the robot and the fixed object, to drag in the 3D view; and
    // removing them all. Every solve avoids them.
    void addObstacle();
    void clearObstacles();
    // Loads a task sequence (SEQUENCE.json, as `nullspace-studio sequence` reads) and solves its steps;
    // the slider then steps through them. False (and the reason in the status) on a bad file.
    bool openTask(const QString& path);
    // The panel's state for a project (robot_panel_state.cpp): the robot (a preset's id, or a URDF and
    // its tip) or the task played, the robot's placement and the obstacles; paths relative to `dir`.
    Json stateJson(const QString& dir) const;
    // Restores it; returns "" or what could not be restored (the rest is).
    QString restoreState(const Json& state, const QString& dir);
    // Loads any URDF as the robot (the chain from its root to `tip`, empty: the longest chain's end),
    // adds it to the robot list and places it beside the object. False (reason in the status) on error.
    // Meshes resolve through ROS's environment and the URDF's own folders, then `packagePaths`.
    bool loadUrdf(const QString& path, const std::string& tip = {}, const std::vector<std::string>& packagePaths = {});
    // What the robot shown could not load as described (meshes not found or unreadable), listed under the
    // buttons; empty hides the list.
    void setWarnings(const QStringList& warnings);
    QString warningsText() const;
    // The robot the box shows: a preset's or a loaded URDF's label, the task's robot, or "No robot".
    QString robotShown() const;
    // The reach map's share (null: no map): "Reach: 74% of 2,000 poses (…)" under the robot.
    void setReach(const ReachMap* map);
    QString reachText() const;
    QPushButton* suggestButton() const { return mSuggest; }
    // Compare with: "No comparison", then every robot the Robot box offers (presets, URDFs loaded).
    QComboBox* compareBox() const { return mCompare; }
    // The robot of Compare with's entry `index` (0: none).
    std::optional<RobotPreset> comparedRobot(int index) const;

signals:
    // Suggest Placement was clicked: the main window searches and moves the robot (one undo step).
    void placementRequested();
    // Compare with chose a robot (index into compareBox(); 0: no comparison).
    void comparisonRequested(int index);

private:
    void showDrawnRobot();  // the box follows the preview: the robot drawn is the robot named
    ProjectDocument& mDoc;
    RobotPreview& mPreview;
    SceneBuilder& mScene;
    QComboBox* mRobot;
    QPushButton *mPlace, *mSolve, *mTask, *mAddObstacle, *mClearObstacles, *mSuggest;
    QLabel* mReach;
    QComboBox* mCompare;
    void refreshCompareBox();  // the robots to compare with: the presets and the URDFs loaded
    QSpinBox* mCount;
    QComboBox* mTip;
    QDoubleSpinBox *mOffset[3], *mTurn[3];  // the TCP: x, y, z in mm; roll, pitch, yaw in degrees
    bool mToolUpdating = false;
    void refreshTool();  // the tool widgets show the robot's tool
    void toolEdited();
    QSlider* mSlider;
    QLabel *mStatus, *mWarnings;
    std::vector<RobotPreset> mLoaded;  // URDFs loaded by the operator, after the presets in the list
    int loadItem() const;
    bool loadUrdfAsking(const QString& path);  // Load URDF…: the package folder and the tip asked for
    bool addUrdf(const QString& path, const RobotModel& model, const std::string& tip, const std::vector<std::string>& packagePaths);
    // Where a loaded URDF's package:// meshes were not found, asks for the folder holding the package.
    std::vector<std::string> askForPackageFolder(const RobotModel& model);
    void refresh();
};

} // namespace nss::gui
