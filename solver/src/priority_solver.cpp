#include "nss/priority_solver.h"

#include "nss/ik.h"
#include "nss/skill_solver.h"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace nss {
namespace {

using Clock = std::chrono::steady_clock;
const char* const kOutOfReach = "out of reach (no joint solution within the limits reaches the skill's nullspace)";

// The pieces NLopt's callbacks need.
struct Problem
{
    const KinematicChain* chain;
    const NullspaceModel* skill;
    Pose fixedInverse;
    Mat3 baseToFixed;
    Eigen::VectorXd previous, posture;
    const PrioritySolveOptions* o;
    const Pose* desired = nullptr;  // shared control: follow this relative pose
    double followWeight = 0;
};

Eigen::VectorXd toEigen(const double* x, unsigned n) { return Eigen::Map<const Eigen::VectorXd>(x, n); }

// Half the squared metric distance from the reached relative pose to `target`, and its gradient in q
// (the Jacobian taken to the fixed frame; the rotation error is small where it matters).
double halfSquaredDistance(const Problem& p, const Eigen::VectorXd& q, const Pose& target, const Pose& reached,
                           double* grad)
{
    const Vec3 dt = reached.t - target.t;
    const Vec3 dw = logSO3(reached.R * target.R.transpose());
    const double L2 = p.o->lengthScale * p.o->lengthScale;
    if (grad) {
        const Eigen::Matrix<double, 6, Eigen::Dynamic> J = jacobian(*p.chain, q);
        // J is in the base frame, the errors in the fixed frame: rotate them into the base frame.
        Eigen::Matrix<double, 6, 1> eBase;
        eBase << p.baseToFixed.transpose() * dt, p.baseToFixed.transpose() * (L2 * dw);
        Eigen::Map<Eigen::VectorXd>(grad, q.size()) = J.transpose() * eBase;
    }
    return 0.5 * (dt.squaredNorm() + L2 * dw.squaredNorm());
}

Pose relativeOf(const Problem& p, const Eigen::VectorXd& q) { return p.fixedInverse * forwardKinematics(*p.chain, q); }

double objective(unsigned n, const double* x, double* grad, void* data)
{
    const Problem& p = *static_cast<const Problem*>(data);
    const Eigen::VectorXd q = toEigen(x, n);
    const Eigen::VectorXd dm = q - p.previous, dp = q - p.posture;
    double f = p.o->motionWeight * dm.squaredNorm() + p.o->postureWeight * dp.squaredNorm();
    if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = 2 * p.o->motionWeight * dm + 2 * p.o->postureWeight * dp;
    if (p.desired) {
        std::vector<double> g(n);
        const Pose reached = relativeOf(p, q);
        f += p.followWeight * halfSquaredDistance(p, q, *p.desired, reached, grad ? g.data() : nullptr);
        if (grad)
            for (unsigned k = 0; k < n; ++k) grad[k] += p.followWeight * g[k];
    }
    return f;
}

// (2): the distance to the nullspace stays within the tolerance (the nearest nullspace pose is held
// fixed for the gradient: the envelope theorem makes that exact at a projection).
double nullspaceConstraint(unsigned n, const double* x, double* grad, void* data)
{
    const Problem& p = *static_cast<const Problem*>(data);
    const Eigen::VectorXd q = toEigen(x, n);
    const Pose reached = relativeOf(p, q);
    const Pose nearest = p.skill->project(reached);
    const double tol = p.o->nullspaceTolerance;
    return halfSquaredDistance(p, q, nearest, reached, grad) - 0.5 * tol * tol;
}

PrioritySolution optimise(const Problem& p, const Eigen::VectorXd& start, const CollisionWorld& world, double timeoutMs)
{
    const KinematicChain& chain = *p.chain;
    const unsigned n = unsigned(chain.dof());
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
    Eigen::VectorXd lo = chain.lower(), hi = chain.upper(), x = start;
    for (unsigned k = 0; k < n; ++k) {
        if (!std::isfinite(lo[k])) lo[k] = -HUGE_VAL;
        if (!std::isfinite(hi[k])) hi[k] = HUGE_VAL;
        x[k] = std::clamp(x[k], lo[k], hi[k]);
    }
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_min_objective(opt, objective, const_cast<Problem*>(&p));
    nlopt_add_inequality_constraint(opt, nullspaceConstraint, const_cast<Problem*>(&p), 1e-12);
    nlopt_set_xtol_rel(opt, 1e-8);
    nlopt_set_maxeval(opt, 300);
    nlopt_set_maxtime(opt, std::max(1e-4, timeoutMs / 1000));
    double f = 0;
    nlopt_optimize(opt, x.data(), &f);  // any result code: the checks below decide
    nlopt_destroy(opt);
    PrioritySolution s;
    s.q = x;
    s.reached = relativeOf(p, x);
    const PoseResidual r = p.skill->residual(s.reached);
    const double distance = std::sqrt(r.translation * r.translation +
                                      p.o->lengthScale * p.o->lengthScale * r.rotation * r.rotation);
    if (distance > 2 * p.o->nullspaceTolerance) {
        s.reason = kOutOfReach;
        return s;
    }
    if (auto hit = world.firstCollision(x)) {
        s.reason = "collision " + hit->first + " - " + hit->second;
        return s;
    }
    s.solved = true;
    s.motion = (x - p.previous).norm();
    return s;
}

PrioritySolution solveFrom(Problem& p, const CollisionWorld& world, Rng& rng, const std::vector<Eigen::VectorXd>& firstStarts)
{
    const auto start = Clock::now();
    auto elapsedMs = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); };
    const PrioritySolveOptions& o = *p.o;
    PrioritySolution best;
    double bestCost = std::numeric_limits<double>::infinity();
    std::map<std::string, long> reasons;
    auto consider = [&](const Eigen::VectorXd& from) {
        const double left = o.timeoutMs - elapsedMs();
        if (left <= 0) return;
        PrioritySolution s = optimise(p, from, world, left);
        if (!s.solved) {
            ++reasons[s.reason];
            return;
        }
        std::vector<double> x(s.q.data(), s.q.data() + s.q.size());
        const double cost = objective(unsigned(x.size()), x.data(), nullptr, &p);
        if (cost < bestCost) {
            bestCost = cost;
            best = s;
        }
    };
    for (const auto& q : firstStarts) consider(q);
    // The exact sampler: poses drawn from the nullspace, solved by IK from the previous solution.
    for (int k = 0; k < o.sampledStarts && elapsedMs() < o.timeoutMs; ++k) {
        IkOptions ik;
        ik.seed = rng();
        ik.timeoutMs = std::min(5.0, std::max(0.5, o.timeoutMs - elapsedMs()));
        const IkResult r = solveIk(*p.chain, p.fixedInverse.inverse() * p.skill->sample(rng), p.previous, ik);
        if (!r.solved) {
            ++reasons[kOutOfReach];
            continue;
        }
        consider(r.q);
    }
    if (!best.solved) {
        best.reason = mostFrequentReason(reasons);
        if (best.reason.empty()) best.reason = "no start within the time limit";
        best.q = p.previous;
    }
    return best;
}

Problem problemFor(const KinematicChain& chain, const NullspaceModel& skill, const Pose& fixedPose,
                   const Eigen::VectorXd& previous, const PrioritySolveOptions& o)
{
    Problem p{&chain, &skill, fixedPose.inverse(), fixedPose.R.transpose(), previous,
              o.posture.size() == chain.dof() ? o.posture : chain.midpoint(), &o};
    return p;
}

} // namespace

PrioritySolution solvePrioritised(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                  const Pose& fixedPose, const Eigen::VectorXd& previous, Rng& rng,
                                  const PrioritySolveOptions& o)
{
    Problem p = problemFor(chain, skill, fixedPose, previous, o);
    return solveFrom(p, world, rng, {previous});
}

PrioritySolution followInNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                   const Pose& fixedPose, const Pose& desired, const Eigen::VectorXd& previous, Rng& rng,
                                   const PrioritySolveOptions& o)
{
    Problem p = problemFor(chain, skill, fixedPose, previous, o);
    // The skill first: the nearest pose of the nullspace to the request, reached by IK from where the
    // robot is, if that is feasible.
    const Pose target = skill.project(desired);
    IkOptions ik;
    ik.seed = rng();
    ik.timeoutMs = std::min(5.0, o.timeoutMs);
    const IkResult r = solveIk(chain, fixedPose * target, previous, ik);
    if (r.solved && !world.firstCollision(r.q)) {
        PrioritySolution s;
        s.solved = true;
        s.q = r.q;
        s.reached = p.fixedInverse * forwardKinematics(chain, r.q);
        s.motion = (r.q - previous).norm();
        return s;
    }
    // Otherwise the nearest reachable pose inside the nullspace: following the request weighs far more
    // than posture and motion.
    p.desired = &target;
    p.followWeight = 1e4;
    std::vector<Eigen::VectorXd> starts{previous};
    if (r.solved) starts.push_back(r.q);
    return solveFrom(p, world, rng, starts);
}

} // namespace nss
