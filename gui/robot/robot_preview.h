#pragma once
// Previewing a skill on a robot: the robot placed in the take's world, poses sampled from the skill's
// nullspace where the fixed object is now, each solved (IK within limits, collisions, nullspace
// membership; least motion from the previous solution), off the GUI thread. The operator steps
// through the results; a failure says why (out of reach, the colliding pair).
#include "robot/robot_presets.h"

#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/manifolds/nullspace.h"
#include "nullspace_studio/skills/task_sequence.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

namespace nss::gui {

struct RobotSolution
{
    bool solved = false;
    Eigen::VectorXd q;        // the joint values drawn (the previous solution when this one failed)
    Pose reached;             // constrained frame in the fixed frame
    QString reason;           // why it failed: the most frequent rejection
    bool bySearch = false;    // found by the nullspace search, not by a sampled pose's IK
};

class RobotPreview : public QObject
{
    Q_OBJECT
public:
    explicit RobotPreview(QObject* parent = nullptr);
    ~RobotPreview() override;

    // Loads a preset's robot; throws nss::InputError for a bad URDF, std::invalid_argument for a chain.
    void setRobot(const RobotPreset& preset);
    // The tool: the tip link the chain ends in and the constrained frame (the demonstrator's hand) in it,
    // as the command line's --tip and --tcp. Keeps the robot and its placement; the solutions go (they
    // were for the old tool). Throws std::invalid_argument for a link that is not below the base.
    void setTool(const std::string& tip, const Pose& tcp);
    // No robot, no task, no obstacles, no solutions (a project opened without a robot preview).
    void clear();
    bool hasRobot() const { return bool(mModel); }
    const RobotPreset& preset() const { return mPreset; }
    const RobotModel* model() const { return mModel.get(); }
    std::shared_ptr<const RobotModel> sharedModel() const { return mModel; }
    const KinematicChain* chain() const { return mChain.get(); }
    std::shared_ptr<const KinematicChain> sharedChain() const { return mChain; }
    // The collision world of the chain and the obstacles where the base is now (replaced, never changed).
    std::shared_ptr<const CollisionWorld> sharedWorld() const { return mWorld; }
    // What loading the robot could not do as described: meshes not found or not readable for collisions.
    const std::vector<std::string>& warnings() const { return mWarnings; }

    // The robot's base link in the world (Motive's frame).
    Pose basePose() const { return mBase; }
    void setBasePose(const Pose& worldFromBase);
    // Places the robot so that a fixed object at `fixedWorld` stands at the preset's workspace spot.
    void placeBeside(const Pose& fixedWorld);
    // The root link in the world, for drawing links (linkPoses are in the root frame).
    Pose rootPose() const;

    // A task sequence (the tea making): its robot loaded and stood upright at the world's origin, its
    // steps solved in order off the GUI thread (each from the previous step); the solutions are then
    // the steps; the operator's obstacles go (the task has its scene). Throws like setRobot. Loading a
    // robot or solving a skill leaves the task.
    void playTask(std::shared_ptr<const TaskSequence> task);
    const TaskSequence* task() const { return mTask.get(); }

    // Solves `count` poses of the skill for the fixed frame at `fixedWorld` (asynchronous).
    void solve(std::shared_ptr<const NullspaceModel> skill, const Pose& fixedWorld, int count, unsigned seed = 1);
    void cancel();
    void wait();
    bool isRunning() const { return mWatcher.isRunning(); }

    // Shared control: the operator drags the hand to `desiredWorld`; the robot follows inside the
    // skill's nullspace (nearest nullspace pose, then the nearest reachable one), from the joints shown,
    // and the result replaces the current solution. Synchronous: a solve takes milliseconds.
    RobotSolution follow(const NullspaceModel& skill, const Pose& fixedWorld, const Pose& desiredWorld);
    // The hand frame (the chain's TCP) in the world for the joints shown.
    Pose handWorld() const;

    // Re-solves the pose shown for an edited skill (or a moved obstacle), inside its nullspace from the
    // joints shown (least motion), and replaces it. Synchronous: milliseconds. No-op without a pose.
    RobotSolution resolveCurrent(const NullspaceModel& skill, const Pose& fixedWorld);

    // Obstacles the operator places in the world (poses in the world): every solve avoids them.
    const std::vector<SceneObject>& obstacles() const { return mObstacles; }
    // An upright box between the robot and the fixed object (not yet added).
    SceneObject obstacleBeside(const Pose& fixedWorld) const;
    // Adds an obstacle (its pose in the world); returns its index.
    int addObstacle(const SceneObject& worldObject);
    void clearObstacles();
    // Moves obstacle `index` and, given a skill, re-solves the pose shown around it, inside the skill's
    // nullspace and from the joints shown (least motion). Synchronous, like follow().
    RobotSolution moveObstacle(int index, const Pose& world, const NullspaceModel* skill, const Pose& fixedWorld);

    // Shows one solution found elsewhere (the reach map's): the only one, current. Cancels a running solve.
    void showSolution(const RobotSolution& s);
    const std::vector<RobotSolution>& solutions() const { return mSolutions; }
    int current() const { return mCurrent; }
    void setCurrent(int index);
    // The joint values drawn now: the current solution, or the chain's rest values.
    Eigen::VectorXd currentJoints() const;

signals:
    void robotChanged();
    void placementChanged();
    void solved();          // new solutions are in
    void currentChanged(int index);
    void progress(int done, int total);
    void obstaclesChanged();

private:
    void load(const RobotPreset& preset, const UrdfOptions& options);
    void rebuildWorld();  // the collision world of the chain and the obstacles where the base is now
    void replaceCurrent(const RobotSolution& r);
    RobotPreset mPreset;
    std::shared_ptr<const TaskSequence> mTask;
    std::shared_ptr<const RobotModel> mModel;
    std::shared_ptr<const KinematicChain> mChain;
    std::shared_ptr<const AllowedCollisions> mAllowed;
    std::vector<std::string> mWarnings;  // the robot's collision matrix
    std::shared_ptr<const CollisionWorld> mWorld;  // replaced, never changed: running solves keep theirs
    std::vector<SceneObject> mObstacles;
    Pose mBase;
    std::vector<RobotSolution> mSolutions;
    int mCurrent = -1;
    QFutureWatcher<std::vector<RobotSolution>> mWatcher;
    std::shared_ptr<std::atomic<bool>> mCancel;
    std::shared_ptr<std::atomic<int>> mDone;
};

} // namespace nss::gui
