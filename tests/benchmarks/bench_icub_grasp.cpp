// Benchmark (issue 12): the grasp on a real iCub model (right arm and torso, from root_link to the palm),
// the cup upright at 25 positions over a table in front of the robot. At each, 10 solutions are asked for:
// sampling alone (IK of sampled poses) and sampling then the nullspace search, each call from the last
// solution (warm), and the search with every call from the limits' middle (cold). Whether a position is
// within the hand's reach is judged by an oracle that is not the solver graded (oracleReaches: a grid over
// the skill's coordinates, IK with restarts). Reports the share of the positions within reach solved and
// solutions per second (the time of the failed tries included), and what a call costs that cannot succeed
// (the cup boxed in, or out of reach) beside one that can. The model is not ours to ship: pass its model.urdf,
//   bench_icub_grasp .../icub/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf
// To study it: B_SEED (the solver's seed, default 7), B_ARM=left (the left arm, the scene mirrored), B_TRACE
// (each call of the search and its rejections), and the search's settings (B_SEARCHES ... B_PUSHROUNDS).
#include "reach_oracle.h"

#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/kinematics/robot_files.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

struct Tally
{
    int positions = 0;
    long solutions = 0, bySearch = 0;
    double seconds = 0, solvedSeconds = 0;  // all calls; the calls that found a solution
    double failedSeconds = 0;               // the calls that found none
    long failedCalls = 0;
    std::map<std::string, long> rejected;   // why tries failed, over all calls

    void add(const Tally& o)
    {
        positions += o.positions;
        solutions += o.solutions;
        bySearch += o.bySearch;
        seconds += o.seconds;
        solvedSeconds += o.solvedSeconds;
        failedSeconds += o.failedSeconds;
        failedCalls += o.failedCalls;
        for (const auto& [why, n] : o.rejected) rejected[why] += n;
    }
};

// Joint values drawn uniformly within the chain's limits.
Eigen::VectorXd randomConfiguration(const KinematicChain& chain, Rng& rng)
{
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    Eigen::VectorXd q(chain.dof());
    for (int k = 0; k < chain.dof(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
    return q;
}

// `count` calls at one cup position; warm: each from the last solution (as `solve` runs), else each from
// the limits' middle (what every first call costs).
long solveAt(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& cup,
             const SkillSolveOptions& o, int count, Tally& t, bool warm = true)
{
    Rng rng(std::getenv("B_SEED") ? std::strtoull(std::getenv("B_SEED"), nullptr, 10) : 7);
    Eigen::VectorXd seed = chain.midpoint();
    long solved = 0;
    const auto start = Clock::now();
    for (int i = 0; i < count; ++i) {
        const auto called = Clock::now();
        const SkillSolution s = solveSkillPose(chain, world, skill, cup, seed, rng, o);
        for (const auto& [why, n] : s.rejected) t.rejected[why] += n;
        if (std::getenv("B_TRACE") && o.searches > 0 && o.searches < 40) {  // each call of the search, to study it
            std::printf("      call %d from a %s: %s in %.2f ms;", i, i && solved ? "solution" : "start",
                        s.solved ? "solved" : "none", 1000 * std::chrono::duration<double>(Clock::now() - called).count());
            for (const auto& [why, n] : s.rejected) std::printf(" %ld %s;", n, why.c_str());
            std::printf("\n");
        }
        if (!s.solved) {
            t.failedSeconds += std::chrono::duration<double>(Clock::now() - called).count();
            ++t.failedCalls;
            continue;
        }
        t.solvedSeconds += std::chrono::duration<double>(Clock::now() - called).count();
        ++solved;
        t.bySearch += s.bySearch;
        if (warm) seed = s.q;
    }
    t.seconds += std::chrono::duration<double>(Clock::now() - start).count();
    t.solutions += solved;
    t.positions += solved > 0;
    return solved;
}

// The judge of "within reach", independent of the solver graded here (reach_oracle.h: NLopt's BOBYQA on
// the pose error, not our IK, no sampling, walk, push or prioritised search): a grid over the skill's
// coordinates, each pose given to it from 12 random joint configurations within the limits (a redundant
// arm has many solutions per pose, and most collide), a solution verified as every solution is (limits,
// collisions, inside the nullspace). Slow and exhaustive on purpose; a position it misses but a graded
// run solves counts as within reach too (a verified solution is proof), and is reported.
bool oracleReaches(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& cup)
{
    const auto& coords = skill.coordinates();
    const int per = coords.size() <= 2 ? 12 : coords.size() == 3 ? 6 : 4;
    std::vector<double> xi(coords.size());
    long cells = 1;
    for (size_t k = 0; k < coords.size(); ++k) cells *= per;
    bench::OracleOptions oo;
    oo.starts = 12;
    for (long cell = 0; cell < cells; ++cell) {
        long rest = cell;
        for (size_t k = 0; k < coords.size(); ++k, rest /= per)
            xi[k] = coords[k].lo + (coords[k].hi - coords[k].lo) * (0.5 + double(rest % per)) / per;
        oo.seed = 5 + uint64_t(cell);
        const auto q = bench::oracleSolve(chain, world, cup * skill.fromCoordinates(xi.data()), oo);
        if (q && rejectionOf(chain, world, skill, cup, *q, 1e-4).empty()) return true;
    }
    return false;
}

// What one check costs: the whole collision test of a configuration, at random joint values; the
// clearances within 1 cm; every colliding pair with its contact.
void reportCheckCosts(const KinematicChain& chain, const CollisionWorld& world)
{
    Rng r(3);
    const int n = 2000;
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < n; ++i) qs.push_back(randomConfiguration(chain, r));
    long hits = 0;
    const auto t0 = Clock::now();
    for (const auto& q : qs) hits += world.firstCollision(q).has_value();
    const double ms = 1000 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
    std::vector<Eigen::VectorXd> clear;
    for (const auto& q : qs)
        if (!world.firstCollision(q)) clear.push_back(q);
    const auto t1 = Clock::now();
    for (const auto& q : clear) hits += world.firstCollision(q).has_value();
    const double clearMs = 1000 * std::chrono::duration<double>(Clock::now() - t1).count() / double(std::max<size_t>(1, clear.size()));
    const auto t2 = Clock::now();
    size_t near = 0;
    for (const auto& q : qs) near += world.clearances(q, 0.01).size();
    const double clearanceMs = 1000 * std::chrono::duration<double>(Clock::now() - t2).count() / n;
    const auto t3 = Clock::now();
    size_t contacts = 0;
    for (const auto& q : qs) contacts += world.collisions(q).size();
    const double contactMs = 1000 * std::chrono::duration<double>(Clock::now() - t3).count() / n;
    std::printf("a collision check takes %.3f ms over random configurations (%zu of %d collide), %.3f ms where none does; "
                "the clearances within 1 cm %.3f ms; every colliding pair with its contact %.3f ms (%.1f pairs)\n",
                ms, n - clear.size(), n, clearMs, clearanceMs, contactMs, double(contacts) / n);
    (void)near;
}

// The search's settings, varied from the environment when studying them (defaults otherwise).
SkillSolveOptions searchOptions()
{
    SkillSolveOptions search;
    if (const char* e = std::getenv("B_SEARCHES")) search.searches = std::atoi(e);
    if (const char* e = std::getenv("B_SEARCHMS")) search.searchMs = std::atof(e);
    if (const char* e = std::getenv("B_ATTEMPTS")) search.attempts = std::atoi(e);
    if (const char* e = std::getenv("B_WALK")) search.walkSteps = std::atoi(e);
    if (const char* e = std::getenv("B_LANDINGS")) search.landings = std::atoi(e);
    if (const char* e = std::getenv("B_SETIK")) search.setIkMs = std::atof(e);
    if (const char* e = std::getenv("B_PUSHES")) search.pushes = std::atoi(e);
    if (const char* e = std::getenv("B_PUSHROUNDS")) search.pushRounds = std::atoi(e);
    return search;
}

// What a call costs that cannot succeed (the cup boxed in, where every grasp collides; the cup 2 m away)
// beside one that can (the same position without the box), each call from the limits' middle, in the same
// run; and the same hopeless calls with the verdict off (hopelessDraws = 0), as the solver was before it.
void reportHopeless(const KinematicChain& chain, const SceneObject& table, const AllowedCollisions& allowed,
                    const NullspaceModel& grasp, const SkillSolveOptions& search, double side)
{
    const Pose cup = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(-0.24, side * 0.16, 0.06));
    SceneObject box = table;
    box.name = "box";
    box.pose = cup;
    box.shape.size = Vec3(0.25, 0.25, 0.25);
    const CollisionWorld boxed(chain, {table, box}, &allowed), open(chain, {table}, &allowed);
    Pose far = cup;
    far.t.x() -= 2;
    SkillSolveOptions before = search;
    before.hopelessDraws = 0;
    const int calls = 5;
    auto perCall = [&](const CollisionWorld& world, const Pose& at, const SkillSolveOptions& o, const char* what) {
        Tally t;
        solveAt(chain, world, grasp, at, o, calls, t, false);
        std::printf("%-44s %ld of %d solved, %7.1f ms per call; %s\n", what, t.solutions, calls, 1000 * t.seconds / calls,
                    mostFrequentReason(t.rejected).c_str());
        return t.seconds / calls;
    };
    const double solvable = perCall(open, cup, search, "solvable (no box), each from the middle:");
    const double hopeless = perCall(boxed, cup, search, "the cup boxed in:");
    const double distant = perCall(open, far, search, "the cup 2 m away:");
    const double searched = perCall(boxed, cup, before, "the cup boxed in, the verdict off:");
    std::printf("ratio (boxed in / solvable): %.2f; (boxed in, verdict on / off): %.3f; (2 m away / solvable): %.2f\n",
                hopeless / solvable, hopeless / searched, distant / solvable);
}

} // namespace

int main(int argc, char** argv)
{
    const char* path = argc > 1 ? argv[1] : std::getenv("NSS_ICUB_URDF");
    if (!path) {
        std::fprintf(stderr, "usage: bench_icub_grasp ICUB_MODEL.urdf (icub-models' iCubGazeboV2_5_visuomanip)\n");
        return 2;
    }
    const Recording take = readMotiveCsv(std::string(NSS_DEMOS) + "/grasp.csv");
    FitRequest req;
    req.fixed.body = "Cup";
    req.constrained.body = "Hand";
    const FitOutcome fit = runFit({&take}, req);
    const NullspaceModel& grasp = *fit.best()->model;
    const auto loadStart = Clock::now();
    const RobotModel icub = loadUrdf(path);
    bool cached = false;
    CollisionMatrixOptions mo;
    mo.srdf = findSrdf(path, icub.name);
    const AllowedCollisions allowed = robotAllowedCollisions(icub, mo, &cached);
    // The palm frame: the demonstrator's hand turned half a turn about its x (resources/tasks/tea/README.md).
    // B_ARM=left: the left arm, the scene mirrored (y to -y), to see that nothing is tuned to the right one.
    const bool left = std::getenv("B_ARM") && std::string(std::getenv("B_ARM")) == "left";
    const double side = left ? -1 : 1;
    const KinematicChain chain = makeChain(icub, "root_link", left ? "l_hand_dh_frame" : "r_hand_dh_frame",
                                           Pose{rotAxis(Vec3::UnitX(), M_PI), Vec3::Zero()});
    SceneObject table;
    table.name = "table";
    // Its top at the cup's bottom, in front of the right arm and clear of the left arm hanging at rest
    // (the torso moves with the chain: a table under the left hand would block every pose).
    table.pose.t = Vec3(-0.25, side * 0.175, -0.01);
    table.shape.kind = LinkShape::Box;
    table.shape.size = Vec3(0.3, 0.35, 0.04);
    const CollisionWorld world(chain, {table}, &allowed);
    std::printf("iCub %s: %zu links, chain of %d joints, %zu pairs checked; loaded in %.2f s (collision matrix %s)\n",
                icub.name.c_str(), icub.links.size(), chain.dof(), world.checkedPairs(),
                std::chrono::duration<double>(Clock::now() - loadStart).count(), cached ? "cached" : "sampled");
    reportCheckCosts(chain, world);
    SkillSolveOptions sampling;
    const SkillSolveOptions search = searchOptions();
    sampling.searches = 0;
    Tally s, h, cold, reach;
    const int count = 10;
    double oracleSeconds = 0;
    long beyondOracle = 0;
    int tried = 0;
    std::printf("   x      y    oracle  sampling  +search  +search, each from the middle\n");
    for (double x : {-0.14, -0.19, -0.24, -0.29, -0.34})
        for (double y : {0.04, 0.10, 0.16, 0.22, 0.28}) {
            const Pose cup = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(x, side * y, 0.06));
            const auto judged = Clock::now();
            const bool oracle = oracleReaches(chain, world, grasp, cup);
            oracleSeconds += std::chrono::duration<double>(Clock::now() - judged).count();
            ++tried;
            Tally ps, ph, pc;
            const long a = solveAt(chain, world, grasp, cup, sampling, count, ps);
            const long b = solveAt(chain, world, grasp, cup, search, count, ph);
            const long c = solveAt(chain, world, grasp, cup, search, count, pc, false);
            const bool reachable = oracle || a > 0 || b > 0 || c > 0;
            beyondOracle += reachable && !oracle;
            std::printf("%6.2f %6.2f   %-4s    %5ld/%d   %5ld/%d   %5ld/%d%s\n", x, y, oracle ? "yes" : "no", a, count, b, count, c,
                        count, reachable && !oracle ? "   (solved where the oracle found nothing)" : "");
            if (!reachable) continue;
            reach.positions += 1;
            s.add(ps);
            h.add(ph);
            cold.add(pc);
        }
    std::printf("within reach: %d of %d positions (the oracle: %.1f s in all; %ld more solved by the graded solver)\n",
                reach.positions, tried, oracleSeconds, beyondOracle);
    auto rate = [](const Tally& t) { return t.seconds > 0 ? t.solutions / t.seconds : 0.0; };
    auto line = [&](const char* name, const Tally& t) {
        std::printf("%-34s %2d of %2d positions within reach (%.0f%%), %ld solutions (%ld by search) in %.2f s: %.1f solutions/s, "
                    "%.2f ms per solution; a call that finds one takes %.2f ms\n",
                    name, t.positions, reach.positions, reach.positions ? 100.0 * t.positions / reach.positions : 0.0, t.solutions,
                    t.bySearch, t.seconds, rate(t), t.solutions ? 1000 * t.seconds / t.solutions : 0.0,
                    t.solutions ? 1000 * t.solvedSeconds / t.solutions : 0.0);
    };
    line("sampling alone:", s);
    line("sampling + search, warm:", h);
    line("sampling + search, cold:", cold);
    // The cold-start rate: each call from the limits' middle (no walk from a previous solution), over the
    // positions the oracle (or a verified solution) puts within reach.
    const long coldCalls = long(reach.positions) * count;
    std::printf("cold-start rate: %ld of %ld calls from the limits' middle found a solution (%.0f%%), at %d of %d positions within reach\n",
                cold.solutions, coldCalls, coldCalls ? 100.0 * double(cold.solutions) / double(coldCalls) : 0.0, cold.positions, reach.positions);
    for (const auto& [name, t] : {std::pair{"sampling alone", &s}, {"the search, warm", &h}, {"the search, cold", &cold}}) {
        std::printf("%s: %ld calls found none, %.2f s in all;", name, t->failedCalls, t->failedSeconds);
        std::vector<std::pair<long, std::string>> why;
        for (const auto& [reason, n] : t->rejected) why.emplace_back(n, reason);
        std::sort(why.rbegin(), why.rend());
        for (size_t k = 0; k < std::min<size_t>(4, why.size()); ++k) std::printf(" %ld %s;", why[k].first, why[k].second.c_str());
        std::printf("\n");
    }
    // Ratios only where the baseline found something (no division by zero dressed up as a figure).
    auto ratio = [](double a, double b, const char* none) {
        static char text[64];
        if (b > 0) std::snprintf(text, sizeof text, "%.2f", a / b);
        else std::snprintf(text, sizeof text, "n/a (%s)", none);
        return std::string(text);
    };
    std::printf("ratio (search, warm / sampling alone): positions %s, solutions per second %s\n",
                ratio(h.positions, s.positions, "sampling alone reached none").c_str(),
                ratio(rate(h), rate(s), "sampling alone solved none").c_str());
    std::printf("ratio (search, warm / cold): solutions per second %s\n", ratio(rate(h), rate(cold), "cold solved none").c_str());
    reportHopeless(chain, table, allowed, grasp, search, side);
    return 0;
}
