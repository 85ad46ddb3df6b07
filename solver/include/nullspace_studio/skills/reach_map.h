#pragma once
// The reach map: poses drawn over a skill's nullspace, each judged for a robot where the fixed object
// stands (reached: IK within the limits and collision-free; else why not: beyond what its kinematics
// reach, only outside its joint limits, or only in collision), and the placement of the fixed object
// where the robot reaches the largest share.
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace nss {

enum class Reach
{
    Reached,      // joint values within the limits, collision-free, put the tool at the pose
    OutOfReach,   // no joint values do, whatever the limits: beyond the kinematics
    JointLimits,  // joint values outside the limits do, none within them
    Collision,    // joint values within the limits do, and every one found collides
};
// "reached", "out of reach", "joint limits", "collision": the map's legend and the files' `why` prefix.
const char* reachName(Reach r);

// One pose of the map: the constrained frame in the fixed frame, its verdict, why (the verdict's name and
// what it names, the same words for every pose of that kind so that they count up: "out of reach: beyond
// the arm's reach from LINK", "out of reach: no joint values put the tool there", "joint limits: JOINT"
// (the joint furthest outside its limits), "collision LINK - OBJECT"; "" when reached) and the joint
// values where reached.
struct ReachPoint
{
    Pose pose;
    Reach verdict = Reach::OutOfReach;
    std::string why;
    Eigen::VectorXd q;
};

struct ReachMap;

struct ReachOptions
{
    long count = 2000;               // poses drawn (`sample`'s draw of the seed)
    unsigned long long seed = 1;
    bool collisions = true;          // false: IK within the limits alone
    int threads = 1;                 // 0: one per core
    // Each pose is solved first from the solutions of its nearest judged neighbours (the map is judged
    // in rounds of doubling size, each round's poses seeded from the rounds before), then from the
    // limits' middle and `coldStarts` random joint values (fewer where every neighbour is out of reach),
    // each start given `iterations` IK steps at most. A solution that collides is tried again from another
    // start, `collisionTries` in all; on a redundant chain the first `pushes` of them are pushed clear along
    // its self-motion first.
    int neighbours = 3;
    int coldStarts = 4;
    int iterations = 40;
    int collisionTries = 8;
    int pushes = 1;
    double tolerance = 1e-5;         // IK's, per component (m, rad)
    // Asked between rounds and poses; false stops the call with Cancelled.
    std::function<bool()> keepGoing;
    // Called after each round with the map so far (its `judged` first points have their verdicts).
    std::function<void(const ReachMap&)> progress;
};

struct ReachMap
{
    std::vector<ReachPoint> points;
    size_t judged = 0;       // the first `judged` points have their verdicts (all, once done)
    double seconds = 0;      // wall-clock time of the call
    long count(Reach r) const;
    long reached() const { return count(Reach::Reached); }
    double share() const;    // reached / judged, 0..1
    // How many poses failed for each reason (ReachPoint::why).
    std::map<std::string, long> why() const;
    // The verdicts counted by kind ("reached", "out of reach", "joint limits", "collision").
    std::map<std::string, long> verdicts() const;
};

// A share 0..1 in percent to a tenth, as `reach` prints it and Python reports it (one rounding for both).
double sharePercent(double share);

// The `count` poses drawn from the skill with `seed` (as `sample` draws them), judged for the chain with
// the fixed frame at `fixedPose` (in the chain's base frame). Deterministic: the same verdicts whatever
// the number of threads.
ReachMap reachMap(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                  const ReachOptions& options = {});
// The same for given poses (the constrained frame in the fixed frame).
ReachMap reachMapOf(const KinematicChain& chain, const CollisionWorld& world, const Pose& fixedPose, std::vector<Pose> poses,
                    const ReachOptions& options = {});

// The placement search: the fixed frame moved over the rectangle [x0, x1] x [y0, y1] of the base frame's x-y
// plane (its height kept) and turned about the base frame's z, for the largest share reached. A coarse
// grid of positions and turns judged with `coarseCount` poses each, then the best few refined by a
// pattern search, the winner judged with options.count poses.
struct PlacementOptions
{
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int gridX = 7, gridY = 7, turns = 8;
    long coarseCount = 150;
    int refine = 3;           // the best coarse placements refined
};
struct Placement
{
    Pose fixedPose;           // in the base frame
    double share = 0;         // judged with options.count poses
    ReachMap map;
    long placementsTried = 0;
    double seconds = 0;
};
Placement bestPlacement(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                        const PlacementOptions& where, const ReachOptions& options = {});

} // namespace nss
