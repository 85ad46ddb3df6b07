#include "nss/skill_solver.h"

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
    return best;
}

} // namespace nss
