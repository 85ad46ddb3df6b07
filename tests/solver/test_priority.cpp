// The prioritised NLopt solve, dynamic re-solving and shared control on the UR5 with skills fitted
// from the bundled takes (paper Sec. III-E and IV-E).
#include "nss/collision.h"
#include "nss/fit_job.h"
#include "nss/motive_csv.h"
#include "nss/priority_solver.h"
#include "nss/robot_model.h"

#include <gtest/gtest.h>

using namespace nss;

namespace {

std::unique_ptr<NullspaceModel> fitted(const char* take, const char* fixed, const char* constrained)
{
    const Recording rec = readMotiveCsv(std::string(NSS_DEMOS) + "/" + take);
    FitRequest req;
    req.fixed.body = fixed;
    req.constrained.body = constrained;
    FitOutcome out = runFit({&rec}, req);
    return out.best()->model->clone();
}

struct Ur5 : ::testing::Test
{
    RobotModel robot = loadUrdf(std::string(NSS_ROBOTS) + "/ur5/ur5.urdf");
    KinematicChain chain = makeChain(robot, "base", "tool0");
    // The cup upright (its y along the robot's z) in front of the arm.
    Pose cup = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(-0.45, -0.1, 0.07));
    Rng rng{5};

    void expectFeasible(const PrioritySolution& s, const NullspaceModel& skill, const Pose& fixed, double tol = 2e-4)
    {
        ASSERT_TRUE(s.solved) << s.reason;
        for (int k = 0; k < chain.dof(); ++k) {
            EXPECT_GE(s.q[k], chain.lower()[k] - 1e-9);
            EXPECT_LE(s.q[k], chain.upper()[k] + 1e-9);
        }
        const Pose reached = fixed.inverse() * forwardKinematics(chain, s.q);
        EXPECT_LT((reached.t - s.reached.t).norm(), 1e-9);
        const PoseResidual r = skill.residual(reached);
        EXPECT_LT(r.translation, tol);
        EXPECT_LT(r.rotation, 10 * tol);
    }
};

} // namespace

TEST_F(Ur5, APrioritisedSolveLandsInTheNullspaceWithinLimits)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const CollisionWorld world(chain, {});
    const PrioritySolution s = solvePrioritised(chain, world, *grasp, cup, chain.midpoint(), rng);
    expectFeasible(s, *grasp, cup);
}

TEST_F(Ur5, WhenTheCupMovesTheSolutionMovesLittleAndKeepsTheGrasp)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const CollisionWorld world(chain, {});
    const PrioritySolution first = solvePrioritised(chain, world, *grasp, cup, chain.midpoint(), rng);
    ASSERT_TRUE(first.solved) << first.reason;
    Pose moved = cup;
    moved.t += Vec3(0.03, -0.02, 0);
    const PrioritySolution again = solvePrioritised(chain, world, *grasp, moved, first.q, rng);
    expectFeasible(again, *grasp, moved);
    // Least motion: the re-solve moves the joints far less than a fresh solve from the limits' middle.
    EXPECT_LT(again.motion, 0.25) << again.motion;
    const PrioritySolution fresh = solvePrioritised(chain, world, *grasp, moved, chain.midpoint(), rng);
    ASSERT_TRUE(fresh.solved);
    EXPECT_LT(again.motion, (fresh.q - first.q).norm());
}

TEST_F(Ur5, SharedControlFollowsAPushInsideTheNullspace)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const CollisionWorld world(chain, {});
    const PrioritySolution start = solvePrioritised(chain, world, *grasp, cup, chain.midpoint(), rng);
    ASSERT_TRUE(start.solved) << start.reason;
    // Push the hand 4 cm outward and tilt it 15 degrees: off the grasp's nullspace.
    Pose push = start.reached;
    push.t += 0.04 * Vec3(push.t.x(), 0, push.t.z()).normalized();
    push.R = rotAxis(Vec3::UnitX(), 15 * M_PI / 180) * push.R;
    ASSERT_GT(grasp->residual(push).translation, 0.02);
    const PrioritySolution follow = followInNullspace(chain, world, *grasp, cup, push, start.q, rng);
    expectFeasible(follow, *grasp, cup);
    // It lands on the nearest nullspace pose to the push.
    const Pose nearest = grasp->project(push);
    EXPECT_LT((follow.reached.t - nearest.t).norm(), 1e-3);
    // A push along the nullspace (up the cup's axis, 1 cm) is followed.
    Pose along = start.reached;
    along.t.y() += 0.01;
    const PrioritySolution up = followInNullspace(chain, world, *grasp, cup, along, start.q, rng);
    expectFeasible(up, *grasp, cup);
    EXPECT_NEAR(up.reached.t.y(), std::min(along.t.y(), grasp->project(along).t.y()), 1e-3);
}

TEST_F(Ur5, UnderMoveTheCupStaysUprightWhileItFollowsThePush)
{
    auto move = fitted("move.csv", "Table", "Cup");
    const CollisionWorld world(chain, {});
    const Pose table = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(-0.45, -0.1, -0.1));
    const PrioritySolution start = solvePrioritised(chain, world, *move, table, chain.midpoint(), rng);
    ASSERT_TRUE(start.solved) << start.reason;
    // Push the cup 3 cm sideways and tip it by 20 degrees: the tip is refused, the shift followed.
    Pose push = start.reached;
    push.t.x() += 0.03;
    push.R = rotAxis(Vec3::UnitZ(), 20 * M_PI / 180) * push.R;
    const PrioritySolution follow = followInNullspace(chain, world, *move, table, push, start.q, rng);
    expectFeasible(follow, *move, table);
    EXPECT_LT(angleBetween(follow.reached.R * Vec3::UnitY(), start.reached.R * Vec3::UnitY()), 0.01);
    EXPECT_NEAR(follow.reached.t.x(), std::min(push.t.x(), move->project(push).t.x()), 2e-3);
}

TEST_F(Ur5, ABlockedOrDistantSkillSaysWhy)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    SceneObject cage;
    cage.name = "cage";
    cage.pose = Pose{Mat3::Identity(), Vec3(-0.45, -0.1, 0.1)};
    cage.shape.kind = LinkShape::Box;
    cage.shape.size = Vec3(0.4, 0.4, 0.3);
    const CollisionWorld caged(chain, {cage});
    const PrioritySolution blocked = solvePrioritised(chain, caged, *grasp, cup, chain.midpoint(), rng);
    EXPECT_FALSE(blocked.solved);
    EXPECT_NE(blocked.reason.find("cage"), std::string::npos) << blocked.reason;
    const CollisionWorld world(chain, {});
    Pose far = cup;
    far.t = Vec3(3, 0, 0);
    const PrioritySolution out = solvePrioritised(chain, world, *grasp, far, chain.midpoint(), rng);
    EXPECT_FALSE(out.solved);
    EXPECT_NE(out.reason.find("out of reach"), std::string::npos) << out.reason;
}
