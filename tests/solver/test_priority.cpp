// The prioritised NLopt solve, dynamic re-solving and shared control on the UR5 with skills fitted
// from the bundled takes (paper Sec. III-E and IV-E).
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/priority_solver.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>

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
    RobotModel fourAxisModel;  // what fourAxisArm's chain is made of

    // A box of 40 x 40 x 30 cm over the cup: every grasp puts the hand in it.
    SceneObject cageOverTheCup() const
    {
        SceneObject cage;
        cage.name = "cage";
        cage.pose = Pose{Mat3::Identity(), Vec3(-0.45, -0.1, 0.1)};
        cage.shape.kind = LinkShape::Box;
        cage.shape.size = Vec3(0.4, 0.4, 0.3);
        return cage;
    }

    // The UR5 with its last two wrist joints fixed where a solution of the whole arm to the skill has
    // them: it reaches a 4-dimensional set of hand poses, so it meets a grasp's nullspace in isolated poses.
    std::optional<KinematicChain> fourAxisArm(const NullspaceModel& skill)
    {
        const SkillSolution whole = solveSkillPose(chain, CollisionWorld(chain, {}), skill, cup, chain.midpoint(), rng);
        if (!whole.solved) return std::nullopt;
        fourAxisModel = robot;
        for (int k : {4, 5}) {
            RobotJoint& wrist = fourAxisModel.joints[size_t(fourAxisModel.jointIndex(chain.variableNames()[size_t(k)]))];
            wrist.type = JointType::Fixed;
            wrist.origin = wrist.origin * Pose{rotAxis(wrist.axis, whole.q[k]), Vec3::Zero()};
        }
        return makeChain(fourAxisModel, "base", "tool0");
    }

    // A post beside the arm: at random joint values some pairs are apart, some penetrate.
    static SceneObject postBesideTheArm()
    {
        SceneObject post;
        post.name = "post";
        post.pose = Pose{Mat3::Identity(), Vec3(-0.3, 0.1, 0.3)};
        post.shape.kind = LinkShape::Box;
        post.shape.size = Vec3(0.08, 0.08, 0.6);
        return post;
    }

    // A post beside the forearm as it stands at q, `d` across the forearm from its collision shape's
    // centre, level; and the largest such d (from 0.3 m in by 1 mm) at which it touches the arm at q.
    SceneObject postBesideTheForearm(const Eigen::VectorXd& q, double d) const
    {
        const std::vector<Pose> links = linkPoses(chain, q);
        const int forearm = robot.linkIndex("forearm_link");
        const Pose shape = links[size_t(forearm)] * robot.links[size_t(forearm)].collisions.at(0).origin;
        const Vec3 side = -(shape.R * Vec3::UnitZ()).cross(Vec3::UnitZ()).normalized();
        SceneObject post;
        post.name = "post";
        post.shape.kind = LinkShape::Box;
        post.shape.size = Vec3(0.05, 0.05, 0.5);
        post.pose = Pose{Mat3::Identity(), shape.t + d * side};
        return post;
    }
    double touchingOffset(const Eigen::VectorXd& q) const
    {
        double d = 0.3;
        while (d > 0 && !CollisionWorld(chain, {postBesideTheForearm(q, d)}).firstCollision(q)) d -= 0.001;
        return d;
    }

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
    const CollisionWorld caged(chain, {cageOverTheCup()});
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

TEST_F(Ur5, ACallThatCannotSucceedSaysWhyWithoutSearching)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const CollisionWorld caged(chain, {cageOverTheCup()});
    // Every grasp puts the hand into the cage: told at once, by name, and no IK or search is tried (the
    // only reason counted is the verdict, once per pose drawn).
    const SkillSolution blocked = solveSkillPose(chain, caged, *grasp, cup, chain.midpoint(), rng);
    EXPECT_FALSE(blocked.solved);
    EXPECT_TRUE(blocked.hopeless);
    ASSERT_EQ(blocked.rejected.size(), 1u);
    EXPECT_EQ(blocked.rejected.begin()->first.rfind("blocked: ", 0), 0u) << blocked.rejected.begin()->first;
    EXPECT_NE(blocked.rejected.begin()->first.find("- cage)"), std::string::npos) << blocked.rejected.begin()->first;
    // Asked for ten solutions, it gives up after the first verdict.
    const SkillSolveRun run = solveSkillPoses(chain, caged, *grasp, cup, 10, 3);
    EXPECT_TRUE(run.solutions.empty());
    ASSERT_EQ(run.rejected.size(), 1u);
    EXPECT_EQ(run.rejected.begin()->second, SkillSolveOptions{}.hopelessDraws);
    // A cup 3 m away is beyond the arm's reach ball.
    const CollisionWorld world(chain, {});
    Pose far = cup;
    far.t = Vec3(3, 0, 0);
    const SkillSolution out = solveSkillPose(chain, world, *grasp, far, chain.midpoint(), rng);
    EXPECT_TRUE(out.hopeless);
    ASSERT_EQ(out.rejected.size(), 1u);
    EXPECT_EQ(out.rejected.begin()->first.rfind("out of reach: ", 0), 0u) << out.rejected.begin()->first;
    // Where the skill can be done, the verdict is "" after the first free draw and the call solves;
    // with the verdict off, a caged call searches (and fails) as before.
    Rng draws(1);
    EXPECT_EQ(hopelessReason(chain, world, *grasp, cup, draws, 512), "");
    EXPECT_TRUE(solveSkillPose(chain, world, *grasp, cup, chain.midpoint(), rng).solved);
    SkillSolveOptions searchAnyway;
    searchAnyway.hopelessDraws = 0;
    const SkillSolution searched = solveSkillPose(chain, caged, *grasp, cup, chain.midpoint(), rng, searchAnyway);
    EXPECT_FALSE(searched.solved);
    EXPECT_FALSE(searched.hopeless);
    EXPECT_GT(searched.rejected.size(), 1u);
}

TEST_F(Ur5, TheVerdictsBoundsHoldForEveryJointValue)
{
    // The reach ball holds every TCP position the joints give, and is not loose (the sum of the lengths
    // between the joints is 1.19 m, and the TCP gets 1.03 m from the shoulder, the ball's centre); what the TCP carries meeting an object at
    // the TCP's pose means the robot meets it at any joint values that put the TCP there.
    const ReachBall ball = reachBall(chain);
    EXPECT_EQ(robot.links[size_t(ball.link)].name, "shoulder_link");
    EXPECT_GT(ball.radius, 1.0);
    EXPECT_LT(ball.radius, 1.25);
    SceneObject slab;
    slab.name = "slab";
    slab.pose = Pose{Mat3::Identity(), Vec3(-0.3, -0.2, 0.3)};
    slab.shape.kind = LinkShape::Box;
    slab.shape.size = Vec3(0.5, 0.5, 0.1);
    const CollisionWorld world(chain, {slab});
    double farthest = 0;
    int carriedHits = 0;
    const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
    for (int k = 0; k < 4000; ++k) {
        Eigen::VectorXd q(chain.dof());
        for (int j = 0; j < chain.dof(); ++j) q[j] = std::uniform_real_distribution<double>(std::max(lo[j], -M_PI), std::min(hi[j], M_PI))(rng);
        const Pose tcp = forwardKinematics(chain, q);
        const double away = (tcp.t - ball.centre).norm();
        farthest = std::max(farthest, away);
        ASSERT_LE(away, ball.radius + 1e-9) << q.transpose();
        if (const auto hit = world.carriedCollision(tcp)) {
            ++carriedHits;
            ASSERT_TRUE(world.firstCollision(q).has_value()) << hit->first << " - " << hit->second << " at " << q.transpose();
            EXPECT_EQ(hit->second, "slab");
        }
    }
    EXPECT_GT(farthest, 0.85 * ball.radius);
    EXPECT_GT(carriedHits, 20);
}

TEST_F(Ur5, ClearancesAndTheirGradientsMatchFiniteDifferences)
{
    const CollisionWorld world(chain, {postBesideTheArm()});
    ASSERT_GT(world.clearanceCount(), 6u);
    std::uniform_real_distribution<double> u(-1, 1);
    int apart = 0, inside = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Eigen::VectorXd q = chain.midpoint();
        for (int k = 0; k < chain.dof(); ++k) q[k] += 1.5 * u(rng);
        const auto c = world.clearances(q, 0.2);
        ASSERT_EQ(c.size(), world.clearanceCount());
        for (size_t i = 0; i < c.size(); ++i) {
            // (deep inside, the way out is any face's: only shallow penetrations are checked)
            if (c[i].distance >= 0.2 || std::abs(c[i].distance) < 0.002 || c[i].distance < -0.03) continue;
            Eigen::VectorXd fd(chain.dof());
            const double h = 1e-5;
            for (int k = 0; k < chain.dof(); ++k) {
                Eigen::VectorXd a = q, b = q;
                a[k] += h;
                b[k] -= h;
                fd[k] = (world.clearances(a, 0.2)[i].distance - world.clearances(b, 0.2)[i].distance) / (2 * h);
            }
            // Apart: the exact gradient. Penetrating: FCL gives one contact point for both bodies, so the
            // depth's gradient is approximate, but it points the way out.
            if (c[i].distance > 0)
                EXPECT_LT((fd - c[i].gradient).norm(), 5e-3 * std::max(1.0, fd.norm())) << "pair " << i << " at " << c[i].distance;
            else
                EXPECT_GT(fd.dot(c[i].gradient), 0.95 * fd.norm() * c[i].gradient.norm()) << "pair " << i << " at " << c[i].distance;
            (c[i].distance > 0 ? apart : inside)++;
        }
    }
    EXPECT_GT(apart, 50);
    EXPECT_GT(inside, 5);
}

TEST_F(Ur5, AnObstaclePushedIntoTheArmIsAvoidedInsideTheSolve)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const PrioritySolution free = solvePrioritised(chain, CollisionWorld(chain, {}), *grasp, cup, chain.midpoint(), rng);
    ASSERT_TRUE(free.solved);
    // A post beside the forearm where it stands now, pushed sideways towards it 3 mm at a time (an
    // operator dragging it), to 1 cm past where it would touch the arm that stood still.
    auto at = [&](double d) { return postBesideTheForearm(free.q, d); };
    const double touch = touchingOffset(free.q);
    ASSERT_GT(touch, 0.0);
    // Each step from the last solution alone (no sampled starts): the optimisation itself steers around.
    PrioritySolveOptions o;
    o.sampledStarts = 0;
    o.timeoutMs = 100;
    Eigen::VectorXd q = free.q;
    SceneObject post;
    for (double d = touch + 0.02; d >= touch - 0.01; d -= 0.003) {
        post = at(d);
        const CollisionWorld world(chain, {post});
        const PrioritySolution s = solvePrioritised(chain, world, *grasp, cup, q, rng, o);
        expectFeasible(s, *grasp, cup);
        ASSERT_FALSE(world.firstCollision(s.q).has_value()) << "post at " << d;
        q = s.q;
    }
    const CollisionWorld last(chain, {post});
    EXPECT_TRUE(last.firstCollision(free.q).has_value());  // the arm had to move
    double nearest = 1e9;
    for (const auto& c : last.clearances(q, 0.1))
        if (!c.self) nearest = std::min(nearest, c.distance);
    EXPECT_GT(nearest, o.collisionMargin - 1e-4);
}

TEST_F(Ur5, AGraspThatSamplingCannotSolveOnAFourAxisArmIsSolvedBySearch)
{
    // With its last two wrist joints fixed the arm reaches a 4-dimensional set of hand poses: it meets the
    // grasp's 2-dimensional nullspace in isolated poses, which sampled poses never land on. The search
    // solves the joints and the skill's coordinates together and finds them. (The wrist is fixed where a
    // solution of the whole arm has it, so that such poses exist.)
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const std::optional<KinematicChain> fourAxis = fourAxisArm(*grasp);
    ASSERT_TRUE(fourAxis);
    const KinematicChain& arm = *fourAxis;
    ASSERT_EQ(arm.dof(), 4);
    const CollisionWorld world(arm, {});
    SkillSolveOptions sampling;
    sampling.searches = 0;
    SkillSolveOptions search;
    search.searchMs = 500;  // capability, not speed: bounded by SLSQP's evaluations, not the clock (sanitizer builds run slower)
    int bySampling = 0, bySearch = 0;
    for (int i = 0; i < 10; ++i) {
        bySampling += solveSkillPose(arm, world, *grasp, cup, arm.midpoint(), rng, sampling).solved;
        const SkillSolution s = solveSkillPose(arm, world, *grasp, cup, arm.midpoint(), rng, search);
        if (!s.solved) continue;
        ++bySearch;
        EXPECT_TRUE(s.bySearch);
        for (int k = 0; k < arm.dof(); ++k) {
            EXPECT_GE(s.q[k], arm.lower()[k] - 1e-9);
            EXPECT_LE(s.q[k], arm.upper()[k] + 1e-9);
        }
        EXPECT_FALSE(world.firstCollision(s.q).has_value());
        const Pose reached = cup.inverse() * forwardKinematics(arm, s.q);
        EXPECT_LT((reached.t - s.reached.t).norm(), 1e-9);
        const PoseResidual r = grasp->residual(reached, true);
        EXPECT_LT(r.translation, 1e-4);
        EXPECT_LT(r.rotation, 1e-4);
        EXPECT_EQ(rejectionOf(arm, world, *grasp, cup, s.q, 1e-4), "");
    }
    EXPECT_EQ(bySampling, 0);
    EXPECT_GE(bySearch, 8);
}

TEST_F(Ur5, IkOntoTheSetLandsOnItFromAnywhereItsReachMeetsTheSet)
{
    // The four-axis arm above meets the grasp's set in isolated poses: IK towards a sampled pose fails,
    // IK onto the set lands on it (within the limits, the reached pose on the set to the tolerance).
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const std::optional<KinematicChain> fourAxis = fourAxisArm(*grasp);
    ASSERT_TRUE(fourAxis);
    const KinematicChain& arm = *fourAxis;
    int toPose = 0, ontoSet = 0;
    for (int i = 0; i < 30; ++i) {
        IkOptions o;
        o.seed = uint64_t(i + 1);
        o.timeoutMs = 20;  // capability, not speed
        toPose += solveIk(arm, cup * grasp->sample(rng), arm.midpoint(), o).solved;
        const IkResult r = solveIkOntoSet(arm, *grasp, cup, arm.midpoint(), o);
        if (!r.solved) continue;
        ++ontoSet;
        for (int k = 0; k < arm.dof(); ++k) {
            EXPECT_GE(r.q[k], arm.lower()[k] - 1e-12);
            EXPECT_LE(r.q[k], arm.upper()[k] + 1e-12);
        }
        const PoseResidual res = grasp->residual(cup.inverse() * forwardKinematics(arm, r.q), true);
        EXPECT_LT(res.translation, 2e-5);
        EXPECT_LT(res.rotation, 2e-5);
    }
    EXPECT_EQ(toPose, 0);
    EXPECT_GE(ontoSet, 27);
    // A set out of the arm's reach is never reported reached.
    const Pose far = Pose::fromQuat(Quat(0.7071068, 0.7071068, 0, 0), Vec3(-3, 0, 0));
    IkOptions o;
    o.timeoutMs = 5;
    EXPECT_FALSE(solveIkOntoSet(chain, *grasp, far, chain.midpoint(), o).solved);
}

TEST_F(Ur5, FromASolutionTheNextIsAStepAwayOverTheSet)
{
    // Each solution from the last: a different pose of the set each time (the walk moves), verified.
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const CollisionWorld world(chain, {});
    SkillSolution s = solveSkillPose(chain, world, *grasp, cup, chain.midpoint(), rng);
    ASSERT_TRUE(s.solved);
    std::vector<double> before(2), after(2);
    for (int i = 0; i < 20; ++i) {
        const SkillSolution next = solveSkillPose(chain, world, *grasp, cup, s.q, rng);
        ASSERT_TRUE(next.solved);
        EXPECT_EQ(rejectionOf(chain, world, *grasp, cup, next.q, 1e-4), "");
        grasp->toCoordinates(s.reached, before.data());
        grasp->toCoordinates(next.reached, after.data());
        const double moved = std::max(std::abs(after[0] - before[0]), std::abs(after[1] - before[1]));
        EXPECT_GT((next.q - s.q).cwiseAbs().maxCoeff(), 1e-3);
        EXPECT_GT(moved, 1e-6);
        // A step of the walk: at most a tenth of each range away.
        const auto& c = grasp->coordinates();
        EXPECT_LE(std::abs(after[0] - before[0]), 0.1 * (c[0].hi - c[0].lo) + 1e-9);
        EXPECT_LE(std::abs(after[1] - before[1]), 0.1 * (c[1].hi - c[1].lo) + 1e-9);
        s = next;
    }
}

TEST_F(Ur5, EveryCollidingPairIsNamedWithTheWayToPartIt)
{
    // Random joint values by a post: collisions() names every colliding pair, the first as
    // firstCollision does, and each contact's gradient points the way out (a small step along it makes
    // the pair shallower or parts it).
    const CollisionWorld world(chain, {postBesideTheArm()});
    std::uniform_real_distribution<double> u(-1, 1);
    int colliding = 0, shallow = 0, parted = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        Eigen::VectorXd q = chain.midpoint();
        for (int k = 0; k < chain.dof(); ++k) q[k] += 1.5 * u(rng);
        const auto first = world.firstCollision(q);
        const auto hits = world.collisions(q);
        ASSERT_EQ(hits.empty(), !first.has_value());
        if (hits.empty()) continue;
        ++colliding;
        EXPECT_EQ(std::pair(hits[0].first, hits[0].second), *first);
        for (const auto& h : hits) {
            const double g = h.clearance.gradient.norm();
            if (g < 1e-9 || h.clearance.distance < -0.03) continue;
            // A step meant to take it 2 mm out.
            const Eigen::VectorXd next = q + h.clearance.gradient * (0.002 / (g * g));
            const auto after = world.collisions(next);
            auto same = std::find_if(after.begin(), after.end(), [&](const auto& a) { return a.first == h.first && a.second == h.second; });
            if (same == after.end()) ++parted;
            else if (same->clearance.distance > h.clearance.distance) ++shallow;
            else ADD_FAILURE() << h.first << " - " << h.second << " from " << h.clearance.distance << " to " << same->clearance.distance;
        }
    }
    EXPECT_GT(colliding, 30);
    EXPECT_GT(shallow + parted, 30);
}

TEST_F(Ur5, APoseOfTheSetThatCollidesIsPushedClearAndStaysOnTheSet)
{
    auto grasp = fitted("grasp.csv", "Cup", "Hand");
    const SkillSolution free = solveSkillPose(chain, CollisionWorld(chain, {}), *grasp, cup, chain.midpoint(), rng);
    ASSERT_TRUE(free.solved);
    // A post 1 cm into the forearm where it stands.
    const double touch = touchingOffset(free.q);
    ASSERT_GT(touch, 0.0);
    const SceneObject post = postBesideTheForearm(free.q, touch - 0.01);
    const CollisionWorld world(chain, {post});
    ASSERT_NE(rejectionOf(chain, world, *grasp, cup, free.q, 1e-4).find("collision"), std::string::npos);
    IkOptions ik;
    ik.timeoutMs = 20;  // capability, not speed
    Eigen::VectorXd q = free.q;
    ASSERT_TRUE(pushClearOnSet(chain, world, *grasp, cup, q, SkillSolveOptions{}, ik));
    EXPECT_EQ(rejectionOf(chain, world, *grasp, cup, q, 1e-4), "");  // within limits, clear, on the set
    EXPECT_GT((q - free.q).cwiseAbs().maxCoeff(), 1e-3);
    // A block where the cup stands: every pose of the set collides, and none is reported clear.
    SceneObject block;
    block.name = "block";
    block.pose = cup;
    block.shape.kind = LinkShape::Box;
    block.shape.size = Vec3(0.3, 0.3, 0.3);
    const CollisionWorld blocked(chain, {block});
    q = free.q;
    EXPECT_FALSE(pushClearOnSet(chain, blocked, *grasp, cup, q, SkillSolveOptions{}, ik));
    EXPECT_TRUE(blocked.firstCollision(q).has_value() || !rejectionOf(chain, blocked, *grasp, cup, q, 1e-4).empty());
}
