#pragma once
// The hybrid solver's loop (paper Sec. III-E): the exact sampler proposes poses from the skill's nullspace,
// IK solves them within joint limits, collisions and nullspace membership are checked; among feasible
// candidates the one nearest the previous joint solution wins (least motion).
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <functional>
#include <map>
#include <vector>
#include <string>

namespace nss {

struct SkillSolveOptions
{
    int attempts = 30;    // sampled poses tried at most
    double ikMs = 2;      // IK's time per sampled pose (a reachable pose solves in well under 1 ms; an
                          // unreachable one uses all of it)
    int candidates = 1;   // feasible solutions gathered before choosing the one nearest the seed
    double nullspaceTolerance = 1e-4;
    // The nullspace search (paper Sec. III-E), 0: sampling only. Its fast part: from a previous solution,
    // up to walkSteps steps of a walk over the set by IK; sampled poses out of reach followed onto the
    // set by IK (setIkMs each; without a solution to walk from, `landings` of them); a pose of the set
    // whose links collide pushed clear by its contacts, along the set (pushClearOnSet: `pushes` per
    // call, `pushRounds` steps each). Where all of those fail, `searches` sampled poses are followed by
    // the prioritised solver (the skill's coordinates and the joints solved together, clearances as
    // constraints; searchMs each, twice that and four times as many without a previous solution).
    // Every result is verified as a sampled one is.
    int searches = 1;
    double searchMs = 15;
    double setIkMs = 0.5;
    int walkSteps = 30;
    int landings = 150;  // sampled poses followed onto the set when there is no solution to walk from
    int pushes = 80;
    int pushRounds = 6;
    // Poses drawn (with a seed of their own) to decide that a call cannot succeed before any IK
    // (hopelessReason); 0: never decided, every call searches.
    int hopelessDraws = 512;
    // Asked between sampled poses, steps and searches (every millisecond or so); false stops the call with
    // Cancelled (an interrupt from the user: the editor's Cancel, Ctrl+C in Python).
    std::function<bool()> keepGoing;
};

struct SkillSolution
{
    bool solved = false;
    bool bySearch = false;                 // found by the nullspace search, not by a sampled pose's IK
    bool hopeless = false;                 // no pose of the skill can be solved (hopelessReason, in rejected)
    Eigen::VectorXd q;
    Pose reached;                          // the constrained frame in the fixed frame
    std::map<std::string, long> rejected;  // why sampled poses failed, counted
};

// Why a solve failed, in one phrase: the most frequent of the counted reasons ("" when none).
std::string mostFrequentReason(const std::map<std::string, long>& counts);
inline std::string mostFrequentRejection(const SkillSolution& s) { return mostFrequentReason(s.rejected); }

// Why joint values are not a solution of the skill ("" when they are): outside the joint limits, a
// colliding pair, or the reached pose outside the nullspace (translation or rotation above the tolerance).
std::string rejectionOf(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                        const Pose& fixedPose, const Eigen::VectorXd& q, double nullspaceTolerance);

// Why no pose of the skill can be a solution whatever the joints ("" when one may be): each of `draws` poses
// drawn from the set lies beyond the chain's reach (reachBall) or puts the parts the TCP carries into a
// scene object (carriedCollision). Stops at the first pose that is neither, so a solvable call pays one
// or a few draws; a call that cannot succeed ends here in milliseconds instead of searching for a second.
std::string hopelessReason(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                           const Pose& fixedPose, Rng& rng, int draws);

// A pose of the set (q on it) whose links collide, pushed clear: up to options.pushRounds steps along
// the colliding pairs' contacts, each followed onto the set by IK (`ik`'s tolerance and time, never
// restarted far away). True when q ends clear of collisions and on the set; q is where it got to.
bool pushClearOnSet(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                    Eigen::VectorXd& q, const SkillSolveOptions& options, IkOptions ik);

// Sampled poses solved by IK; where none is feasible, the nullspace search (options.searches).
SkillSolution solveSkillPose(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                             const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& options = {});

// `count` solutions asked of a skill, each solve starting from the last solution (least motion between
// them; the first from the limits' middle): what `solve` writes and the Python module returns.
struct SkillSolveRun
{
    std::vector<SkillSolution> solutions;  // the solved ones, in order
    std::map<std::string, long> rejected;  // why sampled poses failed, over all the solves
    long bySearch = 0;                     // solutions the nullspace search found
};
SkillSolveRun solveSkillPoses(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                              const Pose& fixedPose, long count, unsigned long long seed, const SkillSolveOptions& options = {});

} // namespace nss
