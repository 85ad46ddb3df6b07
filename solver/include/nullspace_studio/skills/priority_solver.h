#pragma once
// The iterative part of the hybrid solver (paper Sec. III-E) with NLopt: the skill's constraints
// stay what they are, a set — any joint solution whose pose lies in the nullspace is a goal — and
// the priorities are (1) joint limits (bounds) and collisions (every pair's distance >= a margin, as
// inequalities with their distance gradients; a final exact check), (2) the nullspace as an inequality
// (distance <= tolerance), (3) a
// preferred posture and least motion from the previous solution as the objective. Starts come from
// the previous solution and from sampled nullspace poses solved by IK (the exact sampler).
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <string>
#include <vector>

namespace nss {

struct PrioritySolveOptions
{
    double nullspaceTolerance = 1e-4;  // (2): metric distance to the nullspace (m; rad weighted by lengthScale)
    double lengthScale = 0.1;          // metres per radian in that distance
    double motionWeight = 1.0;         // (3): |q - previous|^2
    double postureWeight = 0.05;       // (3): |q - posture|^2
    double collisionMargin = 0.005;    // (1): the robot at least this far from scene objects (m); its links apart
    Eigen::VectorXd posture;           // empty: the middle of the joint limits
    int sampledStarts = 6;             // starts from sampled poses, besides the previous solution
    double timeoutMs = 30;             // for the whole solve
};

struct PrioritySolution
{
    bool solved = false;
    Eigen::VectorXd q;
    Pose reached;        // the constrained frame in the fixed frame
    double motion = 0;   // |q - previous|
    std::string reason;  // when not solved: out of reach, collision A - B, ...
};

// A joint solution in the skill's nullspace for the fixed frame at fixedPose (in the base frame),
// close to `previous` (re-solving after the fixed object moved keeps the constraints and moves least).
PrioritySolution solvePrioritised(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                  const Pose& fixedPose, const Eigen::VectorXd& previous, Rng& rng,
                                  const PrioritySolveOptions& options = {});

// The nullspace search (paper Sec. III-E): the joints and the skill's coordinates solved together from
// `start`, the reached pose tied to the nullspace's pose at the coordinates by six equalities, the
// clearances as constraints, least motion from `start` and the posture as the objective. The coordinates
// start at `towards` (a sampled pose's, which they are also pulled to: solutions spread over the reachable
// part of the set) or, without it, at the pose `start` reaches. Finds poses of the set that a sampled
// pose's IK never lands on (a low-dexterity arm meets a grasp's nullspace in a curve or in points).
PrioritySolution searchInNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                   const Pose& fixedPose, const Eigen::VectorXd& start, const PrioritySolveOptions& options = {},
                                   const std::vector<double>& towards = {});

// Shared control (paper Sec. IV-E): the operator (a push, a drag) asks for a pose of the constrained
// frame; the skill comes first: the result is the nearest pose of the nullspace to the request and a
// joint solution reaching it from `previous`, or, where that pose is out of reach or collides, the
// nearest reachable pose still inside the nullspace.
PrioritySolution followInNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                   const Pose& fixedPose, const Pose& desiredRelative, const Eigen::VectorXd& previous,
                                   Rng& rng, const PrioritySolveOptions& options = {});

} // namespace nss
