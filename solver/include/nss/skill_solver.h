#pragma once
// The hybrid solver's loop (paper Sec. III-E): the exact sampler proposes poses from the skill's nullspace,
// IK solves them within joint limits, collisions and nullspace membership are checked; among feasible
// candidates the one nearest the previous joint solution wins (least motion).
#include "nss/collision.h"
#include "nss/ik.h"
#include "nss/nullspace.h"

#include <map>
#include <string>

namespace nss {

struct SkillSolveOptions
{
    int attempts = 30;    // sampled poses tried at most
    int candidates = 1;   // feasible solutions gathered before choosing the one nearest the seed
    double nullspaceTolerance = 1e-4;
};

struct SkillSolution
{
    bool solved = false;
    Eigen::VectorXd q;
    Pose reached;                          // the constrained frame in the fixed frame
    std::map<std::string, long> rejected;  // why sampled poses failed, counted
};

// Why a solve failed, in one phrase: the most frequent of the counted reasons ("" when none).
std::string mostFrequentReason(const std::map<std::string, long>& counts);
inline std::string mostFrequentRejection(const SkillSolution& s) { return mostFrequentReason(s.rejected); }

SkillSolution solveSkillPose(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                             const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& options = {});

} // namespace nss
