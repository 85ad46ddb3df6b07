#include "nullspace_studio/skills/skill_solver.h"

#include "nullspace_studio/error.h"

#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/skills/priority_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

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

std::string hopelessReason(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                           const Pose& fixedPose, Rng& rng, int draws)
{
    if (draws <= 0) return "";
    const ReachBall ball = reachBall(chain);
    int beyond = 0;
    double nearest = HUGE_VAL;
    std::map<std::string, long> blockers;  // "link - object" met, counted
    for (int k = 0; k < draws; ++k) {
        const Pose tcp = fixedPose * skill.sample(rng);
        const double away = (tcp.t - ball.centre).norm();
        if (away > ball.radius + 1e-6) {
            ++beyond;
            nearest = std::min(nearest, away);
        } else if (const auto hit = world.carriedCollision(tcp)) {
            ++blockers[hit->first + " - " + hit->second];
        } else {
            return "";  // a pose that some joint values may reach
        }
    }
    char text[200];
    const std::string& centre = chain.model->links[size_t(ball.link)].name;
    if (beyond == draws) {
        std::snprintf(text, sizeof text, "out of reach: every pose of the skill lies %.2f m or more from %s; the chain reaches %.2f m from it",
                      nearest, centre.c_str(), ball.radius);
        return text;
    }
    const std::string met = mostFrequentReason(blockers);
    if (beyond == 0) return "blocked: at every pose of the skill the hand meets the scene (" + met + ")";
    std::snprintf(text, sizeof text, "no pose of the skill is free: %d of %d drawn beyond the chain's reach, the others meeting the scene (",
                  beyond, draws);
    return text + met + ")";
}

namespace {

// The set's tangent at the pose the chain reaches (a column per skill coordinate): the twist, in the
// base frame and in the Jacobian's convention (v; omega), of the set's pose as each coordinate grows.
Eigen::MatrixXd setTangent(const NullspaceModel& skill, const Pose& fixedPose, const Pose& reached)
{
    const int m = skill.dof();
    std::vector<double> xi(static_cast<size_t>(m));
    skill.toCoordinates(fixedPose.inverse() * reached, xi.data());
    const Pose at = fixedPose * skill.fromCoordinates(xi.data());
    Eigen::MatrixXd T(6, m);
    const double h = 1e-6;
    for (int j = 0; j < m; ++j) {
        std::vector<double> moved = xi;
        const Coordinate& c = skill.coordinates()[size_t(j)];
        const double step = moved[size_t(j)] + h > c.hi ? -h : h;  // inside the bounds
        moved[size_t(j)] += step;
        const Pose next = fixedPose * skill.fromCoordinates(moved.data());
        T.col(j).head<3>() = (next.t - at.t) / step;
        T.col(j).tail<3>() = logSO3(next.R * at.R.transpose()) / step;
    }
    return T;
}

} // namespace

bool pushClearOnSet(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                    Eigen::VectorXd& q, const SkillSolveOptions& o, IkOptions ik)
{
    // Each round, the least step of the joints and the skill's coordinates together that parts the
    // colliding pairs by their depth and 2 mm more (their contacts' gradients G) while the hand moves
    // along the set (J dq = T dxi: to first order it stays on it), joints resting on a limit the step would
    // cross held; then IK onto the set from there for what the first order missed. Only the colliding
    // pairs' contacts are computed, not a distance per near pair.
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    const int n = chain.dof(), m = skill.dof();
    ik.iterationsPerStart = 1 << 20;  // back onto the set near the pushed pose, never restarted far away
    double depth = HUGE_VAL;          // the colliding pairs' depths summed: a push that does not lessen it is given up
    for (int round = 0; round < o.pushRounds; ++round) {
        const std::vector<CollisionWorld::Contact> hits = world.collisions(q);
        if (hits.empty()) return true;
        const int k = int(hits.size());
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(k + 6, n + m);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(k + 6);
        for (int i = 0; i < k; ++i) {
            A.block(i, 0, 1, n) = hits[size_t(i)].clearance.gradient.transpose();
            b[i] = 0.002 - hits[size_t(i)].clearance.distance;
        }
        if (b.head(k).sum() >= depth) return false;
        depth = b.head(k).sum();
        if (A.topRows(k).isZero()) return false;  // a pair the chain cannot part
        A.block(k, 0, 6, n) = jacobian(chain, q);
        A.block(k, n, 6, m) = -setTangent(skill, fixedPose, forwardKinematics(chain, q));
        Eigen::VectorXd step;
        for (int pass = 0; pass < 2; ++pass) {
            Eigen::MatrixXd AAt = A * A.transpose();
            AAt.diagonal().array() += 1e-6;
            step = A.transpose() * AAt.ldlt().solve(b);
            bool blocked = false;
            for (int j = 0; j < n; ++j)
                if ((q[j] <= lo[j] + 1e-9 && step[j] < 0) || (q[j] >= hi[j] - 1e-9 && step[j] > 0)) {
                    A.col(j).setZero();
                    blocked = true;
                }
            if (!blocked) break;
        }
        Eigen::VectorXd dq = step.head(n);
        const double largest = dq.cwiseAbs().maxCoeff();
        if (!std::isfinite(largest) || largest < 1e-9) return false;
        if (largest > 0.3) dq *= 0.3 / largest;
        q = (q + dq).cwiseMax(lo).cwiseMin(hi);
        const IkResult r = solveIkOntoSet(chain, skill, fixedPose, q, ik);
        if (!r.solved) return false;
        q = r.q;
    }
    return world.collisions(q).empty();
}

namespace {

// Stops the call with Cancelled when the caller says so.
void askToGoOn(const SkillSolveOptions& o)
{
    if (o.keepGoing && !o.keepGoing()) throw Cancelled();
}


// Why joint values on the set are not a solution ("" when they are): where their links collide and
// `pushes` (a call's count, nullptr: none) is under options.pushes, after pushing them clear (q is then
// where the push got to, when it succeeded).
std::string verifiedOrPushed(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                             const SkillSolveOptions& o, const IkOptions& ik, int* pushes, Eigen::VectorXd& q)
{
    const std::string why = rejectionOf(chain, world, skill, fixedPose, q, o.nullspaceTolerance);
    if (why.empty() || !pushes || *pushes >= o.pushes || why.rfind("collision ", 0) != 0) return why;
    ++*pushes;
    Eigen::VectorXd pushed = q;
    if (!pushClearOnSet(chain, world, skill, fixedPose, pushed, o, ik) ||
        !rejectionOf(chain, world, skill, fixedPose, pushed, o.nullspaceTolerance).empty()) return why;
    q = pushed;
    return "";
}

// Coordinates a random step from `here`: each by up to `reach` of its range (a full turn when unbounded),
// within its bounds.
void stepAway(const NullspaceModel& skill, const std::vector<double>& here, double reach, Rng& rng, std::vector<double>& towards)
{
    for (size_t j = 0; j < here.size(); ++j) {
        const Coordinate& c = skill.coordinates()[j];
        const double range = std::isfinite(c.hi - c.lo) && c.hi > c.lo ? c.hi - c.lo : 2 * M_PI;
        towards[j] = std::clamp(here[j] + std::uniform_real_distribution<double>(-reach, reach)(rng) * range, c.lo, c.hi);
    }
}

// From where IK towards a sampled pose got to, the joints and the skill's coordinates solved together,
// pulled to the sample's coordinates: the nearest feasible pose of the set to each sample.
// `searches` tries; with `seedSolves` (the seed is the previous solution) they begin with a step of a walk.
void searchNullspace(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                     const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o,
                     bool seedSolves, int searches, SkillSolution& out)
{
    PrioritySolveOptions po;
    // Without a solution to walk from, the first one is the hard one: twice the time.
    po.timeoutMs = seedSolves ? o.searchMs : 2 * o.searchMs;
    std::vector<double> towards(size_t(skill.dof()));
    std::vector<double> here(size_t(skill.dof()));
    if (seedSolves) skill.toCoordinates(fixedPose.inverse() * forwardKinematics(chain, seed), here.data());
    for (int k = 0; k < searches && !out.solved; ++k) {
        askToGoOn(o);
        const Pose sample = skill.sample(rng);
        skill.toCoordinates(sample, towards.data());
        // When the seed is itself a solution (the previous one), every other try is a step of a walk over
        // the set from there: towards coordinates a fifth of each range away at most, the nearest feasible
        // pose to them; the others start from where IK towards the sample got to (anywhere in the arm's
        // range), pulled to the sample's coordinates.
        const bool walk = seedSolves && k % 2 == 0;
        if (walk) stepAway(skill, here, 0.2, rng, towards);
        Eigen::VectorXd start = seed;
        if (!walk) {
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

// Up to `attempts` sampled poses solved by IK; the nearest feasible one to the seed is kept in `best`.
// With `ontoSet`, a sampled pose out of reach is followed onto the set from where IK got to (the
// chain lands where it meets the set nearest that pose): a solution of the nullspace search.
void solveSampled(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                  const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o, int attempts, bool ontoSet, int& found,
                  double& bestMotion, SkillSolution& best)
{
    int pushes = 0;
    for (int attempt = 0; attempt < attempts && found < o.candidates; ++attempt) {
        askToGoOn(o);
        const Pose x = skill.sample(rng);
        IkOptions ik;
        ik.seed = rng();
        ik.timeoutMs = ontoSet ? o.setIkMs : o.ikMs;
        IkResult r = solveIk(chain, fixedPose * x, seed, ik);
        bool landed = false;
        if (!r.solved && ontoSet && r.q.size() == chain.dof() && r.q.allFinite()) {
            r = solveIkOntoSet(chain, skill, fixedPose, r.q, ik);
            landed = r.solved;
        }
        if (!r.solved) { ++best.rejected["out of reach (no joint solution within the limits)"]; continue; }
        const int pushed = pushes;
        if (const std::string why = verifiedOrPushed(chain, world, skill, fixedPose, o, ik, ontoSet ? &pushes : nullptr, r.q);
            !why.empty()) {
            ++best.rejected[why];
            continue;
        }
        landed = landed || pushes > pushed;
        ++found;
        const double motion = (r.q - seed).norm();
        if (motion < bestMotion) {
            bestMotion = motion;
            best.solved = true;
            best.bySearch = landed;
            best.q = r.q;
            best.reached = fixedPose.inverse() * forwardKinematics(chain, r.q);
        }
    }
}

// From a previous solution, steps of a walk over the set by IK alone: towards coordinates a random step
// away (a tenth of each range at most, shrinking after each failure to a hundredth), onto the set from where IK got
// to when that pose is out of reach. A step must move (a solution is never the seed again).
bool walkByIk(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
              const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o, SkillSolution& out)
{
    const size_t dof = size_t(skill.dof());
    if (dof == 0) return false;
    std::vector<double> here(dof), towards(dof);
    skill.toCoordinates(fixedPose.inverse() * forwardKinematics(chain, seed), here.data());
    double reach = 0.1;
    int pushes = 0;
    for (int k = 0; k < o.walkSteps; ++k, reach = std::max(0.01, 0.85 * reach)) {
        askToGoOn(o);
        stepAway(skill, here, reach, rng, towards);
        IkOptions ik;
        ik.seed = rng();
        ik.timeoutMs = o.setIkMs;
        ik.iterationsPerStart = 1 << 20;  // a step of a walk never restarts far away
        IkResult r = solveIk(chain, fixedPose * skill.fromCoordinates(towards.data()), seed, ik);
        bool landed = r.solved;
        if (!r.solved && r.q.size() == chain.dof() && r.q.allFinite()) landed = (r = solveIkOntoSet(chain, skill, fixedPose, r.q, ik)).solved;
        if (!landed || (r.q - seed).cwiseAbs().maxCoeff() < 1e-3) {
            ++out.rejected[landed ? "walk: no step away from the last solution" : "walk: out of reach"];
            continue;
        }
        if (const std::string why = verifiedOrPushed(chain, world, skill, fixedPose, o, ik, &pushes, r.q); !why.empty()) {
            ++out.rejected["walk: " + why];
            continue;
        }
        if ((r.q - seed).cwiseAbs().maxCoeff() < 1e-3) {  // pushed back to where it began
            ++out.rejected["walk: no step away from the last solution"];
            continue;
        }
        out.solved = out.bySearch = true;
        out.q = r.q;
        out.reached = fixedPose.inverse() * forwardKinematics(chain, r.q);
        return true;
    }
    return false;
}

} // namespace

SkillSolution solveSkillPose(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                             const Pose& fixedPose, const Eigen::VectorXd& seed, Rng& rng, const SkillSolveOptions& o)
{
    SkillSolution best;
    double bestMotion = HUGE_VAL;
    int found = 0;
    const bool search = o.searches > 0;
    // From a previous solution, a walk over the set first: where little of the set is reachable, sampled
    // poses mostly fail and a step from a solution rarely does.
    const bool seedSolves = search && rejectionOf(chain, world, skill, fixedPose, seed, o.nullspaceTolerance).empty();
    // Unless the seed solves, a call that cannot succeed is told apart first; its draws have a seed of their
    // own, so that they change nothing the solver draws.
    if (!seedSolves && o.hopelessDraws > 0) {
        Rng own(0x6e756c6cULL);
        if (std::string why = hopelessReason(chain, world, skill, fixedPose, own, o.hopelessDraws); !why.empty()) {
            best.hopeless = true;
            best.rejected[why] = o.hopelessDraws;
            return best;
        }
    }
    if (seedSolves && o.candidates <= 1 && walkByIk(chain, world, skill, fixedPose, seed, rng, o, best)) return best;
    // Sampled poses (with the search: each followed onto the set when out of reach; without a solution
    // to walk from, `landings` of them), also to gather `candidates` feasible ones to choose the nearest from.
    solveSampled(chain, world, skill, fixedPose, seed, rng, o, search && !seedSolves ? o.landings : o.attempts, search, found,
                 bestMotion, best);
    // Where none of them is feasible (collisions, mostly), the prioritised search steers round them;
    // without a solution to walk from, the first one is the hard one: four times the tries.
    if (!best.solved && search)
        searchNullspace(chain, world, skill, fixedPose, seed, rng, o, seedSolves, seedSolves ? o.searches : 4 * o.searches, best);
    return best;
}

SkillSolveRun solveSkillPoses(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill,
                              const Pose& fixedPose, long count, unsigned long long seed, const SkillSolveOptions& options)
{
    if (count <= 0) throw std::invalid_argument("the number of solutions must be positive");
    Rng rng(seed);
    Eigen::VectorXd from = chain.midpoint();
    SkillSolveRun run;
    for (long i = 0; i < count; ++i) {
        askToGoOn(options);
        SkillSolution s = solveSkillPose(chain, world, skill, fixedPose, from, rng, options);
        for (const auto& [why, n] : s.rejected) run.rejected[why] += n;
        if (s.hopeless) break;  // so is every other call: the verdict does not depend on the seed
        if (!s.solved) continue;
        from = s.q;
        run.bySearch += s.bySearch;
        run.solutions.push_back(std::move(s));
    }
    return run;
}

} // namespace nss
