#include "nullspace_studio/skills/priority_solver.h"

#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/skills/skill_solver.h"
#include "kinematics/time_budget.h"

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

// The checks every local solve ends with: in the nullspace (else out of reach), free of collisions.
PrioritySolution checked(const Problem& p, const Eigen::VectorXd& x, const CollisionWorld& world)
{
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
        s.reason = collisionReason(*hit);
        return s;
    }
    s.solved = true;
    s.motion = (x - p.previous).norm();
    return s;
}

// The joint limits as NLopt bounds (continuous joints unbounded), and `start` clamped into them.
void jointBounds(const KinematicChain& chain, const Eigen::VectorXd& start, double* lo, double* hi, double* x)
{
    const Eigen::VectorXd l = chain.lower(), u = chain.upper();
    for (int k = 0; k < chain.dof(); ++k) {
        lo[k] = std::isfinite(l[k]) ? l[k] : -HUGE_VAL;
        hi[k] = std::isfinite(u[k]) ? u[k] : HUGE_VAL;
        x[k] = std::clamp(start[k], lo[k], hi[k]);
    }
}

// SLSQP with the bounds and the stopping rules every local solve uses.
nlopt_opt slsqp(unsigned n, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, double timeoutMs)
{
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_xtol_rel(opt, 1e-8);
    nlopt_set_maxeval(opt, 300);
    nlopt_set_maxtime(opt, std::max(1e-4, detail::budgetMs(timeoutMs) / 1000));
    return opt;
}

// One local solve from `start`: the nullspace as a distance inequality, collisions checked after.
PrioritySolution optimise(const Problem& p, const Eigen::VectorXd& start, const CollisionWorld& world, double timeoutMs)
{
    const unsigned n = unsigned(p.chain->dof());
    Eigen::VectorXd lo(n), hi(n), x(n);
    jointBounds(*p.chain, start, lo.data(), hi.data(), x.data());
    nlopt_opt opt = slsqp(n, lo, hi, timeoutMs);
    nlopt_set_min_objective(opt, objective, const_cast<Problem*>(&p));
    nlopt_add_inequality_constraint(opt, nullspaceConstraint, const_cast<Problem*>(&p), 1e-12);
    double f = 0;
    nlopt_optimize(opt, x.data(), &f);  // any result code: the checks below decide
    nlopt_destroy(opt);
    return checked(p, x, world);
}

// Steering around an obstacle: the variables are the joints and the nullspace's coordinates xi, tied by
// six equalities (the reached pose is the nullspace's pose at xi), so that moving along the nullspace is
// a direction the linearised problem sees (a distance to the nullspace has no gradient on it); every
// pair's clearance stays above the margin (priority 1), least motion and posture as the objective.
struct AroundProblem
{
    const Problem* p;
    const CollisionWorld* world;
    unsigned n, m;       // joints, coordinates
    double penalty = 0;  // > 0: the clearances as a penalty in the objective instead of constraints
    const double* xiTarget = nullptr;  // the search: coordinates to come near (a sampled pose's)
    std::vector<double> xiScale;       // per coordinate: 1 / its range squared, for that pull
};

// The search's pull towards the sampled coordinates, each measured in its own range.
constexpr double kTargetWeight = 10;

// A pair's required clearance: the margin from scene objects; links of one robot may run close by
// design (a wrist), they only must not touch.
double required(const AroundProblem& a, const CollisionWorld::Clearance& c) { return c.self ? 0.0 : a.p->o->collisionMargin; }

double aroundObjective(unsigned, const double* x, double* grad, void* data)
{
    const AroundProblem& a = *static_cast<const AroundProblem*>(data);
    if (grad) std::fill(grad + a.n, grad + a.n + a.m, 0.0);
    double f = objective(a.n, x, grad, const_cast<Problem*>(a.p));
    if (a.xiTarget)
        for (unsigned j = 0; j < a.m; ++j) {
            const double d = x[a.n + j] - a.xiTarget[j];
            f += kTargetWeight * a.xiScale[j] * d * d;
            if (grad) grad[a.n + j] += 2 * kTargetWeight * a.xiScale[j] * d;
        }
    if (a.penalty > 0)
        for (const auto& c : a.world->clearances(toEigen(x, a.n), a.p->o->collisionMargin + 0.05)) {
            const double short_ = required(a, c) - c.distance;
            if (short_ <= 0) continue;
            f += a.penalty * short_ * short_;
            if (grad)
                for (unsigned k = 0; k < a.n; ++k) grad[k] -= 2 * a.penalty * short_ * c.gradient[k];
        }
    return f;
}

// The reached pose less the nullspace's pose at the coordinates xi (position; rotation weighted).
void poseError(const AroundProblem& a, const Pose& reached, const double* xi, double* r)
{
    const Pose target = a.p->skill->fromCoordinates(xi);
    const Vec3 dt = reached.t - target.t, dw = a.p->o->lengthScale * logSO3(reached.R * target.R.transpose());
    for (int i = 0; i < 3; ++i) {
        r[i] = dt[i];
        r[3 + i] = dw[i];
    }
}

void aroundPose(unsigned six, double* result, unsigned, const double* x, double* grad, void* data)
{
    const AroundProblem& a = *static_cast<const AroundProblem*>(data);
    const unsigned nz = a.n + a.m;
    const Pose reached = relativeOf(*a.p, toEigen(x, a.n));
    poseError(a, reached, x + a.n, result);
    if (!grad) return;
    // In q: the Jacobian taken to the fixed frame (the rotation error's own Jacobian is near 1 at a solution).
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = jacobian(*a.p->chain, toEigen(x, a.n));
    const Mat3& B = a.p->baseToFixed;
    for (unsigned k = 0; k < a.n; ++k) {
        const Vec3 v = B * J.block<3, 1>(0, k), w = a.p->o->lengthScale * (B * J.block<3, 1>(3, k));
        for (int i = 0; i < 3; ++i) {
            grad[i * nz + k] = v[i];
            grad[(3 + i) * nz + k] = w[i];
        }
    }
    // In xi: central differences of the nullspace's chart (the reached pose does not depend on xi).
    std::vector<double> xi(x + a.n, x + nz);
    double rp[6], rm[6];
    for (unsigned j = 0; j < a.m; ++j) {
        const double h = 1e-6, keep = xi[j];
        xi[j] = keep + h;
        poseError(a, reached, xi.data(), rp);
        xi[j] = keep - h;
        poseError(a, reached, xi.data(), rm);
        xi[j] = keep;
        for (unsigned i = 0; i < six; ++i) grad[i * nz + a.n + j] = (rp[i] - rm[i]) / (2 * h);
    }
}

void aroundClearances(unsigned pairs, double* result, unsigned, const double* x, double* grad, void* data)
{
    const AroundProblem& a = *static_cast<const AroundProblem*>(data);
    const auto c = a.world->clearances(toEigen(x, a.n), a.p->o->collisionMargin + 0.05);
    const unsigned nz = a.n + a.m;
    for (unsigned i = 0; i < pairs; ++i) {
        result[i] = required(a, c[i]) - c[i].distance;
        if (!grad) continue;
        for (unsigned k = 0; k < nz; ++k) grad[i * nz + k] = k < a.n ? -c[i].gradient[k] : 0.0;
    }
}

// One solve in (q, xi) from z; with a penalty the clearances are pushed up in the objective (the
// linearised constraints of a deep penetration are often incompatible), without they are constraints.
void solveInCoordinates(AroundProblem& a, Eigen::VectorXd& z, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                        double penalty, double timeoutMs)
{
    const unsigned nz = a.n + a.m;
    a.penalty = penalty;
    nlopt_opt opt = slsqp(nz, lo, hi, timeoutMs);
    nlopt_set_min_objective(opt, aroundObjective, &a);
    const double poseTol[6] = {1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7};
    nlopt_add_equality_mconstraint(opt, 6, aroundPose, &a, poseTol);
    const unsigned pairs = penalty > 0 ? 0 : unsigned(a.world->clearanceCount());
    const std::vector<double> pairTol(pairs, 1e-6);
    if (pairs) nlopt_add_inequality_mconstraint(opt, pairs, aroundClearances, &a, pairTol.data());
    double f = 0;
    nlopt_optimize(opt, z.data(), &f);  // any result code: the checks decide
    nlopt_destroy(opt);
}

// SLSQP stops near the set, not on it: damped Gauss-Newton steps (least norm, bounds clamped, only steps
// that shrink the error kept) on the six pose equalities in (q, xi) take the reached pose onto the
// nullspace's pose at xi.
void polishOnNullspace(AroundProblem& a, Eigen::VectorXd& z, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
    const unsigned nz = a.n + a.m;
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> G(6, nz);
    Eigen::Matrix<double, 6, 1> r, trial;
    aroundPose(6, r.data(), nz, z.data(), G.data(), &a);
    double damping = 1e-6;
    for (int it = 0; it < 30 && r.norm() > 1e-11; ++it) {
        const Eigen::MatrixXd GGt = G * G.transpose() + damping * Eigen::MatrixXd::Identity(6, 6);
        const Eigen::VectorXd next = (z - G.transpose() * GGt.ldlt().solve(r)).cwiseMax(lo).cwiseMin(hi);
        aroundPose(6, trial.data(), nz, next.data(), nullptr, &a);
        if (trial.norm() < r.norm()) {
            z = next;
            aroundPose(6, r.data(), nz, z.data(), G.data(), &a);
            damping = std::max(1e-12, damping / 10);
        } else {
            damping *= 10;
        }
    }
}

PrioritySolution solveAround(const Problem& p, const Eigen::VectorXd& start, const CollisionWorld& world, double timeoutMs,
                             const double* xiTarget = nullptr)
{
    const auto began = Clock::now();
    const KinematicChain& chain = *p.chain;
    const NullspaceModel& skill = *p.skill;
    AroundProblem a{&p, &world, unsigned(chain.dof()), unsigned(skill.dof()), 0, nullptr, {}};
    if (a.m == 0) return checked(p, start, world);  // a single pose: nothing to move along
    const unsigned nz = a.n + a.m;
    Eigen::VectorXd lo(nz), hi(nz), z(nz);
    jointBounds(chain, start, lo.data(), hi.data(), z.data());
    std::vector<double> xi(a.m);
    if (xiTarget) std::copy(xiTarget, xiTarget + a.m, xi.begin());
    else skill.toCoordinates(relativeOf(p, start), xi.data());
    a.xiTarget = xiTarget;
    for (unsigned j = 0; j < a.m; ++j) {
        const Coordinate& c = skill.coordinates()[j];
        lo[a.n + j] = c.lo;
        hi[a.n + j] = c.hi;
        z[a.n + j] = std::clamp(xi[j], c.lo, c.hi);
        const double range = std::isfinite(c.hi - c.lo) && c.hi > c.lo ? c.hi - c.lo : 2 * M_PI;
        a.xiScale.push_back(1 / (range * range));
    }
    // Out of the obstacle first (penalty), then the margin held as constraints from there.
    solveInCoordinates(a, z, lo, hi, 1e4, timeoutMs / 2);
    const double left = timeoutMs - std::chrono::duration<double, std::milli>(Clock::now() - began).count() / detail::budgetMs(1);
    if (left > 0) solveInCoordinates(a, z, lo, hi, 0, left);
    polishOnNullspace(a, z, lo, hi);
    return checked(p, z.head(a.n), world);
}

PrioritySolution solveFrom(Problem& p, const CollisionWorld& world, Rng& rng, const std::vector<Eigen::VectorXd>& firstStarts)
{
    const auto start = Clock::now();
    auto elapsedMs = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - start).count() / detail::budgetMs(1); };
    const PrioritySolveOptions& o = *p.o;
    PrioritySolution best;
    double bestCost = std::numeric_limits<double>::infinity();
    std::map<std::string, long> reasons;
    auto consider = [&](const Eigen::VectorXd& from) {
        const double left = o.timeoutMs - elapsedMs();
        if (left <= 0) return;
        PrioritySolution s = optimise(p, from, world, left);
        // The nearest optimum collides: solve again from it with the clearances as constraints, which
        // steers the arm around the obstacle inside the nullspace; if that fails, the pair is the reason.
        if (!s.solved && !collidingNames(s.reason).empty() && o.timeoutMs - elapsedMs() > 0) {
            PrioritySolution around = solveAround(p, s.q, world, o.timeoutMs - elapsedMs());
            if (around.solved) s = around;
        }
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

PrioritySolution searchInNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                                   const Pose& fixedPose, const Eigen::VectorXd& start, const PrioritySolveOptions& o,
                                   const std::vector<double>& towards)
{
    if (!towards.empty() && towards.size() != size_t(skill.dof()))
        throw std::invalid_argument("the search's coordinates do not match the skill's degrees of freedom");
    Problem p = problemFor(chain, skill, fixedPose, start, o);
    PrioritySolution s = solveAround(p, start, world, o.timeoutMs, towards.empty() ? nullptr : towards.data());
    if (s.solved) s.motion = (s.q - start).norm();
    return s;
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
