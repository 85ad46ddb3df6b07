#include "nullspace_studio/skills/reach_map.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

namespace nss {

const char* reachName(Reach r)
{
    switch (r) {
    case Reach::Reached: return "reached";
    case Reach::OutOfReach: return "out of reach";
    case Reach::JointLimits: return "joint limits";
    case Reach::Collision: return "collision";
    }
    return "";
}

long ReachMap::count(Reach r) const
{
    long n = 0;
    for (size_t i = 0; i < judged; ++i) n += points[i].verdict == r;
    return n;
}

double sharePercent(double share) { return std::round(1000 * share) / 10; }

double ReachMap::share() const { return judged ? double(reached()) / double(judged) : 0.0; }

std::map<std::string, long> ReachMap::why() const
{
    std::map<std::string, long> out;
    for (size_t i = 0; i < judged; ++i)
        if (points[i].verdict != Reach::Reached) ++out[points[i].why];
    return out;
}

std::map<std::string, long> ReachMap::verdicts() const
{
    std::map<std::string, long> out;
    for (size_t i = 0; i < judged; ++i) ++out[reachName(points[i].verdict)];
    return out;
}

namespace {

int threadsFor(int asked)
{
    if (asked > 0) return asked;
    return std::max(1, int(std::thread::hardware_concurrency()));
}

// Runs work(i) for i in [begin, end) on `threads` threads (the caller's one of them). The caller's thread
// asks keepGoing between its items; the others stop at the next item once it says no. The first exception
// thrown is rethrown here, after every thread has stopped.
template <class Work>
void inParallel(size_t begin, size_t end, int threads, const std::function<bool()>& keepGoing, const Work& work)
{
    std::atomic<size_t> next{begin};
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
    std::mutex failureLock;
    auto run = [&](bool caller) {
        try {
            for (size_t i; !stop && (i = next++) < end;) {
                if (caller && keepGoing && !keepGoing()) throw Cancelled();
                work(i);
            }
        } catch (...) {
            stop = true;
            std::lock_guard<std::mutex> guard(failureLock);
            if (!failure) failure = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    const size_t helpers = std::min<size_t>(size_t(std::max(0, threads - 1)), end - begin > 8 ? (end - begin) / 8 : 0);
    for (size_t t = 0; t < helpers; ++t) pool.emplace_back(run, false);
    run(true);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// A pose as the neighbour search compares them: position (m) and unit quaternion, sign-free.
struct Key
{
    Vec3 t;
    Quat q;
};
// Squared distance: position in metres plus 0.1 m per radian of turn (small turns).
double distance2(const Key& a, const Key& b)
{
    const double dot = std::min(1.0, std::abs(a.q.dot(b.q)));
    return (a.t - b.t).squaredNorm() + 0.01 * 8 * (1 - dot);
}

// The state of one map being judged.
struct Judge
{
    Judge(const KinematicChain& c, const CollisionWorld& w, const Pose& f, const ReachOptions& opt, ReachMap& m)
        : chain(c), world(w), fixedPose(f), o(opt), map(m)
    {
    }
    const KinematicChain& chain;
    const CollisionWorld& world;
    const Pose& fixedPose;
    const ReachOptions& o;
    ReachMap& map;
    ReachBall ball = reachBall(chain);
    Eigen::VectorXd lo = chain.lower(), hi = chain.upper(), mid = chain.midpoint();
    std::vector<Key> keys;                  // in the chain's base frame
    // A solution within the limits for each point (reached, or colliding), else empty: written by the point's
    // own judge only, read for its neighbours only where no thread writes (earlier rounds, a snapshot).
    std::vector<Eigen::VectorXd> solutions;
    std::vector<char> settled;              // decided without IK (beyond the reach ball, the hand in the scene)
    std::string beyondBall;                 // the reason for a pose outside the chain's reach ball

    IkOptions ikOptions(uint64_t seed) const
    {
        IkOptions ik;
        ik.tolerance = o.tolerance;
        ik.timeoutMs = 50;  // a guard only: the starts and iterations bound it, so that verdicts do not depend on load
        ik.iterationsPerStart = o.iterations;
        ik.starts = 1;
        ik.stall = 0.02;
        ik.seed = seed;
        return ik;
    }

    Eigen::VectorXd randomJoints(std::mt19937_64& rng) const
    {
        Eigen::VectorXd q(chain.dof());
        for (int k = 0; k < chain.dof(); ++k) {
            const double a = std::isfinite(lo[k]) ? lo[k] : -M_PI, b = std::isfinite(hi[k]) ? hi[k] : M_PI;
            q[k] = std::uniform_real_distribution<double>(a, b)(rng);
        }
        return q;
    }

    // The solutions (`known`) of the nearest of the `pool` points that have one, nearest first, at most
    // options.neighbours; `lonely`: none of the nearest few pool points has one (a region out of reach).
    // `reachedNear`: one of them is reached.
    std::vector<Eigen::VectorXd> neighbourSeeds(size_t i, const std::vector<size_t>& pool, const std::vector<Eigen::VectorXd>& known,
                                                bool& lonely, bool& reachedNear) const
    {
        const int wanted = std::max(0, o.neighbours), looked = std::max(6, 2 * wanted);
        std::vector<std::pair<double, size_t>> nearest;  // (distance, index), the `looked` nearest
        nearest.reserve(size_t(looked) + 1);
        for (size_t j : pool) {
            const double d = distance2(keys[i], keys[j]);
            if (int(nearest.size()) == looked && d >= nearest.back().first) continue;
            nearest.insert(std::upper_bound(nearest.begin(), nearest.end(), std::pair{d, j}), {d, j});
            if (int(nearest.size()) > looked) nearest.pop_back();
        }
        std::vector<Eigen::VectorXd> seeds;
        for (const auto& [d, j] : nearest)
            if (known[j].size() && int(seeds.size()) < wanted) seeds.push_back(known[j]);
        lonely = !nearest.empty() && seeds.empty();
        reachedNear = false;
        for (const auto& [d, j] : nearest) reachedNear = reachedNear || map.points[j].verdict == Reach::Reached;
        return seeds;
    }

    // The joint furthest outside its limits, as the reason.
    std::string limitReason(const Eigen::VectorXd& q) const
    {
        int worst = -1;
        double beyond = 0;
        for (int k = 0; k < chain.dof(); ++k) {
            const double b = std::max(lo[k] - q[k], q[k] - hi[k]);
            if (b > beyond) {
                beyond = b;
                worst = k;
            }
        }
        if (worst < 0) return "joint limits";
        return "joint limits: " + chain.model->joints[size_t(chain.variables[size_t(worst)])].name;
    }

    // Revolute joints outside their limits turned by whole turns into them (the same pose); false when one
    // cannot be.
    bool wrapIntoLimits(Eigen::VectorXd& q) const
    {
        for (int k = 0; k < chain.dof(); ++k) {
            if (q[k] >= lo[k] - 1e-9 && q[k] <= hi[k] + 1e-9) continue;
            if (chain.model->joints[size_t(chain.variables[size_t(k)])].type == JointType::Prismatic) return false;
            const double turned = q[k] + 2 * M_PI * std::ceil((lo[k] - q[k]) / (2 * M_PI));
            if (!(turned <= hi[k] + 1e-9)) return false;
            q[k] = std::min(turned, hi[k]);
        }
        return true;
    }

    // A redundant chain's colliding solution pushed clear along its self-motion (the tool held at the
    // pose): steps that part the colliding pairs by their depth and 2 mm more while J dq = 0, each
    // followed back onto the pose by IK. True when q ends clear and on the pose.
    bool pushClear(const Pose& target, Eigen::VectorXd& q, uint64_t seed) const
    {
        const int n = chain.dof();
        double depth = HUGE_VAL;
        for (int round = 0; round < 4; ++round) {
            const std::vector<CollisionWorld::Contact> hits = world.collisions(q);
            if (hits.empty()) return true;
            const int k = int(hits.size());
            Eigen::MatrixXd A(k + 6, n);
            Eigen::VectorXd b = Eigen::VectorXd::Zero(k + 6);
            for (int r = 0; r < k; ++r) {
                A.row(r) = hits[size_t(r)].clearance.gradient.transpose();
                b[r] = 0.002 - hits[size_t(r)].clearance.distance;
            }
            if (b.head(k).sum() >= depth || A.topRows(k).isZero()) return false;
            depth = b.head(k).sum();
            A.bottomRows(6) = jacobian(chain, q);
            Eigen::MatrixXd AAt = A * A.transpose();
            AAt.diagonal().array() += 1e-6;
            Eigen::VectorXd dq = A.transpose() * AAt.ldlt().solve(b);
            const double largest = dq.cwiseAbs().maxCoeff();
            if (!std::isfinite(largest) || largest < 1e-9) return false;
            if (largest > 0.3) dq *= 0.3 / largest;
            const IkResult r = solveIk(chain, target, (q + dq).cwiseMax(lo).cwiseMin(hi), ikOptions(seed + uint64_t(round)));
            if (!r.solved) return false;
            q = r.q;
        }
        return world.collisions(q).empty();
    }

    // What one solution within the limits gives: reached (true), or the pair it collides in, counted.
    bool accept(size_t i, const Pose& target, Eigen::VectorXd q, uint64_t seed, std::map<std::string, long>& collided)
    {
        if (o.collisions)
            if (const auto hit = world.firstCollision(q)) {
                if (solutions[i].size() == 0) solutions[i] = q;
                long tried = 0;
                for (const auto& [why, count] : collided) tried += count;
                if (chain.dof() <= 6 || tried >= o.pushes || !pushClear(target, q, seed)) {
                    ++collided[collisionReason(*hit)];
                    return false;
                }
            }
        ReachPoint& p = map.points[i];
        p.verdict = Reach::Reached;
        p.why.clear();
        p.q = q;
        solutions[i] = std::move(q);
        return true;
    }

    // The nearest few points to point i among all (itself left out), nearest first.
    std::vector<size_t> nearestOf(size_t i) const
    {
        const size_t looked = size_t(std::max(6, 2 * o.neighbours));
        std::vector<std::pair<double, size_t>> nearest;
        for (size_t j = 0; j < keys.size(); ++j) {
            if (j == i) continue;
            const double d = distance2(keys[i], keys[j]);
            if (nearest.size() == looked && d >= nearest.back().first) continue;
            nearest.insert(std::upper_bound(nearest.begin(), nearest.end(), std::pair{d, j}), {d, j});
            if (nearest.size() > looked) nearest.pop_back();
        }
        std::vector<size_t> out;
        for (const auto& [d, j] : nearest) out.push_back(j);
        return out;
    }

    // A flood pass on point i: tried from the solutions (`known`) of its reached `nearby` points, at most
    // options.neighbours of them; only a reached verdict changes it (colliding solutions are not pushed).
    void judgeFrom(size_t i, const std::vector<size_t>& nearby, const std::vector<Eigen::VectorXd>& known)
    {
        const Pose target = fixedPose * map.points[i].pose;
        std::mt19937_64 rng(o.seed * 0x9e3779b97f4a7c15ULL + i + 0x5bd1e995ULL);
        std::map<std::string, long> collided{{"", long(o.pushes)}};  // no pushes: the rounds pushed this pose
        int used = 0;
        for (size_t j : nearby) {
            if (!known[j].size() || used++ >= o.neighbours) continue;
            IkOptions ik = ikOptions(rng());
            ik.iterationsPerStart *= 4;  // poses at the edge of the reached region converge slowly
            ik.stall = 0.005;
            const IkResult r = solveIk(chain, target, known[j], ik);
            if (r.solved && accept(i, target, r.q, rng(), collided)) return;
        }
    }

    // Judges point i from the solutions of its nearest `pool` points, then from the limits' middle and
    // random joint values.
    void judge(size_t i, const std::vector<size_t>& pool, const std::vector<Eigen::VectorXd>& known)
    {
        ReachPoint& p = map.points[i];
        const Pose target = fixedPose * p.pose;
        if ((target.t - ball.centre).norm() > ball.radius + 1e-6) {
            p.verdict = Reach::OutOfReach;
            p.why = beyondBall;
            settled[i] = 1;
            return;
        }
        if (o.collisions)
            if (const auto hit = world.carriedCollision(target)) {
                p.verdict = Reach::Collision;
                p.why = collisionReason(*hit);
                settled[i] = 1;
                return;
            }
        bool lonely = false, reachedNear = false;
        const std::vector<Eigen::VectorXd> seeds = neighbourSeeds(i, pool, known, lonely, reachedNear);
        // Where no neighbour is reached, two colliding solutions decide (the flood passes try again from
        // the reached ones later); next to a reached one, options.collisionTries.
        const long collisionTries = reachedNear || pool.empty() ? o.collisionTries : std::min(2, o.collisionTries);
        std::mt19937_64 rng(o.seed * 0x9e3779b97f4a7c15ULL + i);
        const int fromNeighbours = int(seeds.size()), fresh = lonely ? 2 : 1 + std::max(0, o.coldStarts);
        std::map<std::string, long> collided;
        double bestError = HUGE_VAL;
        Eigen::VectorXd best;
        // Where solutions collide, more random starts (other branches, other elbows), options.collisionTries in all.
        for (int s = 0;; ++s) {
            long collisions = 0;
            for (const auto& [why, count] : collided) collisions += count;
            const bool more = s < fromNeighbours + fresh || (collisions > 0 && collisions < collisionTries);
            if (!more) break;
            const Eigen::VectorXd start = s < fromNeighbours ? seeds[size_t(s)] : s == fromNeighbours ? mid : randomJoints(rng);
            const IkResult r = solveIk(chain, target, start, ikOptions(rng()));
            if (r.solved) {
                if (accept(i, target, r.q, rng(), collided)) return;
            } else if (r.error < bestError && r.q.allFinite()) {
                bestError = r.error;
                best = r.q;
            }
        }
        if (collided.empty()) {
            // No joint values within the limits found: whether the kinematics alone reach it (then a solution
            // turned by whole turns into the limits may be one after all).
            IkOptions free = ikOptions(rng());
            free.withinLimits = false;
            free.starts = 2;
            free.iterationsPerStart = 2 * o.iterations;
            IkResult r = solveIk(chain, target, best.size() ? best : mid, free);
            if (!r.solved && r.error < 0.01) {
                // Near: at the edge of the workspace, where the arm is stretched, steps converge slowly.
                free.starts = 1;
                free.iterationsPerStart = 10 * o.iterations;
                free.stall = 0.001;
                r = solveIk(chain, target, r.q, free);
            }
            if (!r.solved) {
                p.verdict = Reach::OutOfReach;
                p.why = "out of reach: no joint values put the tool there";
                return;
            }
            const std::string limits = limitReason(r.q);
            if (!wrapIntoLimits(r.q)) {
                p.verdict = Reach::JointLimits;
                p.why = limits;
                return;
            }
            if (accept(i, target, r.q, rng(), collided)) return;
        }
        p.verdict = Reach::Collision;
        p.why = mostFrequentReason(collided);
    }
};

} // namespace

ReachMap reachMapOf(const KinematicChain& chain, const CollisionWorld& world, const Pose& fixedPose, std::vector<Pose> poses,
                    const ReachOptions& o)
{
    const auto started = std::chrono::steady_clock::now();
    ReachMap map;
    map.points.resize(poses.size());
    for (size_t i = 0; i < poses.size(); ++i) map.points[i].pose = poses[i];
    Judge judge(chain, world, fixedPose, o, map);
    judge.solutions.resize(poses.size());
    judge.settled.assign(poses.size(), 0);
    judge.beyondBall = "out of reach: beyond the arm's reach from " + chain.model->links[size_t(std::max(0, judge.ball.link))].name;
    judge.keys.reserve(poses.size());
    for (const Pose& p : poses) {
        const Pose inBase = fixedPose * p;
        judge.keys.push_back({inBase.t, inBase.quat().normalized()});
    }
    const int threads = threadsFor(o.threads);
    auto tick = [&] {
        map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (o.progress) o.progress(map);
    };
    // Rounds of doubling size: a prefix of the draw is itself a draw over the whole set, so each round
    // refines the map everywhere and seeds the next.
    std::vector<size_t> pool;
    for (size_t begin = 0, size = 16; begin < poses.size(); begin += size, size *= 2) {
        if (o.keepGoing && !o.keepGoing()) throw Cancelled();
        const size_t end = std::min(poses.size(), begin + size);
        inParallel(begin, end, threads, o.keepGoing, [&](size_t i) { judge.judge(i, pool, judge.solutions); });
        for (size_t i = begin; i < end; ++i) pool.push_back(i);
        map.judged = end;
        tick();
    }
    // Then flood passes: a pose not reached is tried again from those of its nearest poses in the whole map
    // that are (a region reached on one side of it is usually reached across it), first from every
    // reached neighbour, then from those reached by the pass before, until a pass reaches none.
    std::vector<size_t> open;
    for (size_t i = 0; i < poses.size(); ++i)
        if (map.points[i].verdict != Reach::Reached && !judge.settled[i]) open.push_back(i);
    std::vector<std::vector<size_t>> nearby(open.size());  // each open pose's nearest poses, nearest first
    inParallel(0, open.size(), threads, o.keepGoing, [&](size_t k) { nearby[k] = judge.nearestOf(open[k]); });
    std::vector<char> fresh(poses.size(), 0);  // reached before the pass now running, or by the pass before
    for (size_t i = 0; i < poses.size(); ++i) fresh[i] = map.points[i].verdict == Reach::Reached;
    for (int pass = 0; pass < 8; ++pass) {
        std::vector<size_t> tried;  // indices into `open`
        for (size_t k = 0; k < open.size(); ++k) {
            if (map.points[open[k]].verdict == Reach::Reached) continue;
            if (std::any_of(nearby[k].begin(), nearby[k].end(), [&](size_t j) { return fresh[j] != 0; })) tried.push_back(k);
        }
        if (tried.empty()) break;
        // The solutions of the reached poses as they stand before the pass (no thread writes them during it).
        std::vector<Eigen::VectorXd> known(poses.size());
        for (size_t i = 0; i < poses.size(); ++i)
            if (map.points[i].verdict == Reach::Reached) known[i] = judge.solutions[i];
        inParallel(0, tried.size(), threads, o.keepGoing, [&](size_t t) {
            const size_t k = tried[t];
            judge.judgeFrom(open[k], nearby[k], known);
        });
        std::fill(fresh.begin(), fresh.end(), 0);
        bool any = false;
        for (size_t k : tried)
            if (map.points[open[k]].verdict == Reach::Reached) {
                fresh[open[k]] = 1;
                any = true;
            }
        if (!any) break;
        tick();
    }
    map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return map;
}

ReachMap reachMap(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                  const ReachOptions& o)
{
    if (o.count <= 0) throw std::invalid_argument("the number of poses must be positive");
    Rng rng(o.seed);
    std::vector<Pose> poses;
    poses.reserve(size_t(o.count));
    for (long i = 0; i < o.count; ++i) poses.push_back(skill.sample(rng));
    return reachMapOf(chain, world, fixedPose, std::move(poses), o);
}

namespace {

// A placement: where the fixed frame's origin stands on the plane and its turn about the base's z.
struct Spot
{
    double x = 0, y = 0, turn = 0;
    double share = -1;
};

Pose placedAt(const Pose& fixedPose, const Spot& s)
{
    Pose p;
    p.R = rotAxis(Vec3::UnitZ(), s.turn) * fixedPose.R;
    p.t = Vec3(s.x, s.y, fixedPose.t.z());
    return p;
}

} // namespace

Placement bestPlacement(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& fixedPose,
                        const PlacementOptions& w, const ReachOptions& o)
{
    if (!(std::isfinite(w.x0) && std::isfinite(w.x1) && std::isfinite(w.y0) && std::isfinite(w.y1)) || w.x1 < w.x0 || w.y1 < w.y0)
        throw std::invalid_argument("the placement rectangle must be X0,Y0,X1,Y1 with X0 <= X1 and Y0 <= Y1");
    const auto started = std::chrono::steady_clock::now();
    // The same poses at every placement (common random numbers: the shares differ by the placement alone).
    Rng rng(o.seed);
    std::vector<Pose> poses;
    for (long i = 0; i < std::max(1L, w.coarseCount); ++i) poses.push_back(skill.sample(rng));
    ReachOptions each = o;
    each.threads = 1;  // the placements are judged in parallel, each on one thread
    each.progress = nullptr;
    each.keepGoing = nullptr;
    const Vec3 home(fixedPose.t.x(), fixedPose.t.y(), 0);
    // Ties go to the placement nearest the one given: the least the operator has to move.
    auto better = [&](const Spot& a, const Spot& b) {
        if (std::abs(a.share - b.share) > 1e-12) return a.share > b.share;
        const double da = std::hypot(a.x - home.x(), a.y - home.y()), db = std::hypot(b.x - home.x(), b.y - home.y());
        if (std::abs(da - db) > 1e-9) return da < db;
        return std::abs(std::remainder(a.turn, 2 * M_PI)) < std::abs(std::remainder(b.turn, 2 * M_PI));
    };
    long tried = 0;
    auto judgeAll = [&](std::vector<Spot>& spots) {
        inParallel(0, spots.size(), threadsFor(o.threads), o.keepGoing, [&](size_t k) {
            spots[k].share = reachMapOf(chain, world, placedAt(fixedPose, spots[k]), poses, each).share();
        });
        tried += long(spots.size());
    };
    const int nx = w.x1 > w.x0 ? std::max(2, w.gridX) : 1, ny = w.y1 > w.y0 ? std::max(2, w.gridY) : 1, nt = std::max(1, w.turns);
    std::vector<Spot> grid;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nt; ++k)
                grid.push_back({nx > 1 ? w.x0 + (w.x1 - w.x0) * i / (nx - 1) : w.x0, ny > 1 ? w.y0 + (w.y1 - w.y0) * j / (ny - 1) : w.y0,
                                2 * M_PI * k / nt});
    judgeAll(grid);
    std::sort(grid.begin(), grid.end(), better);
    // A pattern search from each of the best few: steps of half a grid cell and half a turn step, halved when
    // no neighbour is better.
    std::vector<Spot> best(grid.begin(), grid.begin() + std::min<ptrdiff_t>(std::max(1, w.refine), ptrdiff_t(grid.size())));
    double dx = nx > 1 ? (w.x1 - w.x0) / (nx - 1) / 2 : 0, dy = ny > 1 ? (w.y1 - w.y0) / (ny - 1) / 2 : 0, dt = M_PI / nt;
    for (int halving = 0; halving < 4; ++halving, dx /= 2, dy /= 2, dt /= 2)
        for (int moved = 0; moved < 6; ++moved) {
            std::vector<Spot> next;
            for (const Spot& s : best)
                for (const auto& [ax, ay, at] : {std::tuple{dx, 0.0, 0.0}, {-dx, 0.0, 0.0}, {0.0, dy, 0.0}, {0.0, -dy, 0.0}, {0.0, 0.0, dt}, {0.0, 0.0, -dt}})
                    if ((ax != 0 || ay != 0 || at != 0))
                        next.push_back({std::clamp(s.x + ax, w.x0, w.x1), std::clamp(s.y + ay, w.y0, w.y1), s.turn + at});
            judgeAll(next);
            bool improved = false;
            for (size_t k = 0; k < best.size(); ++k)
                for (size_t m = 6 * k; m < 6 * k + 6; ++m)
                    if (better(next[m], best[k])) {
                        best[k] = next[m];
                        improved = true;
                    }
            if (!improved) break;
        }
    std::sort(best.begin(), best.end(), better);
    Placement out;
    out.fixedPose = placedAt(fixedPose, best.front());
    out.map = reachMap(chain, world, skill, out.fixedPose, o);
    out.share = out.map.share();
    out.placementsTried = tried + 1;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

} // namespace nss
