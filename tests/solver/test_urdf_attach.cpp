// `export --format urdf --attach`: the robot with the skill's chain appended reversed after its tool, as a
// serial IK uses it. The chain from the robot's root to the fixed frame's link is built from the file by
// urdfdom alone, the way kdl_parser builds it, and solved by Orocos KDL's own IK (ChainIkSolverPos_NR_JL)
// for the object's pose: every solution puts the tool in the skill. On the bundled UR5 and iCub and on a
// ROS-Industrial-style arm (tests/data/urdf/ri_arm.urdf). Skills with couplings (mimic joints, which KDL
// does not follow) are checked through our own kinematics, which does.
#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "../model/scattered_models.h"

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <map>
#include <unistd.h>

using namespace nss;

namespace {

struct Arm
{
    std::string file, tip;
    Pose tcp;
};

std::vector<Arm> arms()
{
    return {{std::string(NSS_ROBOTS) + "/ur5/ur5.urdf", "tool0", {rotAxis(Vec3::UnitX(), 0.3), Vec3(0, 0, 0.12)}},
            {std::string(NSS_ROBOTS) + "/icub/icub_upper_body.urdf", "r_hand_dh_frame", {Mat3::Identity(), Vec3(0.02, 0, 0.03)}},
            {std::string(NSS_TEST_DATA) + "/urdf/ri_arm.urdf", "tool0", {Mat3::Identity(), Vec3(0, 0, 0.1)}}};
}

KDL::Frame kdlFrame(const urdf::Pose& p)
{
    double x, y, z, w;
    p.rotation.getQuaternion(x, y, z, w);
    return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w), KDL::Vector(p.position.x, p.position.y, p.position.z));
}

Pose pose(const KDL::Frame& f)
{
    Pose p;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) p.R(r, c) = f.M(r, c);
        p.t[r] = f.p[r];
    }
    return p;
}

// A KDL chain from the root to `tip`, joint by joint as kdl_parser makes it: each URDF joint a segment
// whose joint turns (or slides) about its axis, expressed in the parent at the joint's origin.
struct KdlChain
{
    KDL::Chain chain;
    KDL::JntArray lower, upper;
    std::vector<std::string> jointNames;
    std::map<std::string, unsigned> segmentOfLink;  // the link at the end of each segment
};

KdlChain kdlChain(const urdf::ModelInterface& model, const std::string& tip)
{
    std::vector<urdf::JointConstSharedPtr> path;
    for (urdf::LinkConstSharedPtr l = model.getLink(tip); l && l->parent_joint; l = l->getParent()) path.insert(path.begin(), l->parent_joint);
    KdlChain k;
    std::vector<double> lo, hi;
    for (const auto& j : path) {
        const KDL::Frame origin = kdlFrame(j->parent_to_joint_origin_transform);
        const KDL::Vector axis = origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
        KDL::Joint joint(j->name, KDL::Joint::None);
        if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
            joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::RotAxis);
        else if (j->type == urdf::Joint::PRISMATIC)
            joint = KDL::Joint(j->name, origin.p, axis, KDL::Joint::TransAxis);
        k.chain.addSegment(KDL::Segment(j->child_link_name, joint, origin));
        k.segmentOfLink[j->child_link_name] = k.chain.getNrOfSegments();
        if (joint.getType() == KDL::Joint::None) continue;
        k.jointNames.push_back(j->name);
        const bool limited = j->type != urdf::Joint::CONTINUOUS && j->limits;
        lo.push_back(limited ? j->limits->lower : -1e9);
        hi.push_back(limited ? j->limits->upper : 1e9);
    }
    k.lower.resize(unsigned(lo.size())), k.upper.resize(unsigned(hi.size()));
    for (size_t i = 0; i < lo.size(); ++i) k.lower(unsigned(i)) = lo[i], k.upper(unsigned(i)) = hi[i];
    return k;
}

class Attach : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir = std::filesystem::temp_directory_path() / ("nss_attach_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text)
    {
        const std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
    std::filesystem::path dir;
};

} // namespace

TEST_F(Attach, KdlSolvesTheRobotAndSkillChainForTheObjectsPoseAndTheToolIsInTheSkill)
{
    Rng rng(31);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    int models = 0, allSolved = 0, allTrials = 0;
    for (const Arm& arm : arms())
        for (const std::string& name : candidateModelNames()) {
            auto m = test::scatteredModel(name, rng, false);
            const auto chain = m->jointChain();
            if (!chain || chain->hasMimics()) continue;  // mimics: the next test
            SCOPED_TRACE(arm.file + ": " + name);
            const ExportSummary e = skillUrdfAttached(*m, {"Cup", "Hand"}, arm.file, arm.tip, arm.tcp);
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(e.text);
            ASSERT_TRUE(model) << "urdfdom refuses the attached file";
            // One serial chain from the root to the fixed frame's link: the robot's joints up to the tip, then the skill's.
            KdlChain k = kdlChain(*model, "Cup");
            ASSERT_EQ(model->getRoot()->name, loadUrdf(arm.file).links[size_t(loadUrdf(arm.file).root)].name);
            ASSERT_EQ(k.segmentOfLink.count("Hand"), 1u);
            const unsigned toolSegment = k.segmentOfLink["Hand"];
            const unsigned n = k.chain.getNrOfJoints();
            ASSERT_EQ(int(n) - m->dof(), int(kdlChain(*model, arm.tip).chain.getNrOfJoints()));
            KDL::ChainFkSolverPos_recursive fk(k.chain);
            KDL::ChainIkSolverVel_pinv vel(k.chain);
            KDL::ChainIkSolverPos_NR_JL ik(k.chain, k.lower, k.upper, fk, vel, 500, 1e-10);
            int solved = 0, trials = 0;
            for (int t = 0; t < 6; ++t) {
                // The object where the robot can hold the skill: a configuration within the limits, the tool's
                // pose there, and the object placed so that the tool is at a pose of the skill.
                KDL::JntArray q(n), start(n), out(n);
                for (unsigned i = 0; i < n; ++i) q(i) = uniform(std::max(k.lower(i), -M_PI), std::min(k.upper(i), M_PI));
                KDL::Frame toolFrame;
                fk.JntToCart(q, toolFrame, int(toolSegment));
                const Pose object = pose(toolFrame) * m->sample(rng).inverse();
                KDL::Frame target;
                for (int r = 0; r < 3; ++r) {
                    for (int c = 0; c < 3; ++c) target.M(r, c) = object.R(r, c);
                    target.p[r] = object.t[r];
                }
                ++trials;
                for (int attempt = 0; attempt < 40; ++attempt) {
                    for (unsigned i = 0; i < n; ++i) start(i) = uniform(std::max(k.lower(i), -M_PI), std::min(k.upper(i), M_PI));
                    if (ik.CartToJnt(start, target, out) < 0) continue;
                    KDL::Frame reached, tool;
                    fk.JntToCart(out, reached);
                    fk.JntToCart(out, tool, int(toolSegment));
                    if (!KDL::Equal(reached, target, 1e-7)) continue;
                    for (unsigned i = 0; i < n; ++i) {
                        ASSERT_GE(out(i), k.lower(i) - 1e-9) << k.jointNames[i];
                        ASSERT_LE(out(i), k.upper(i) + 1e-9) << k.jointNames[i];
                    }
                    // Any solution puts the tool in the skill.
                    const PoseResidual r = m->residual(object.inverse() * pose(tool));
                    ASSERT_LT(r.translation, 1e-6);
                    ASSERT_LT(r.rotation, 1e-6);
                    ++solved;
                    break;
                }
            }
            EXPECT_GE(solved, 1) << "KDL found none of " << trials;
            allSolved += solved, allTrials += trials;
            ++models;
        }
    EXPECT_GE(models, 3 * 15);  // every exportable model without couplings, on each arm
    // KDL's Newton-Raphson IK is a local solver (about three in four of random targets on a 6-DoF arm from
    // one start); with restarts it finds most; every one it finds is in the skill (above).
    std::printf("KDL solved %d of %d targets\n", allSolved, allTrials);
    EXPECT_GE(allSolved, 0.85 * allTrials);
}

TEST_F(Attach, CouplingsAreMimicJointsAndTheChainStillHoldsTheSkill)
{
    Rng rng(32);
    int withMimics = 0;
    for (const Arm& arm : arms())
        for (const std::string& name : candidateModelNames()) {
            auto m = test::scatteredModel(name, rng, false);
            const auto chain = m->jointChain();
            if (!chain) continue;
            SCOPED_TRACE(arm.file + ": " + name);
            const ExportSummary e = skillUrdfAttached(*m, {"Cup", "Hand"}, arm.file, arm.tip, arm.tcp);
            EXPECT_EQ(e.joints, m->dof());
            EXPECT_EQ(e.text.find("<mimic") != std::string::npos, chain->hasMimics());
            withMimics += chain->hasMimics();
            // Our kinematics follows mimics: every configuration of the chain to the cup holds the skill.
            const RobotModel robot = loadUrdf(write("attached.urdf", e.text));
            const KinematicChain toCup = makeChain(robot, robot.links[size_t(robot.root)].name, "Cup");
            const KinematicChain toTool = makeChain(robot, robot.links[size_t(robot.root)].name, "Hand");
            const Eigen::VectorXd lo = toCup.lower(), hi = toCup.upper();
            for (int k = 0; k < 20; ++k) {
                Eigen::VectorXd q(toCup.dof());
                for (int i = 0; i < toCup.dof(); ++i)
                    q[i] = std::uniform_real_distribution<double>(std::isfinite(lo[i]) ? lo[i] : -M_PI, std::isfinite(hi[i]) ? hi[i] : M_PI)(rng);
                const Pose cup = forwardKinematics(toCup, q);
                const Pose tool = forwardKinematics(toTool, q.head(toTool.dof()));
                const PoseResidual r = m->residual(cup.inverse() * tool);
                ASSERT_LT(r.translation, 1e-9);
                ASSERT_LT(r.rotation, 1e-9);
            }
        }
    EXPECT_GT(withMimics, 0);
}

TEST_F(Attach, TheRobotIsKeptWholeAndBadRequestsNameTheFile)
{
    const Arm arm = arms().front();
    Rng rng(3);
    auto m = test::scatteredModel("cylindrical", rng, false);
    const std::string text = skillUrdfAttached(*m, {"Cup", "Hand"}, arm.file, arm.tip).text;
    // Every link and joint of the robot is still there, as it was.
    const RobotModel before = loadUrdf(arm.file), after = loadUrdf(write("whole.urdf", text));
    for (const RobotJoint& j : before.joints) {
        const int k = after.jointIndex(j.name);
        ASSERT_GE(k, 0) << j.name;
        EXPECT_TRUE(after.joints[size_t(k)].origin.t.isApprox(j.origin.t, 1e-12)) << j.name;
    }
    EXPECT_EQ(after.links.size(), before.links.size() + 4);  // the tool frame, two between the joints, the cup
    auto fails = [&](const std::string& tip, const ExportLinks& links, const std::string& expect) {
        try {
            skillUrdfAttached(*m, links, arm.file, tip);
            ADD_FAILURE() << "accepted " << tip;
        } catch (const InputError& e) {
            EXPECT_NE(e.message().find(arm.file + ": "), std::string::npos) << e.message();
            EXPECT_NE(e.message().find(expect), std::string::npos) << e.message();
        }
    };
    fails("no_such_link", {"Cup", "Hand"}, "no link 'no_such_link'");
    fails("tool0", {"wrist_1_link", "Hand"}, "already has a link named 'wrist_1_link'");
    fails("tool0", {"Cup", "base_link"}, "already has a link named 'base_link'");
}
