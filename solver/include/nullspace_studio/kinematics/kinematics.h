#pragma once
// Forward kinematics and Jacobians of a chain from a base link to a tip link (with a TCP offset).
#include "nullspace_studio/kinematics/robot_model.h"

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace nss {

// The joints from base to tip, in order; the chain's variables are its movable, non-mimic joints.
struct KinematicChain
{
    const RobotModel* model = nullptr;
    int baseLink = -1, tipLink = -1;
    Pose basePrefix;              // the common ancestor's frame in the base link's frame (fixed joints up)
    std::vector<int> joints;      // every joint on the path down from that ancestor to the tip
    std::vector<int> variables;   // model joint index of each chain variable, in chain order
    Pose tcp;                     // the constrained frame in the tip link's frame
    int dof() const { return int(variables.size()); }
    std::vector<std::string> variableNames() const;
    // Lower/upper limits per variable (continuous joints: -inf/+inf).
    Eigen::VectorXd lower() const;
    Eigen::VectorXd upper() const;
    // The middle of each variable's limits (0 for continuous joints): the IK protocol's seed.
    Eigen::VectorXd midpoint() const;
    // Each variable at rest: 0, or its limits' middle where 0 lies outside them (as the joints off the chain).
    Eigen::VectorXd neutral() const;
};

// The base may sit beside the chain (e.g. a base_link fixed to the robot's root): fixed joints up from it to
// the tip's ancestors are allowed. Throws std::invalid_argument when a link is unknown or a movable joint
// lies between the base and the tip's branch.
KinematicChain makeChain(const RobotModel& model, const std::string& base, const std::string& tip, const Pose& tcp = {});

// The TCP pose in the base link frame.
Pose forwardKinematics(const KinematicChain& chain, const Eigen::VectorXd& q);
// The poses of every link of the robot in the root frame, for the chain's joint values (the joints off
// the chain at rest, mimic joints following their masters).
std::vector<Pose> linkPoses(const KinematicChain& chain, const Eigen::VectorXd& q);
// The poses of every link in the root frame for a value per model joint (mimic joints follow their masters
// whatever their own value); restJointValues gives each joint at rest (0, or its limits' middle).
std::vector<Pose> linkPoses(const RobotModel& model, const std::vector<double>& jointValues);
std::vector<double> restJointValues(const RobotModel& model);
// Whether a chain variable (or a joint mimicking one) lies on `link`'s way up to the root.
bool movesWithChain(const KinematicChain& chain, int link);
// Whether the chain's variables change the pose of link `b` relative to link `a` (a variable, or a joint
// mimicking one, lies between them in the tree).
bool movesRelative(const KinematicChain& chain, int a, int b);
// A ball that holds every position the TCP can take, whatever the joints: centred on the first moving
// joint's origin (in the base frame), as wide as the lengths from each moving joint's origin to the next
// and on to the TCP (which no revolute joint changes) plus every prismatic joint's travel. Infinite
// when a prismatic joint has no limits. No position outside it can be reached.
struct ReachBall
{
    Vec3 centre = Vec3::Zero();
    double radius = HUGE_VAL;
    int link = -1;  // the link the centre is fixed to (the first moving joint's child)
};
ReachBall reachBall(const KinematicChain& chain);
// The linear Jacobian, in the root frame, of a point fixed to `link` (at `pointInRoot` now) for the chain's
// variables; `links` are linkPoses(chain, q). Zero columns for variables that do not move the link.
Eigen::Matrix<double, 3, Eigen::Dynamic> pointJacobian(const KinematicChain& chain, const Eigen::VectorXd& q,
                                                       const std::vector<Pose>& links, int link, const Vec3& pointInRoot);
// The geometric Jacobian in the base frame: rows (v; omega) of the TCP, one column per variable.
Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const KinematicChain& chain, const Eigen::VectorXd& q);

} // namespace nss
