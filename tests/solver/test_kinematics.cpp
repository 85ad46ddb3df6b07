// Our robot descriptions against the published FK test vectors; Jacobians against finite differences;
// URDF edge cases (package URIs, mimic, missing limits, xacro, bad XML).
#include "nullspace_studio/error.h"
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/kinematics/kinematics.h"

#include <gtest/gtest.h>
#include <random>

using namespace nss;

namespace {

constexpr double kDeg = M_PI / 180;
std::string robot(const std::string& n) { return std::string(NSS_ROBOTS) + "/" + n; }
std::string urdf(const std::string& n) { return std::string(NSS_TEST_DATA) + "/urdf/" + n; }

Eigen::VectorXd degrees(std::initializer_list<double> d)
{
    Eigen::VectorXd q(long(d.size()));
    long i = 0;
    for (double v : d) q[i++] = v * kDeg;
    return q;
}

void expectPose(const Pose& p, const Vec3& t, const Mat3* R = nullptr, double tol = 2e-6)
{
    EXPECT_LT((p.t - t).norm(), tol) << p.t.transpose();
    if (R) {
        EXPECT_LT((p.R - *R).cwiseAbs().maxCoeff(), 1e-4) << "\n" << p.R;
    }
}

Mat3 rows(std::initializer_list<double> v)
{
    Mat3 R;
    auto it = v.begin();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = *it++;
    return R;
}

} // namespace

TEST(Ur5, MatchesThePublishedTestPoses)
{
    RobotModel m = loadUrdf(robot("ur5/ur5.urdf"));
    EXPECT_TRUE(m.warnings.empty());
    KinematicChain c = makeChain(m, "base", "tool0");
    ASSERT_EQ(c.dof(), 6);
    Mat3 R0 = rows({1, 0, 0, 0, 0, -1, 0, 1, 0});
    expectPose(forwardKinematics(c, degrees({0, 0, 0, 0, 0, 0})), Vec3(-0.81725, -0.19145, -0.005491), &R0);
    expectPose(forwardKinematics(c, degrees({0, -90, 0, -90, 0, 0})), Vec3(0, -0.19145, 1.001059));
    Mat3 R2 = rows({0.2588, 0.9659, 0, 0.9659, -0.2588, 0, 0, 0, -1});
    expectPose(forwardKinematics(c, degrees({30, -60, 90, -120, -90, 45})), Vec3(-0.505612, -0.417951, 0.178795), &R2);
    Mat3 R3 = rows({-0.5, -0.8624, 0.0795, 0.5, -0.3624, -0.7866, 0.7071, -0.3536, 0.6124});
    expectPose(forwardKinematics(c, degrees({-45, -120, -45, 30, 60, -90})), Vec3(0.300206, -0.512762, 0.676067), &R3);
    // base_link is turned pi about z: the same pose reads (0.81725, 0.19145, -0.005491) there.
    expectPose(forwardKinematics(makeChain(m, "base_link", "tool0"), Eigen::VectorXd::Zero(6)), Vec3(0.81725, 0.19145, -0.005491));
    EXPECT_THROW(makeChain(m, "tool0", "base"), std::invalid_argument);  // the arm's joints would move the base
    EXPECT_THROW(makeChain(m, "base", "no_such_link"), std::invalid_argument);
}

TEST(ICub, MatchesTheIKinTestPosesOfBothArms)
{
    RobotModel m = loadUrdf(robot("icub/icub_upper_body.urdf"));
    KinematicChain left = makeChain(m, "root_link", "l_hand_dh_frame"), right = makeChain(m, "root_link", "r_hand_dh_frame");
    ASSERT_EQ(left.dof(), 10);  // torso 3 + arm 7
    Mat3 R0 = rows({0, 1, 0, 0, 0, -1, -1, 0, 0});
    expectPose(forwardKinematics(left, Eigen::VectorXd::Zero(10)), Vec3(-0.010817, -0.084136, -0.180780), &R0);
    expectPose(forwardKinematics(right, Eigen::VectorXd::Zero(10)), Vec3(-0.010817, 0.084136, -0.180780), &R0);
    Mat3 Rl = rows({-0.9554, 0.1809, 0.2333, -0.2741, -0.2504, -0.9285, -0.1096, -0.9511, 0.2888});
    expectPose(forwardKinematics(left, degrees({0, 0, 0, -30, 30, 0, 45, 0, 0, 0})), Vec3(-0.304333, -0.202342, 0.025913), &Rl);
    Mat3 Rr = rows({-0.9554, 0.1809, -0.2333, 0.2741, 0.2504, -0.9285, -0.1096, -0.9511, -0.2888});
    expectPose(forwardKinematics(right, degrees({0, 0, 0, -30, 30, 0, 45, 0, 0, 0})), Vec3(-0.304333, 0.202342, 0.025913), &Rr);
    expectPose(forwardKinematics(left, degrees({10, -5, 20, -45, 40, 10, 60, -20, -10, 5})), Vec3(-0.398961, -0.072485, 0.101612));
    // The 7-DoF arm alone starts after the torso.
    EXPECT_EQ(makeChain(m, "torso_yaw_link", "l_hand_dh_frame").dof(), 7);
}

TEST(Kinematics, JacobiansMatchFiniteDifferences)
{
    RobotModel ur5 = loadUrdf(robot("ur5/ur5.urdf")), icub = loadUrdf(robot("icub/icub_upper_body.urdf"));
    RobotModel two = loadUrdf(urdf("two_link.urdf"), {{urdf("pkgroot")}});
    const Pose tcp{rotAxis(Vec3(1, 2, 3).normalized(), 0.4), Vec3(0.01, -0.02, 0.1)};
    std::vector<KinematicChain> chains = {makeChain(ur5, "base", "tool0", tcp), makeChain(icub, "root_link", "l_hand_dh_frame", tcp),
                                          makeChain(two, "base", "tip", tcp)};
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const auto& c : chains)
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::VectorXd q(c.dof());
            for (int k = 0; k < c.dof(); ++k) q[k] = 0.8 * u(rng);
            auto J = jacobian(c, q);
            const Pose p = forwardKinematics(c, q);
            for (int k = 0; k < c.dof(); ++k) {
                const double h = 1e-7;
                Eigen::VectorXd dq = q;
                dq[k] += h;
                const Pose p2 = forwardKinematics(c, dq);
                Vec3 dv = (p2.t - p.t) / h, dw = logSO3(p2.R * p.R.transpose()) / h;
                EXPECT_LT((J.block<3, 1>(0, k) - dv).norm(), 1e-5) << c.model->name << " column " << k;
                EXPECT_LT((J.block<3, 1>(3, k) - dw).norm(), 1e-5) << c.model->name << " column " << k;
            }
        }
}

TEST(Urdf, MimicAxesAndMeshUris)
{
    RobotModel m = loadUrdf(urdf("two_link.urdf"), {{urdf("pkgroot")}});
    KinematicChain c = makeChain(m, "base", "tip");
    EXPECT_EQ(c.variableNames(), (std::vector<std::string>{"shoulder", "slide", "finger_a_joint"}));  // the mimic is no variable
    // finger_b follows finger_a: 2 q + 0.1 about y; the axis 0 0 2 was normalised.
    Eigen::VectorXd q(3);
    q << 0.5, 0.1, 0.2;
    Pose p = forwardKinematics(c, q);
    const double a = 0.5, fa = 0.2, fb = 2 * 0.2 + 0.1;
    Vec3 expect = Vec3(0, 0, 0.1) + rotAxis(Vec3::UnitZ(), a) * (Vec3(0.4 + 0.05, 0, 0) + rotAxis(Vec3::UnitY(), fa) *
                                                                  (Vec3(0.04, 0, 0) + rotAxis(Vec3::UnitY(), fb) * Vec3(0.03, 0, 0)));
    EXPECT_LT((p.t - expect).norm(), 1e-12);
    // package:// and relative URIs resolve; a package not on the path is a warning, not a failure.
    const RobotLink& base = m.links[size_t(m.linkIndex("base"))];
    ASSERT_EQ(base.visuals.size(), 1u);
    EXPECT_NE(base.visuals[0].meshPath.find("demo_pkg/meshes/cup.stl"), std::string::npos);
    EXPECT_DOUBLE_EQ(base.visuals[0].meshScale.x(), 0.5);
    EXPECT_EQ(m.links[size_t(m.linkIndex("arm"))].collisions.size(), 1u);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("missing_pkg"), std::string::npos);
    EXPECT_EQ(m.links[size_t(m.linkIndex("slider"))].visuals.size(), 0u);
    // Limits as given; the chain reports them per variable.
    EXPECT_DOUBLE_EQ(c.lower()[1], 0.0);
    EXPECT_DOUBLE_EQ(c.upper()[1], 0.2);
}

TEST(Urdf, BadDescriptionsNameTheFile)
{
    struct Case
    {
        const char* file;
        const char* what;
    };
    for (const Case& k : {Case{"missing_effort.urdf", "not a valid URDF"}, Case{"floating.urdf", "floating"},
                          Case{"bad_mimic.urdf", "nobody"}, Case{"bad_xml.urdf", "not a valid URDF"},
                          Case{"arm.urdf.xacro", "xacro"}, Case{"nothing_here.urdf", "cannot open"},
                          Case{"loop.urdf", ""}}) {
        try {
            loadUrdf(urdf(k.file));
            ADD_FAILURE() << k.file << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.message().rfind(urdf(k.file) + ":", 0), 0u) << e.message();
            EXPECT_NE(e.message().find(k.what), std::string::npos) << e.message();
            EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        }
    }
    // Limits that default to zero freeze the joint: loaded, with a warning.
    RobotModel frozen = loadUrdf(urdf("frozen.urdf"));
    ASSERT_EQ(frozen.warnings.size(), 1u);
    EXPECT_NE(frozen.warnings[0].find("frozen"), std::string::npos);
}

TEST(Ik, RoundTripsWithinLimitsOnBothRobots)
{
    RobotModel ur5 = loadUrdf(robot("ur5/ur5.urdf")), icub = loadUrdf(robot("icub/icub_upper_body.urdf"));
    std::mt19937_64 rng(21);
    for (const auto& c : {makeChain(ur5, "base", "tool0"), makeChain(icub, "root_link", "l_hand_dh_frame"),
                          makeChain(icub, "torso_yaw_link", "r_hand_dh_frame")}) {
        const Eigen::VectorXd lo = c.lower(), hi = c.upper();
        int solved = 0;
        for (int trial = 0; trial < 200; ++trial) {
            Eigen::VectorXd q(c.dof());
            for (int k = 0; k < c.dof(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
            const Pose target = forwardKinematics(c, q);
            IkOptions generous;  // correctness here; speed is bench_ik's (and sanitizers slow it down)
            generous.timeoutMs = 100;
            IkResult r = solveIk(c, target, 0.5 * (lo + hi), generous);
            if (!r.solved) continue;
            ++solved;
            for (int k = 0; k < c.dof(); ++k) {
                EXPECT_GE(r.q[k], lo[k] - 1e-12);
                EXPECT_LE(r.q[k], hi[k] + 1e-12);
            }
            const Pose p = forwardKinematics(c, r.q);
            EXPECT_LE((p.t - target.t).cwiseAbs().maxCoeff(), 1e-5);
            EXPECT_LE(logSO3(target.R * p.R.transpose()).cwiseAbs().maxCoeff(), 1e-5);
        }
        EXPECT_GE(solved, 199) << c.model->name << " " << c.dof();
    }
    // Out of reach: reported as unsolved with the remaining error, not a crash.
    KinematicChain c = makeChain(ur5, "base", "tool0");
    IkOptions quick;
    quick.timeoutMs = 2;
    IkResult far = solveIk(c, Pose{Mat3::Identity(), Vec3(3, 0, 0)}, Eigen::VectorXd::Zero(6), quick);
    EXPECT_FALSE(far.solved);
    EXPECT_GT(far.error, 1.0);
}

TEST(Collision, SelfAndSceneWithABrokenRobotMesh)
{
    // The two-link test robot's collision mesh resolves; point it at garbage and it is only skipped.
    RobotModel m = loadUrdf(urdf("two_link.urdf"), {{urdf("pkgroot")}});
    KinematicChain c = makeChain(m, "base", "tip");
    CollisionWorld ok(c, {});
    EXPECT_TRUE(ok.warnings().empty());
    RobotModel bad = m;
    bad.links[size_t(bad.linkIndex("arm"))].collisions[0].meshPath = urdf("bad_xml.urdf");
    KinematicChain badChain = makeChain(bad, "base", "tip");
    CollisionWorld broken(badChain, {});
    ASSERT_EQ(broken.warnings().size(), 1u);
    EXPECT_NE(broken.warnings()[0].find("'arm'"), std::string::npos);
    // A small sphere on the wall of the arm's cup mesh (10 cm above the base, at q = 0) collides with it;
    // one inside the hollow cup touches no surface.
    SceneObject ball;
    ball.name = "ball";
    ball.pose = Pose{Mat3::Identity(), Vec3(0.04, 0, 0.1)};
    ball.shape.kind = LinkShape::Sphere;
    ball.shape.size = Vec3(0.01, 0, 0);
    CollisionWorld world(c, {ball});
    auto hit = world.firstCollision(Eigen::VectorXd::Zero(3));
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->first, "arm");
    EXPECT_EQ(hit->second, "ball");
    // The reason the solvers give names the pair, and the editor reads it back to highlight both.
    EXPECT_EQ(collisionReason(*hit), "collision arm - ball");
    EXPECT_EQ(collidingNames(collisionReason(*hit)), (std::vector<std::string>{"arm", "ball"}));
    EXPECT_TRUE(collidingNames("out of reach (no joint solution within the limits)").empty());
    ball.pose.t = Vec3(0, 0, 0.1);  // inside the hollow cup: free
    EXPECT_FALSE(CollisionWorld(c, {ball}).firstCollision(Eigen::VectorXd::Zero(3)).has_value());
    ball.pose.t = Vec3(0, 0, 1.0);  // far above: free
    EXPECT_FALSE(CollisionWorld(c, {ball}).firstCollision(Eigen::VectorXd::Zero(3)).has_value());
}
