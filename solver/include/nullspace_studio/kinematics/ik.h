#pragma once
// Inverse kinematics of a chain: joint values that put the TCP at a target pose, within joint limits.
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <cstdint>

namespace nss {

struct IkOptions
{
    double tolerance = 1e-5;   // per component: position (m) and rotation vector (rad) in the base frame
    double timeoutMs = 5;
    int iterationsPerStart = 60;
    uint64_t seed = 1;         // restarts draw random joint values within the limits
    // The reach map's bounds, off by default: at most `starts` starts (the seed, then random restarts;
    // 0: as many as the time allows); a start given up as stalled when its error falls by less than
    // `stall` (a share, e.g. 0.02) over 6 iterations (0: only when no step lowers it); and the joint
    // limits set aside (withinLimits false: whether the kinematics alone can reach a pose).
    int starts = 0;
    double stall = 0;
    bool withinLimits = true;
};

struct IkResult
{
    bool solved = false;
    Eigen::VectorXd q;
    double error = 0;      // largest component of the remaining error
    int iterations = 0, restarts = 0;
};

// Damped Newton steps with a backtracking line search, joint limits enforced at every step, and random
// restarts within the limits when a start stalls; time-bounded.
IkResult solveIk(const KinematicChain& chain, const Pose& target, const Eigen::VectorXd& seed, const IkOptions& options = {});

// IK onto a set (the nullspace search's fast part, as constrained planners project onto Task Space
// Regions): the same steps, each towards the pose of the skill's bounded nullspace nearest to where the
// chain is (fixedPose: the fixed frame in the base frame), so the chain lands on the set where it meets
// it nearest the start; restarts when a start stalls. Solved when the reached pose is within
// `tolerance` of the set (each component of the offset to its nearest pose).
IkResult solveIkOntoSet(const KinematicChain& chain, const NullspaceModel& skill, const Pose& fixedPose,
                        const Eigen::VectorXd& seed, const IkOptions& options = {});

} // namespace nss
