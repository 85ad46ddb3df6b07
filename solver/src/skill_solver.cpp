#include "nss/skill_solver.h"

#include "nss/priority_solver.h"

#include <cmath>

namespace nss {

std::string mostFrequentReason(const std::map<std::string, long>& counts)
{
    std::string why;
    long most = 0;
    for (const auto& [reason, n] : counts)
        if (n > most) {
            most = n;
            why = reason;
        }
    return why;
}

std::string rejectionOf(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                        const Pose& fixedPose, const Eigen::VectorXd& q, double tolerance)
{
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    for (int k = 0; k < chain.dof(); ++k)
        if (!std::isfinite(q[k]) || q[k] < lo[k] - 1e-9 || q[k] > hi[k] + 1e-9) return "outside the joint limits";
    if (auto hit = world.firstCollision(q)) return collisionReason(*hit);
    const PoseResidual res = skill.residual(fixedPose.inverse() * forwardKinematics(chain, q), true);
    if (res.translation > tolerance || res.rotation > tolerance) return "outside the skill's nullspace";
    return "";
}

namespace {

// From where IK towards a sampled pose got to, the joints and the skill's coordinates solved together,
// pulled to the sample's coordinates: the nearest feasible pose of the set to each sample.
void searchNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                     const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o,
                     SkillSolution& out)
{
    PrioritySolveOptions po;
    po.timeoutMs = o.searchMs;
    std::vector<double> towards(size_t(skill.dof()));
    const bool seedSolves = o.searches > 0 && rejectionOf(chain, world, skill, fixedPose, seed, o.nullspaceTolerance).empty();
    // Without a solution to walk from, the first one is the hard one: four times the tries, twice the time.
    const int searches = seedSolves ? o.searches : 4 * o.searches;
    po.timeoutMs = seedSolves ? o.searchMs : 2 * o.searchMs;
    for (int k = 0; k < searches && !out.solved; ++k) {
        const Pose sample = skill.sample(rng);
        skill.toCoordinates(sample, towards.data());
        // From where IK towards the sample got to (a start anywhere in the arm's range) and, when the seed
        // is itself a solution (the previous one), in turn from the seed: a walk over the set from there.
        Eigen::VectorXd start = seed;
        if (!seedSolves || k % 2 == 1) {
            IkOptions ik;
            ik.seed = rng();
            ik.timeoutMs = 1;
            const IkResult near = solveIk(chain, fixedPose * sample, seed, ik);
            if (near.q.size() == chain.dof() && near.q.allFinite()) start = near.q;
        }
        const PrioritySolution p = searchInNullspace(chain, world, skill, fixedPose, start, po, towards);
        const std::string why = p.solved ? rejectionOf(chain, world, skill, fixedPose, p.q, o.nullspaceTolerance)
                                         : "search: " + p.reason;
        if (!why.empty()) {
            ++out.rejected[why];
            continue;
        }
        out.solved = out.bySearch = true;
        out.q = p.q;
        out.reached = fixedPose.inverse() * forwardKinematics(chain, p.q);
    }
}

} // namespace

SkillSolution solveSkillPose(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                             const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o)
{
    SkillSolution best;
    double bestMotion = HUGE_VAL;
    int found = 0;
    for (int attempt = 0; attempt < o.attempts && found < o.candidates; ++attempt) {
        const Pose x = skill.sample(rng);
        IkOptions ik;
        ik.seed = rng();
        ik.timeoutMs = o.ikMs;
        const IkResult r = solveIk(chain, fixedPose * x, seed, ik);
        if (!r.solved) { ++best.rejected["out of reach (no joint solution within the limits)"]; continue; }
        if (auto hit = world.firstCollision(r.q)) { ++best.rejected[collisionReason(*hit)]; continue; }
        const Pose reached = fixedPose.inverse() * forwardKinematics(chain, r.q);
        const PoseResidual res = skill.residual(reached, true);
        if (res.translation > o.nullspaceTolerance || res.rotation > o.nullspaceTolerance) {
            ++best.rejected["outside the skill's nullspace"];
            continue;
        }
        ++found;
        const double motion = (r.q - seed).norm();
        if (motion < bestMotion) {
            bestMotion = motion;
            best.solved = true;
            best.q = r.q;
            best.reached = reached;
        }
    }
    if (!best.solved) searchNullspace(chain, world, skill, fixedPose, seed, rng, o, best);
    return best;
}

} // namespace nss
