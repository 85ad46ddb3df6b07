#pragma once
// A task as skills in order (the paper's tea making): the robot, its chain, a scene, and steps, each a
// skill where its fixed object stands (and the object the hand holds); solved step by step, each from
// the previous step's joints, choosing the feasible pose nearest to them. Used by `sequence` and the
// editor's task playback.
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace nss {

struct TaskStep
{
    std::string name;
    std::string skillFile;
    std::shared_ptr<const NullspaceModel> skill;
    Pose fixedPose;  // the skill's fixed frame in the chain's base frame
    Pose held;       // the constrained frame in the hand frame (the tcp): a bottle, a spoon tip
    // The skill's bodies and its frames on them (from the skill file), so that the objects can be drawn.
    std::string fixedBody, constrainedBody;
    Pose fixedOffset, constrainedOffset;
};

struct TaskSequence
{
    std::string file;
    std::string robotFile, base, tip;
    std::vector<std::string> packagePaths;
    Pose tcp;                        // the hand frame in the tip link
    std::vector<SceneObject> scene;  // in the base frame
    std::vector<TaskStep> steps;
    // The objects the steps' bodies are (drawn where each step puts them), and the demonstrator's body
    // the robot's hand stands in for (never drawn as an object).
    std::shared_ptr<const ObjectLibrary> objects;
    std::string handBody;
};

// Reads SEQUENCE.json: robot, base, tip, [tcp], [scene], [package_paths], [objects] (an object
// library), [hand] (a body name), steps [{name, skill, fixed_pose, [tcp]}], paths relative to the
// file; every skill and the library are read. InputError (FILE:LINE) on bad input.
TaskSequence readTaskSequence(const std::string& path);

struct TaskStepResult
{
    bool solved = false;
    Eigen::VectorXd q;   // the step's joints (the previous step's when it failed)
    Pose reached;        // the constrained frame in the fixed frame
    double motion = 0;   // |q - previous step's q|
    std::string reason;  // why not: the most frequent rejection
    std::map<std::string, long> rejected;  // every reason, counted
};

struct TaskSolveOptions
{
    unsigned long long seed = 1;
    int candidates = 5;                             // least motion: the nearest of five feasible poses
    int attempts = 200;                             // sampled poses tried per step (a small reachable share)
    int fallbackStarts = 20;                        // when sampling finds none: the prioritised solve's starts
    double fallbackMs = 300;                        // ... and its time
    const std::atomic<bool>* cancel = nullptr;      // stops between steps
    std::function<void(size_t done)> progress;      // after each step
    bool stopAtFailure = true;                      // a plan is only as good as its first failing step
};

// Solves the steps in order from the chain's joint-limit midpoint. Results for the steps tried.
std::vector<TaskStepResult> solveTaskSequence(const TaskSequence& task, const RobotModel& robot, const TaskSolveOptions& options = {});

// The chain of a step (the hand's tcp, times the held object's frame when it holds one).
KinematicChain stepChain(const TaskSequence& task, const RobotModel& robot, const TaskStep& step);

} // namespace nss
