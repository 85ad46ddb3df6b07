#pragma once
// The judge of "can the robot reach this pose" that the benchmarks grade our solvers by: not our IK (no
// damped Newton steps, no seeds from neighbours, no stall test) but NLopt's derivative-free BOBYQA on the
// pose error within the joint limits, from many random joint values, without a time limit. Slow and
// exhaustive on purpose; a solution it finds is checked as every solution is (limits, collisions).
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/kinematics.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace nss::bench {

struct OracleOptions
{
    int starts = 100;
    double tolerance = 1e-5;   // per component: m, and rad (as IK and the map call a pose reached)
    bool collisions = true;    // a solution must be collision-free too
    unsigned long long seed = 5;
};

namespace detail {
struct OracleTarget
{
    const KinematicChain* chain;
    Pose target;
};
inline double poseError(unsigned n, const double* x, double*, void* data)
{
    const auto* t = static_cast<const OracleTarget*>(data);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x, int(n));
    const Pose at = forwardKinematics(*t->chain, q);
    // Position in metres, rotation in radians weighed as 0.1 m each.
    return (at.t - t->target.t).squaredNorm() + 0.01 * logSO3(t->target.R * at.R.transpose()).squaredNorm();
}
} // namespace detail

// Joint values within the limits that put the chain's TCP at `target` (base frame), collision-free when
// asked; nothing when none of the starts finds any.
inline std::optional<Eigen::VectorXd> oracleSolve(const KinematicChain& chain, const CollisionWorld& world, const Pose& target,
                                                  const OracleOptions& o = {})
{
    const int n = chain.dof();
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    const size_t dims = static_cast<size_t>(n);
    std::vector<double> lower(dims), upper(dims), x(dims);
    for (int k = 0; k < n; ++k) {
        lower[size_t(k)] = std::isfinite(lo[k]) ? lo[k] : -2 * M_PI;
        upper[size_t(k)] = std::isfinite(hi[k]) ? hi[k] : 2 * M_PI;
    }
    detail::OracleTarget data{&chain, target};
    std::mt19937_64 rng(o.seed);
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, unsigned(n));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, detail::poseError, &data);
    nlopt_set_stopval(opt, 1e-16);
    nlopt_set_ftol_abs(opt, 1e-18);
    nlopt_set_xtol_abs1(opt, 1e-12);
    nlopt_set_maxeval(opt, 6000);
    std::optional<Eigen::VectorXd> found;
    for (int s = 0; s < o.starts && !found; ++s) {
        for (int k = 0; k < n; ++k) x[size_t(k)] = std::uniform_real_distribution<double>(lower[size_t(k)], upper[size_t(k)])(rng);
        double f = 0;
        nlopt_optimize(opt, x.data(), &f);
        const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
        const Pose at = forwardKinematics(chain, q);
        const bool there = (at.t - target.t).cwiseAbs().maxCoeff() <= o.tolerance &&
                           logSO3(target.R * at.R.transpose()).cwiseAbs().maxCoeff() <= o.tolerance;
        if (there && (!o.collisions || !world.firstCollision(q))) found = q;
    }
    nlopt_destroy(opt);
    return found;
}

} // namespace nss::bench
