#include "nullspace_studio/kinematics/ik.h"

#include "kinematics/time_budget.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <random>

namespace nss {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec6 poseError(const Pose& target, const Pose& current)
{
    Vec6 e;
    e.head<3>() = target.t - current.t;
    e.tail<3>() = logSO3(target.R * current.R.transpose());
    return e;
}

void clampToLimits(Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
    for (int i = 0; i < q.size(); ++i) {
        if (std::isfinite(lo[i])) q[i] = std::max(q[i], lo[i]);
        if (std::isfinite(hi[i])) q[i] = std::min(q[i], hi[i]);
    }
}

// The damped least-squares loop towards target(reached pose): a fixed pose, or the nearest pose of a set.
template <class Target>
IkResult solveTowards(const KinematicChain& chain, const Target& targetOf, const Eigen::VectorXd& seed, const IkOptions& o)
{
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::duration<double, std::milli>(detail::budgetMs(o.timeoutMs));
    const int n = chain.dof();
    const Eigen::VectorXd lo = o.withinLimits ? chain.lower() : Eigen::VectorXd::Constant(n, -HUGE_VAL);
    const Eigen::VectorXd hi = o.withinLimits ? chain.upper() : Eigen::VectorXd::Constant(n, HUGE_VAL);
    std::mt19937_64 rng(o.seed);
    IkResult r;
    r.q = seed;
    clampToLimits(r.q, lo, hi);
    auto errorAt = [&](const Eigen::VectorXd& q) {
        const Pose reached = forwardKinematics(chain, q);
        return poseError(targetOf(reached), reached);
    };
    Vec6 e = errorAt(r.q);
    double err = e.cwiseAbs().maxCoeff(), best = err;
    Eigen::VectorXd bestQ = r.q;
    int sinceStart = 0, starts = 1;
    double errBefore = err;  // the error 6 iterations ago, for the stall test
    while (err > o.tolerance) {
        if (++r.iterations % 4 == 0 && Clock::now() > deadline) break;
        auto J = jacobian(chain, r.q);
        // Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e, damping growing with the error. Joints
        // resting on a limit that the step would push beyond are taken out (an active set), once.
        const double lambda2 = std::min(1e-2, 1e-4 * e.squaredNorm());
        Eigen::VectorXd dq;
        for (int pass = 0; pass < 2; ++pass) {
            Eigen::Matrix<double, 6, 6> A = J * J.transpose();
            A.diagonal().array() += lambda2 + 1e-12;
            dq = J.transpose() * A.ldlt().solve(e);
            bool blocked = false;
            for (int i = 0; i < n; ++i)
                if ((r.q[i] <= lo[i] + 1e-12 && dq[i] < 0) || (r.q[i] >= hi[i] - 1e-12 && dq[i] > 0)) {
                    J.col(i).setZero();
                    blocked = true;
                }
            if (!blocked) break;
        }
        // Backtracking: take the step, or half of it, as long as the error drops.
        double step = 1.0;
        bool improved = false;
        for (int k = 0; k < 4; ++k, step *= 0.5) {
            Eigen::VectorXd q = r.q + step * dq;
            clampToLimits(q, lo, hi);
            const Vec6 e2 = errorAt(q);
            if (e2.squaredNorm() < e.squaredNorm()) {
                r.q = q;
                e = e2;
                improved = true;
                break;
            }
        }
        err = e.cwiseAbs().maxCoeff();
        if (err < best) { best = err; bestQ = r.q; }
        if (err <= o.tolerance) break;
        ++sinceStart;
        bool stalled = false;
        if (o.stall > 0 && sinceStart % 6 == 0) {
            stalled = err > (1 - o.stall) * errBefore;
            errBefore = err;
        }
        if (!improved || stalled || sinceStart >= o.iterationsPerStart) {
            // Stalled (a joint limit, a singularity, a local minimum): start again somewhere else.
            if (o.starts > 0 && starts >= o.starts) break;
            ++starts;
            for (int i = 0; i < n; ++i) {
                const double a = std::isfinite(lo[i]) ? lo[i] : -M_PI, b = std::isfinite(hi[i]) ? hi[i] : M_PI;
                r.q[i] = std::uniform_real_distribution<double>(a, b)(rng);
            }
            e = errorAt(r.q);
            err = errBefore = e.cwiseAbs().maxCoeff();
            sinceStart = 0;
            ++r.restarts;
        }
    }
    if (err > best) {
        r.q = bestQ;
        err = best;
    }
    r.error = err;
    r.solved = err <= o.tolerance;
    return r;
}

} // namespace

IkResult solveIk(const KinematicChain& chain, const Pose& target, const Eigen::VectorXd& seed, const IkOptions& o)
{
    return solveTowards(chain, [&](const Pose&) { return target; }, seed, o);
}

IkResult solveIkOntoSet(const KinematicChain& chain, const NullspaceModel& skill, const Pose& fixedPose,
                        const Eigen::VectorXd& seed, const IkOptions& o)
{
    const Pose toFixed = fixedPose.inverse();
    return solveTowards(chain, [&](const Pose& reached) { return fixedPose * skill.project(toFixed * reached, true); }, seed, o);
}

} // namespace nss
