// Benchmark (issue 27): the reach map. The grasp fitted from the bundled take, 2,000 poses over its
// nullspace judged for the UR5 (the cup on a table beside an obstacle, near and far) and, given its
// model, for the real iCub's right arm and torso (meshed links, the cup on a table in front of it):
// poses per second with and without collisions on one core and on every core, the map's latency after an
// edit of the cup's pose (the first 496 poses shown, all of them), beside the same poses solved one by one
// through the `solve` path (IK from the limits' middle within its 2 ms, then limits and collisions), in
// the same run. The verdicts are judged by an oracle that is not the solver graded (reach_oracle.h:
// BOBYQA from 100 random joint values, no time limit): among the poses called out of reach, in
// collision or at joint limits, the share it reaches must be at most 2%.
//   bench_reach [.../icub/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf]
#include "reach_oracle.h"

#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/kinematics/robot_files.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/reach_map.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

SceneObject box(const char* name, Vec3 at, Vec3 size)
{
    SceneObject o;
    o.name = name;
    o.pose = Pose{Mat3::Identity(), at};
    o.shape.kind = LinkShape::Box;
    o.shape.size = size;
    return o;
}

// The median time of `runs` maps.
double medianSeconds(const std::function<ReachMap()>& make, int runs, ReachMap* last = nullptr)
{
    std::vector<double> t;
    for (int k = 0; k < runs; ++k) {
        ReachMap m = make();
        t.push_back(m.seconds);
        if (last) *last = std::move(m);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// The same poses one by one as `solve` tries a sampled pose: IK from the limits' middle (its time per
// pose, 2 ms), then the limits, the collisions and the nullspace checked.
double solvePath(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& cup,
                 const ReachMap& map, long& reached)
{
    const SkillSolveOptions so;
    IkOptions ik;
    ik.timeoutMs = so.ikMs;
    reached = 0;
    const auto t0 = Clock::now();
    for (size_t i = 0; i < map.points.size(); ++i) {
        ik.seed = i + 1;
        const IkResult r = solveIk(chain, cup * map.points[i].pose, chain.midpoint(), ik);
        reached += r.solved && rejectionOf(chain, world, skill, cup, r.q, so.nullspaceTolerance).empty();
    }
    return secondsSince(t0);
}

struct OracleTally
{
    long checked = 0, found = 0;
};

// The oracle on up to `per` poses of each verdict that is not "reached".
std::map<Reach, OracleTally> oracleOn(const KinematicChain& chain, const CollisionWorld& world, const Pose& cup, const ReachMap& map,
                                      int per)
{
    std::map<Reach, std::vector<size_t>> kinds;
    for (size_t i = 0; i < map.points.size(); ++i)
        if (map.points[i].verdict != Reach::Reached) kinds[map.points[i].verdict].push_back(i);
    std::map<Reach, OracleTally> out;
    std::mt19937_64 rng(17);
    for (auto& [kind, idx] : kinds) {
        std::shuffle(idx.begin(), idx.end(), rng);
        for (size_t k = 0; k < idx.size() && k < size_t(per); ++k) {
            bench::OracleOptions oo;
            oo.seed = 100 + idx[k];
            ++out[kind].checked;
            const auto q = bench::oracleSolve(chain, world, cup * map.points[idx[k]].pose, oo);
            out[kind].found += q.has_value();
            if (q && std::getenv("B_TRACE")) {  // what the map called it, and the oracle's solution
                std::printf("    pose %zu (%s) reachable by", idx[k], map.points[idx[k]].why.c_str());
                for (int j = 0; j < q->size(); ++j) std::printf(" %.3f", (*q)[j]);
                std::printf("\n");
            }
        }
    }
    return out;
}

void report(const char* name, const KinematicChain& chain, const CollisionWorld& scene, const CollisionWorld& empty,
            const NullspaceModel& skill, const Pose& cup, double budgetMs, bool& pass)
{
    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    ReachOptions one;
    one.threads = 1;
    // To study the map's settings (defaults otherwise).
    if (const char* e = std::getenv("B_TRIES")) one.collisionTries = std::atoi(e);
    if (const char* e = std::getenv("B_PUSHES")) one.pushes = std::atoi(e);
    if (const char* e = std::getenv("B_COLD")) one.coldStarts = std::atoi(e);
    if (const char* e = std::getenv("B_ITER")) one.iterations = std::atoi(e);
    if (const char* e = std::getenv("B_NEIGHBOURS")) one.neighbours = std::atoi(e);
    ReachOptions all = one;
    all.threads = cores;
    ReachOptions bare = one;
    bare.collisions = false;
    ReachMap map;
    const double tOne = medianSeconds([&] { return reachMap(chain, scene, skill, cup, one); }, 5, &map);
    const double tBare = medianSeconds([&] { return reachMap(chain, empty, skill, cup, bare); }, 5);
    ReachMap mapAll;
    const double tAll = medianSeconds([&] { return reachMap(chain, scene, skill, cup, all); }, 5, &mapAll);
    long baselineReached = 0;
    const double tSolve = solvePath(chain, scene, skill, cup, map, baselineReached);
    const double n = double(map.points.size());
    std::printf("\n%s: %zu pairs checked; %.1f%% reached (", name, scene.checkedPairs(), 100 * map.share());
    for (const auto& [kind, count] : map.verdicts()) std::printf(" %s %ld;", kind.c_str(), count);
    std::printf(" ); the same verdicts on %d threads: %s\n", cores,
                map.verdicts() == mapAll.verdicts() ? "yes" : "NO");
    std::printf("  with collisions, one core:   %7.1f ms (%6.0f poses/s)  budget %.0f ms: %s\n", 1000 * tOne, n / tOne, budgetMs,
                1000 * tOne <= budgetMs ? "met" : "MISSED");
    std::printf("  without collisions, one core:%7.1f ms (%6.0f poses/s)\n", 1000 * tBare, n / tBare);
    std::printf("  with collisions, %d cores:    %7.1f ms (%6.0f poses/s); ratio to one core %.2f\n", cores, 1000 * tAll, n / tAll,
                tAll / tOne);
    std::printf("  the solve path, one by one:  %7.1f ms (%6.0f poses/s), %ld reached; ratio (map / solve path) %.3f, %.1fx faster\n",
                1000 * tSolve, n / tSolve, baselineReached, tOne / tSolve, tSolve / tOne);
    pass = pass && 1000 * tOne <= budgetMs;
    // The latency after an edit: the cup moved by a centimetre, the map judged again; when the first rounds
    // (496 poses) are shown and when all are.
    for (int threads : {1, cores}) {
        ReachOptions o = one;
        o.threads = threads;
        Pose moved = cup;
        moved.t.x() += 0.01;
        double first = 0;
        const auto t0 = Clock::now();
        o.progress = [&](const ReachMap& m) {
            if (!first && m.judged >= 496) first = secondsSince(t0);
        };
        const ReachMap after = reachMap(chain, scene, skill, moved, o);
        std::printf("  after an edit (the cup 1 cm along x), %d thread%s: the first %d poses in %.1f ms, all %zu in %.1f ms (%.1f%% reached)\n",
                    threads, threads == 1 ? "" : "s", 496, 1000 * first, after.points.size(), 1000 * after.seconds, 100 * after.share());
    }
    if (std::getenv("B_NO_ORACLE")) return;  // to study the map's speed alone
    const auto t0 = Clock::now();
    const std::map<Reach, OracleTally> oracle = oracleOn(chain, scene, cup, map, 40);
    long checked = 0, found = 0;
    std::printf("  the oracle (BOBYQA, 100 random starts each, %.1f s):", secondsSince(t0));
    for (const auto& [kind, t] : oracle) {
        std::printf(" %s: %ld of %ld reachable;", reachName(kind), t.found, t.checked);
        checked += t.checked;
        found += t.found;
    }
    const double wrong = checked ? double(found) / double(checked) : 0;
    std::printf(" %.1f%% of the poses called unreachable are reachable (at most 2%%: %s)\n", 100 * wrong, wrong <= 0.02 ? "met" : "MISSED");
    pass = pass && wrong <= 0.02;
}

} // namespace

int main(int argc, char** argv)
{
    const Recording take = readMotiveCsv(NSS_DEMOS "/grasp.csv");
    FitRequest req;
    req.fixed.body = "Cup";
    req.constrained.body = "Hand";
    const FitOutcome fit = runFit({&take}, req);
    const NullspaceModel& grasp = *fit.best()->model;
    std::printf("skill: %s (%d DoF); 2000 poses per map; times are medians of 5 maps\n", grasp.name().c_str(), grasp.dof());
    bool pass = true;
    if (!std::getenv("B_NO_UR5")) {
        const RobotModel ur5 = loadUrdf(NSS_ROBOTS "/ur5/ur5.urdf");
        const KinematicChain chain = makeChain(ur5, "base", "tool0");
        const CollisionWorld scene(chain, {box("table", {-0.55, -0.1, -0.02}, {0.6, 0.8, 0.04}), box("obstacle", {-0.45, 0.12, 0.15}, {0.1, 0.1, 0.3})});
        const CollisionWorld empty(chain, {});
        const Quat upright(0.7071068, 0.7071068, 0, 0);
        report("UR5, the cup on the table beside the obstacle", chain, scene, empty, grasp, Pose::fromQuat(upright, Vec3(-0.45, -0.1, 0.07)),
               150, pass);
        report("UR5, the cup at the edge of its reach", chain, scene, empty, grasp, Pose::fromQuat(upright, Vec3(-0.8, -0.1, 0.07)), 150,
               pass);
        report("UR5, the cup close in front of its base", chain, scene, empty, grasp, Pose::fromQuat(upright, Vec3(-0.2, -0.1, 0.07)), 150,
               pass);
    }
    const char* icubPath = argc > 1 ? argv[1] : std::getenv("NSS_ICUB_URDF");
    if (icubPath) {
        const RobotModel icub = loadUrdf(icubPath);
        CollisionMatrixOptions mo;
        mo.srdf = findSrdf(icubPath, icub.name);
        const AllowedCollisions allowed = robotAllowedCollisions(icub, mo);
        // The palm frame: the demonstrator's hand turned half a turn about its x (bench_icub_grasp).
        const KinematicChain chain = makeChain(icub, "root_link", "r_hand_dh_frame", Pose{rotAxis(Vec3::UnitX(), M_PI), Vec3::Zero()});
        const SceneObject table = box("table", {-0.25, 0.175, -0.01}, {0.3, 0.35, 0.04});
        const CollisionWorld scene(chain, {table}, &allowed), empty(chain, {}, &allowed);
        const Quat upright(0.7071068, 0.7071068, 0, 0);
        report("iCub (meshed), right arm and torso, the cup in front of the right hand", chain, scene, empty, grasp,
               Pose::fromQuat(upright, Vec3(-0.24, 0.16, 0.06)), 400, pass);
        report("iCub (meshed), the cup far to the right", chain, scene, empty, grasp, Pose::fromQuat(upright, Vec3(-0.29, 0.28, 0.06)), 400,
               pass);
    } else {
        std::printf("\n(no iCub: pass the real model's model.urdf, icub-models' iCubGazeboV2_5_visuomanip, to measure it)\n");
    }
    std::printf("\n%s\n", pass ? "every target met" : "a target was MISSED");
    return pass ? 0 : 1;
}
