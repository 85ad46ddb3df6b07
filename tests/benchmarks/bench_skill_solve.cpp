// Benchmark (issue 4): skill-constrained solving with collision on one core. The grasp fitted from the
// bundled take, the cup on a table beside an obstacle, the UR5: sampled nullspace pose -> IK within the
// limits -> collision (robot vs. table and obstacle, self) -> nullspace membership. Reports feasible
// solutions per second with and without collision checking, each from the limits' middle and from the
// last solution; every ratio compares two runs that differ in one thing only (same run, same seed).
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

struct Rate
{
    long feasible = 0, tried = 0;
    double seconds = 0;
};

// warm: each try starts from the last feasible solution (as a preview or a sequence does), else
// from the middle of the limits.
Rate run(const KinematicChain& chain, const CollisionWorld& world, const NullspaceModel& skill, const Pose& cup,
         double budget, bool warm)
{
    Rate r;
    Rng rng(11);
    SkillSolveOptions o;
    o.attempts = 1;  // one sampled pose per call: the rate counts every try
    o.searches = 0;  // sampling alone: bench_icub_grasp measures the search
    Eigen::VectorXd seed = chain.midpoint();
    const auto start = Clock::now();
    while ((r.seconds = std::chrono::duration<double>(Clock::now() - start).count()) < budget) {
        const SkillSolution s = solveSkillPose(chain, world, skill, cup, seed, rng, o);
        r.feasible += s.solved;
        if (s.solved && warm) seed = s.q;
        ++r.tried;
    }
    return r;
}

} // namespace

int main()
{
    const Recording take = readMotiveCsv(NSS_DEMOS "/grasp.csv");
    FitRequest req;
    req.fixed.body = "Cup";
    req.constrained.body = "Hand";
    const FitOutcome fit = runFit({&take}, req);
    const NullspaceModel& skill = *fit.best()->model;
    const RobotModel ur5 = loadUrdf(NSS_ROBOTS "/ur5/ur5.urdf");
    const KinematicChain chain = makeChain(ur5, "base", "tool0");
    const Pose cup = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(-0.45, -0.1, 0.07));
    auto box = [](const char* name, Vec3 at, Vec3 size) {
        SceneObject o;
        o.name = name;
        o.pose = Pose{Mat3::Identity(), at};
        o.shape.kind = LinkShape::Box;
        o.shape.size = size;
        return o;
    };
    const CollisionWorld scene(chain, {box("table", {-0.55, -0.1, -0.02}, {0.6, 0.8, 0.04}),
                                       box("obstacle", {-0.45, 0.12, 0.15}, {0.1, 0.1, 0.3})});
    const CollisionWorld empty(chain, {});
    std::printf("skill: %s (%d DoF) fitted to %zu poses; scene: table + obstacle, %zu pairs checked\n",
                skill.name().c_str(), skill.dof(), fit.used.size(), scene.checkedPairs());
    // Four runs, so that each ratio changes one thing: collision checking (at either seed) and seeding
    // from the last solution (with or without the scene).
    const Rate coldEmpty = run(chain, empty, skill, cup, 3.0, false);
    const Rate coldScene = run(chain, scene, skill, cup, 3.0, false);
    const Rate warmEmpty = run(chain, empty, skill, cup, 3.0, true);
    const Rate warmScene = run(chain, scene, skill, cup, 3.0, true);
    auto rate = [](const Rate& r) { return r.seconds > 0 ? r.feasible / r.seconds : 0.0; };
    auto show = [&](const char* what, const Rate& r) {
        std::printf("  %-44s %8.0f feasible/s  (%ld of %ld sampled poses feasible, %.1f us per try)\n", what, rate(r),
                    r.feasible, r.tried, 1e6 * r.seconds / double(std::max(1L, r.tried)));
    };
    show("from the limits' middle, no obstacles", coldEmpty);
    show("from the limits' middle, table, obstacle, self", coldScene);
    show("from the last solution, no obstacles", warmEmpty);
    show("from the last solution, table, obstacle, self", warmScene);
    auto ratio = [&](const Rate& a, const Rate& b) { return rate(b) > 0 ? rate(a) / rate(b) : 0.0; };
    std::printf("  collision checking (with / without): %.2f from the middle, %.2f from the last solution\n",
                ratio(coldScene, coldEmpty), ratio(warmScene, warmEmpty));
    std::printf("  seeding from the last solution (with / without): %.2f without obstacles, %.2f with them\n",
                ratio(warmEmpty, coldEmpty), ratio(warmScene, coldScene));
    std::printf("  goal >= 2000 feasible/s with collision checking: %s\n",
                std::max(rate(coldScene), rate(warmScene)) >= 2000 ? "met" : "NOT met");
    return 0;
}
