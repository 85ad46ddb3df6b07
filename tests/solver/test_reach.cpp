// The reach map: its verdicts checked by forward kinematics and the joint limits, a wall between the
// robot and the cup giving the collision verdict, the placement search on a table with one free spot, and
// the map's determinism, progress and cancel.
#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/reach_map.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <gtest/gtest.h>
#include <random>

using namespace nss;

namespace {

SceneObject box(const char* name, Vec3 at, Vec3 size)
{
    SceneObject o;
    o.name = name;
    o.pose = Pose{Mat3::Identity(), at};
    o.shape.kind = LinkShape::Box;
    o.shape.size = size;
    return o;
}

struct Reaching : ::testing::Test
{
    static std::unique_ptr<NullspaceModel> grasp;
    RobotModel robot = loadUrdf(std::string(NSS_ROBOTS) + "/ur5/ur5.urdf");
    KinematicChain chain = makeChain(robot, "base", "tool0");
    Quat upright = Quat(0.7071068, 0.7071068, 0, 0);  // the cup's y along the robot's z

    static void SetUpTestSuite()
    {
        const Recording rec = readMotiveCsv(std::string(NSS_DEMOS) + "/grasp.csv");
        FitRequest req;
        req.fixed.body = "Cup";
        req.constrained.body = "Hand";
        grasp = runFit({&rec}, req).best()->model->clone();
    }
    Pose cupAt(double x, double y) const { return Pose::fromQuat(upright, Vec3(x, y, 0.07)); }
};
std::unique_ptr<NullspaceModel> Reaching::grasp;

// Whether some joint values within the limits put the tool at `target`: IK from many random starts.
bool anyJointValuesReach(const KinematicChain& chain, const Pose& target, int starts)
{
    std::mt19937_64 rng(3);
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    for (int s = 0; s < starts; ++s) {
        Eigen::VectorXd q(chain.dof());
        for (int k = 0; k < chain.dof(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
        IkOptions ik;
        ik.seed = rng();
        ik.timeoutMs = 20;
        if (solveIk(chain, target, q, ik).solved) return true;
    }
    return false;
}

TEST_F(Reaching, everyVerdictAgreesWithTheKinematicsAndTheLimits)
{
    // The cup at the edge of the arm's reach, on a table beside an obstacle: every kind of verdict.
    const Pose cup = cupAt(-0.8, -0.1);
    const CollisionWorld world(chain, {box("table", {-0.55, -0.1, -0.02}, {0.6, 0.8, 0.04}), box("obstacle", {-0.6, 0.12, 0.15}, {0.1, 0.1, 0.3})});
    ReachOptions o;
    o.count = 600;
    const ReachMap map = reachMap(chain, world, *grasp, cup, o);
    ASSERT_EQ(map.points.size(), 600u);
    EXPECT_EQ(map.judged, 600u);
    EXPECT_GT(map.count(Reach::Reached), 100);
    EXPECT_GT(map.count(Reach::OutOfReach), 10);
    EXPECT_GT(map.count(Reach::Collision), 10);
    EXPECT_EQ(map.count(Reach::Reached) + map.count(Reach::OutOfReach) + map.count(Reach::JointLimits) + map.count(Reach::Collision), 600);
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    const ReachBall ball = reachBall(chain);
    int checkedUnreached = 0;
    for (const ReachPoint& p : map.points) {
        const Pose target = cup * p.pose;
        // Each pose is one of the skill's.
        const PoseResidual onSet = grasp->residual(p.pose, true);
        EXPECT_LT(onSet.translation, 1e-9);
        EXPECT_LT(onSet.rotation, 1e-9);
        switch (p.verdict) {
        case Reach::Reached: {
            ASSERT_EQ(p.q.size(), chain.dof());
            EXPECT_TRUE(p.why.empty());
            const Pose at = forwardKinematics(chain, p.q);
            EXPECT_LT((at.t - target.t).norm(), 1e-4);
            EXPECT_LT(logSO3(target.R * at.R.transpose()).norm(), 1e-4);
            EXPECT_TRUE(((p.q - lo).array() >= -1e-9).all() && ((hi - p.q).array() >= -1e-9).all());
            EXPECT_FALSE(world.firstCollision(p.q).has_value());
            break;
        }
        case Reach::OutOfReach:
            EXPECT_EQ(p.q.size(), 0);
            EXPECT_EQ(p.why.rfind("out of reach", 0), 0u) << p.why;
            if (p.why.find("beyond the arm's reach") != std::string::npos) {
                EXPECT_GT((target.t - ball.centre).norm(), ball.radius);
            }
            // Not reached by any of many starts (a sample of them: each costs up to 40 IK calls).
            if (checkedUnreached++ < 15) {
                EXPECT_FALSE(anyJointValuesReach(chain, target, 40)) << p.why;
            }
            break;
        case Reach::Collision: {
            const std::vector<std::string> pair = collidingNames(p.why);
            ASSERT_EQ(pair.size(), 2u) << p.why;
            // Reached by the kinematics within the limits: the collision is why it fails.
            if (checkedUnreached++ < 30) {
                EXPECT_TRUE(anyJointValuesReach(chain, target, 40)) << p.why;
            }
            break;
        }
        case Reach::JointLimits:
            EXPECT_EQ(p.why.rfind("joint limits", 0), 0u) << p.why;
            break;
        }
    }
    long counted = 0;
    for (const auto& [why, n] : map.why()) counted += n;
    EXPECT_EQ(counted, 600 - map.reached());
    EXPECT_NEAR(map.share(), double(map.reached()) / 600, 1e-12);
}

TEST_F(Reaching, aJointLimitGivesTheLimitsVerdictNamingTheJoint)
{
    // The elbow held within 0..0.3 rad: the poses that need it bent further are reachable only beyond its limits.
    RobotModel stiff = robot;
    RobotJoint& elbow = stiff.joints[size_t(stiff.jointIndex("elbow_joint"))];
    elbow.limits->lower = 0;
    elbow.limits->upper = 0.3;
    const KinematicChain c = makeChain(stiff, "base", "tool0");
    const CollisionWorld world(c, {});
    ReachOptions o;
    o.count = 300;
    o.collisions = false;
    const ReachMap map = reachMap(c, world, *grasp, cupAt(-0.45, -0.1), o);
    EXPECT_GT(map.count(Reach::JointLimits), 100);
    const auto why = map.why();
    ASSERT_TRUE(why.count("joint limits: elbow_joint")) << mostFrequentReason(why);
    for (const ReachPoint& p : map.points)
        if (p.verdict == Reach::Reached) {
            EXPECT_TRUE(p.q[2] >= -1e-9 && p.q[2] <= 0.3 + 1e-9);
        }
}

TEST_F(Reaching, aWallBetweenTheRobotAndTheCupGivesTheCollisionVerdict)
{
    const Pose cup = cupAt(-0.45, -0.1);
    ReachOptions o;
    o.count = 300;
    const CollisionWorld open(chain, {});
    const ReachMap free = reachMap(chain, open, *grasp, cup, o);
    EXPECT_GT(free.share(), 0.8);
    // A wall from the floor to above the arm's reach, between the base and the cup.
    const CollisionWorld walled(chain, {box("wall", {-0.3, 0, 0.5}, {0.02, 3, 3})});
    const ReachMap blocked = reachMap(chain, walled, *grasp, cup, o);
    EXPECT_LT(blocked.share(), 0.02);
    EXPECT_GT(blocked.count(Reach::Collision), 0.9 * 300);
    const std::string why = mostFrequentReason(blocked.why());
    EXPECT_NE(why.find("wall"), std::string::npos) << why;
}

TEST_F(Reaching, theSameVerdictsOnOneThreadAndOnFourAndProgressInRounds)
{
    const Pose cup = cupAt(-0.8, -0.1);
    const CollisionWorld world(chain, {box("table", {-0.55, -0.1, -0.02}, {0.6, 0.8, 0.04})});
    ReachOptions one;
    one.count = 500;
    one.threads = 1;
    std::vector<size_t> rounds;
    ReachOptions four = one;
    four.threads = 4;
    four.progress = [&](const ReachMap& m) { rounds.push_back(m.judged); };
    const ReachMap a = reachMap(chain, world, *grasp, cup, one), b = reachMap(chain, world, *grasp, cup, four);
    for (size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].verdict, b.points[i].verdict) << i;
        EXPECT_EQ(a.points[i].why, b.points[i].why) << i;
    }
    // 16, 48, 112, 240, 496, 500: a prefix first, the whole map last (then any flood passes).
    ASSERT_GE(rounds.size(), 6u);
    EXPECT_EQ(rounds.front(), 16u);
    EXPECT_TRUE(std::is_sorted(rounds.begin(), rounds.end()));
    EXPECT_EQ(rounds.back(), 500u);
}

TEST_F(Reaching, aCancelStopsTheMap)
{
    const CollisionWorld world(chain, {});
    ReachOptions o;
    o.count = 5000;
    int asked = 0;
    o.keepGoing = [&] { return ++asked < 50; };
    EXPECT_THROW(reachMap(chain, world, *grasp, cupAt(-0.45, -0.1), o), Cancelled);
    ReachOptions none;
    none.count = 0;
    EXPECT_THROW(reachMap(chain, world, *grasp, cupAt(-0.45, -0.1), none), std::invalid_argument);
}

TEST_F(Reaching, thePlacementSearchFindsTheOneFreeSpotOnACoveredTable)
{
    // A slab over the whole table (x -1.0..-0.2 in front of the robot, y -0.5..0.7) but a window at
    // (-0.5, 0.3): a grasp anywhere else puts the hand in the slab; in the window the arm comes in from above.
    const double wx = -0.5, wy = 0.3, half = 0.15, top = 0.08;
    auto slabPart = [&](const char* name, double xa, double xb, double ya, double yb) {
        return box(name, {(xa + xb) / 2, (ya + yb) / 2, top / 2}, {xb - xa, yb - ya, top});
    };
    const std::vector<SceneObject> slab = {slabPart("slab west", -1.0, wx - half, -0.5, 0.7), slabPart("slab east", wx + half, -0.2, -0.5, 0.7),
                                           slabPart("slab south", wx - half, wx + half, -0.5, wy - half),
                                           slabPart("slab north", wx - half, wx + half, wy + half, 0.7)};
    const CollisionWorld world(chain, slab);
    const Pose given = cupAt(-0.6, -0.2);  // under the slab
    ReachOptions o;
    o.count = 400;
    EXPECT_LT(reachMap(chain, world, *grasp, given, o).share(), 0.05);
    PlacementOptions where;
    where.x0 = -0.8;
    where.x1 = -0.3;
    where.y0 = -0.3;
    where.y1 = 0.5;
    where.gridX = 5;
    where.gridY = 5;
    where.turns = 4;
    where.coarseCount = 80;
    const Placement best = bestPlacement(chain, world, *grasp, given, where, o);
    EXPECT_NEAR(best.fixedPose.t.x(), wx, 0.06);
    EXPECT_NEAR(best.fixedPose.t.y(), wy, 0.06);
    EXPECT_NEAR(best.fixedPose.t.z(), given.t.z(), 1e-12);  // on the table, at its height
    EXPECT_GT(best.share, 0.5);
    EXPECT_NEAR(best.share, best.map.share(), 1e-12);
    EXPECT_EQ(best.map.points.size(), 400u);
    EXPECT_GT(best.placementsTried, 100);
    // Turned about the vertical only: the cup stays upright.
    EXPECT_LT((best.fixedPose.R * Vec3::UnitY() - given.R * Vec3::UnitY()).norm(), 1e-9);
    PlacementOptions backwards = where;
    backwards.x1 = -1;
    EXPECT_THROW(bestPlacement(chain, world, *grasp, given, backwards, o), std::invalid_argument);
}

} // namespace
