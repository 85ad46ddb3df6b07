// Robot descriptions as packages ship them (fixtures in data/urdf/upstream reproduce what upstream URDFs
// hold): xacro-expanded files, package:// URIs by each route, Collada units and up axis, STL in
// millimetres, geometry-less frames between meshed links, SRDFs and the sampled collision matrix.
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/kinematics/robot_files.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <random>

using namespace nss;

namespace {

const std::string kUpstream = std::string(NSS_TEST_DATA) + "/urdf/upstream";
const std::string kArm = kUpstream + "/ws/src/nss_arm_description/urdf/arm.urdf";

// Sets or clears an environment variable for one test.
struct ScopedEnv
{
    std::string name;
    ScopedEnv(std::string n, const std::string& value) : name(std::move(n))
    {
        if (value.empty()) unsetenv(name.c_str());
        else setenv(name.c_str(), value.c_str(), 1);
    }
    ~ScopedEnv() { unsetenv(name.c_str()); }
};

std::vector<std::string> warningsNaming(const RobotModel& m, const std::string& what)
{
    std::vector<std::string> out;
    for (const auto& w : m.warnings)
        if (w.find(what) != std::string::npos) out.push_back(w);
    return out;
}

const RobotLink& link(const RobotModel& m, const std::string& name)
{
    const int i = m.linkIndex(name);
    if (i < 0) throw std::runtime_error("no link " + name);
    return m.links[size_t(i)];
}

std::pair<Vec3, Vec3> bounds(const Mesh& mesh)
{
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const auto& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return {lo, hi};
}

} // namespace

TEST(UpstreamUrdf, AnXacroExpandedFileLoads)
{
    // The header xacro writes, its xmlns:xacro and a comment holding ${...} and $(...): not xacro.
    const RobotModel m = loadUrdf(kArm, {{kUpstream + "/extra_path"}, false});
    EXPECT_EQ(m.name, "nss_arm");
    EXPECT_GE(m.linkIndex("tool"), 0);
}

TEST(UpstreamUrdf, RealXacroContentIsRefusedAtItsLine)
{
    struct Case
    {
        std::string file;
        long line;
        const char* what;
    };
    for (const Case& c : {Case{std::string(NSS_TEST_DATA) + "/urdf/arm.urdf.xacro", 2, "<xacro:property>"},
                          Case{std::string(NSS_TEST_DATA) + "/urdf/xacro_find.urdf", 7, "$(...)"}}) {
        try {
            loadUrdf(c.file);
            ADD_FAILURE() << c.file << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line(), c.line) << e.message();
            EXPECT_EQ(e.message().rfind(c.file + ":" + std::to_string(c.line) + ": xacro content", 0), 0u) << e.message();
            EXPECT_NE(e.message().find(c.what), std::string::npos) << e.message();
        }
    }
}

TEST(UpstreamUrdf, PackageUrisResolveByEachRoute)
{
    const std::string camera = "package://nss_camera_description/meshes/camera.dae";
    {
        // All four routes: --package-path (tool), ROS_PACKAGE_PATH with the package below an entry
        // (forearm), AMENT_PREFIX_PATH's share/ (hand), the URDF's own package among its ancestors.
        ScopedEnv ros("ROS_PACKAGE_PATH", "/nonexistent:" + kUpstream + "/ros_path");
        ScopedEnv ament("AMENT_PREFIX_PATH", kUpstream + "/ament_prefix");
        const RobotModel m = loadUrdf(kArm, {{kUpstream + "/extra_path"}});
        ASSERT_EQ(m.warnings.size(), 1u) << m.warnings.front();
        EXPECT_NE(m.warnings[0].find(camera), std::string::npos) << m.warnings[0];
        for (const char* name : {"base_link", "upper_arm", "forearm", "hand", "tool"}) {
            ASSERT_EQ(link(m, name).visuals.size(), 1u) << name;
            EXPECT_TRUE(std::filesystem::is_regular_file(link(m, name).visuals[0].meshPath)) << name;
        }
        EXPECT_NE(link(m, "forearm").visuals[0].meshPath.find("ros_path/robots/nss_ros_meshes/meshes/forearm.stl"), std::string::npos);
        EXPECT_NE(link(m, "hand").visuals[0].meshPath.find("ament_prefix/share/nss_ament_meshes/meshes/hand.stl"), std::string::npos);
        EXPECT_EQ(link(m, "camera").unresolvedVisuals, std::vector<std::string>{camera});
    }
    // Each route taken away leaves exactly its mesh unresolved, named by its URI.
    struct Route
    {
        std::vector<std::string> packagePaths;
        std::string ros, ament, missing;
    };
    for (const Route& r : {Route{{}, kUpstream + "/ros_path", kUpstream + "/ament_prefix", "package://nss_tool_meshes/meshes/tool.stl"},
                           Route{{kUpstream + "/extra_path"}, "", kUpstream + "/ament_prefix", "package://nss_ros_meshes/meshes/forearm.stl"},
                           Route{{kUpstream + "/extra_path"}, kUpstream + "/ros_path", "", "package://nss_ament_meshes/meshes/hand.stl"}}) {
        ScopedEnv ros("ROS_PACKAGE_PATH", r.ros);
        ScopedEnv ament("AMENT_PREFIX_PATH", r.ament);
        const RobotModel m = loadUrdf(kArm, {r.packagePaths});
        EXPECT_EQ(m.warnings.size(), 2u);
        EXPECT_EQ(warningsNaming(m, r.missing).size(), 1u) << r.missing;
        EXPECT_EQ(warningsNaming(m, camera).size(), 1u);
    }
    // The ancestors route alone: the URDF's own package is found from a copy of it anywhere.
    const RobotModel bare = loadUrdf(kArm, {{}, false});
    EXPECT_EQ(bare.warnings.size(), 4u);
    EXPECT_EQ(link(bare, "base_link").visuals.size(), 1u);
    EXPECT_EQ(link(bare, "upper_arm").visuals.size(), 1u);
}

TEST(UpstreamUrdf, ARelativeOrFileUriResolvesAgainstTheUrdf)
{
    const PackageResolver r(kArm, {}, false);
    std::string why;
    EXPECT_TRUE(r.resolve("../meshes/visual/upper.stl", why).has_value()) << why;
    EXPECT_FALSE(r.resolve("file:///nonexistent/x.stl", why).has_value());
    EXPECT_NE(why.find("/nonexistent/x.stl"), std::string::npos);
    EXPECT_FALSE(r.resolve("package://../etc/passwd", why).has_value());
}

TEST(UpstreamUrdf, ColladaKeepsItsUnitAndIsNotTurnedUp)
{
    // 20 x 4 x 10 cm, written in centimetres with Y_UP: metres, and the 4 cm still along y (ROS tools
    // do not apply the up axis; assimp alone would leave Y_UP as is and turn a Z_UP file).
    const std::string dae = kUpstream + "/ws/src/nss_arm_description/meshes/visual/base.dae";
    const auto [lo, hi] = bounds(loadMesh(dae));
    EXPECT_NEAR(hi.x() - lo.x(), 0.20, 1e-6);
    EXPECT_NEAR(hi.y() - lo.y(), 0.04, 1e-6);
    EXPECT_NEAR(lo.y(), 0.0, 1e-6);
    EXPECT_NEAR(hi.z() - lo.z(), 0.10, 1e-6);
    const ColouredMesh coloured = loadColouredMesh(dae);
    ASSERT_EQ(coloured.parts.size(), 1u);
    ASSERT_TRUE(coloured.parts[0].colour.has_value());
    EXPECT_NEAR((*coloured.parts[0].colour)[2], 0.9f, 1e-4);
    EXPECT_NEAR((*coloured.parts[0].colour)[0], 0.1f, 1e-4);
}

TEST(UpstreamUrdf, AMillimetreStlScaledByTheUrdfCollidesAtItsSize)
{
    const RobotModel m = loadUrdf(kArm, {{}, false});
    const LinkShape& upper = link(m, "upper_arm").collisions.at(0);
    EXPECT_EQ(upper.meshScale, Vec3::Constant(0.001));
    const KinematicChain chain = makeChain(m, "base_link", "tool");
    // At rest the upper arm spans z 0.1..0.5 in the base frame, 3 cm either side of its axis.
    auto ballAt = [](double x) {
        SceneObject ball;
        ball.name = "ball";
        ball.pose.t = Vec3(x, 0, 0.45);
        ball.shape.kind = LinkShape::Sphere;
        ball.shape.size = Vec3(0.01, 0, 0);
        return ball;
    };
    const Eigen::VectorXd rest = Eigen::VectorXd::Zero(chain.dof());
    EXPECT_TRUE(CollisionWorld(chain, {ballAt(0.035)}).firstCollision(rest).has_value());
    EXPECT_FALSE(CollisionWorld(chain, {ballAt(0.045)}).firstCollision(rest).has_value());
}

TEST(UpstreamUrdf, LinksWithoutGeometryBetweenMeshedOnesMakeThemAdjacent)
{
    const RobotModel m = loadUrdf(kArm, {{}, false});
    const auto adjacent = adjacentGeometryLinks(m);
    auto has = [&](const std::string& a, const std::string& b) {
        return std::find(adjacent.begin(), adjacent.end(), std::pair{std::min(a, b), std::max(a, b)}) != adjacent.end();
    };
    EXPECT_TRUE(has("base_link", "upper_arm"));  // through link_1 and link_2_frame
    EXPECT_TRUE(has("upper_arm", "forearm"));
    EXPECT_TRUE(has("forearm", "hand"));
    EXPECT_TRUE(has("forearm", "camera"));
    EXPECT_FALSE(has("base_link", "forearm"));
    EXPECT_EQ(adjacent.size(), 4u);
    EXPECT_EQ(basicAllowedCollisions(m).count(AllowedCollisions::Reason::Adjacent), 4u);
}

TEST(UpstreamUrdf, TheSrdfBesideTheUrdfDisablesItsPairs)
{
    const std::optional<std::string> srdf = findSrdf(kArm, "nss_arm");
    ASSERT_TRUE(srdf.has_value());
    EXPECT_NE(srdf->find("nss_arm_description/srdf/arm.srdf"), std::string::npos);
    const auto pairs = readDisabledCollisions(*srdf);
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[1], (std::pair<std::string, std::string>{"camera", "upper_arm"}));
    const RobotModel m = loadUrdf(kArm, {{}, false});
    CollisionMatrixOptions o;
    o.samples = 0;  // no sampling: what is allowed comes from the tree, the rest pose and the SRDF
    o.useCache = false;
    EXPECT_FALSE(robotAllowedCollisions(m, o).allowed("upper_arm", "camera"));
    o.srdf = srdf;
    const AllowedCollisions withSrdf = robotAllowedCollisions(m, o);
    EXPECT_TRUE(withSrdf.allowed("upper_arm", "camera"));
    EXPECT_EQ(withSrdf.pairs.at({"camera", "upper_arm"}), AllowedCollisions::Reason::Srdf);
    // A broken SRDF names its line.
    const std::string bad = testing::TempDir() + "/bad.srdf";
    std::ofstream(bad) << "<robot name=\"x\">\n  <disable_collisions link1=\"a\"/>\n</robot>\n";
    try {
        readDisabledCollisions(bad);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.message(), bad + ":2: <disable_collisions> needs link1 and link2");
    }
}

TEST(UpstreamUrdf, TheSampledMatrixIsCachedByContentAndHoldsUp)
{
    const RobotModel m = loadUrdf(kArm, {{}, false});
    const std::string cache = testing::TempDir() + "/nss-matrix-cache";
    std::filesystem::remove_all(cache);
    CollisionMatrixOptions o;
    o.cacheDir = cache;
    o.samples = 1500;
    bool fromCache = true;
    const AllowedCollisions first = robotAllowedCollisions(m, o, &fromCache);
    EXPECT_FALSE(fromCache);
    const AllowedCollisions second = robotAllowedCollisions(m, o, &fromCache);
    EXPECT_TRUE(fromCache);
    EXPECT_EQ(first.pairs, second.pairs);
    EXPECT_GT(first.count(AllowedCollisions::Reason::Never), 0u);
    // The forearm folded back puts the hand against the upper arm (|joint_3| near its 3.1 rad limit): a
    // rare but real collision, which stays checked.
    EXPECT_FALSE(first.allowed("hand", "upper_arm"));
    // What the matrix calls "never" does not collide in fresh configurations either (another seed).
    const KinematicChain chain = makeChain(m, "base_link", "tool");
    std::mt19937_64 rng(99);
    AllowedCollisions onlyTree = basicAllowedCollisions(m);
    const CollisionWorld everyPair(chain, {}, &onlyTree);
    int checkedHits = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Eigen::VectorXd q(chain.dof());
        for (int k = 0; k < chain.dof(); ++k) q[k] = std::uniform_real_distribution<double>(chain.lower()[k], chain.upper()[k])(rng);
        if (auto hit = everyPair.firstCollision(q)) {
            EXPECT_FALSE(first.allowed(hit->first, hit->second) && first.pairs.at({std::min(hit->first, hit->second),
                                                                                   std::max(hit->first, hit->second)}) ==
                                                                      AllowedCollisions::Reason::Never)
                << hit->first << " - " << hit->second;
            ++checkedHits;
        }
    }
    EXPECT_GT(checkedHits, 0);  // the arm does fold onto itself: the check above saw collisions
    // Another robot file (one byte changed) is sampled anew.
    const std::string copy = testing::TempDir() + "/arm-copy.urdf";
    std::filesystem::copy_file(kArm, copy, std::filesystem::copy_options::overwrite_existing);
    std::ofstream(copy, std::ios::app) << "\n<!-- changed -->\n";
    robotAllowedCollisions(loadUrdf(copy, {{}, false}), o, &fromCache);
    EXPECT_FALSE(fromCache);
}

// The built-in robots are drawn from meshes of their own (robots/make-link-meshes.py), each link's
// around its collision geometry: every collision shape's centre inside the link's drawn bounds, and
// the drawing no more than 8 cm beyond the collision shapes (a mesh in the wrong frame fails both).
TEST(BuiltInRobots, AreDrawnFromTheirOwnMeshesAroundTheirCollisions)
{
    for (const char* file : {"/ur5/ur5.urdf", "/icub/icub_upper_body.urdf"}) {
        SCOPED_TRACE(file);
        const RobotModel m = loadUrdf(std::string(NSS_ROBOTS) + file);
        int meshed = 0;
        for (const RobotLink& link : m.links) {
            SCOPED_TRACE(link.name);
            EXPECT_TRUE(link.unresolvedVisuals.empty());
            if (link.collisions.empty()) continue;
            Eigen::AlignedBox3d drawn, collides;
            for (const LinkShape& v : link.visuals) {
                if (v.kind != LinkShape::MeshFile) continue;
                const Mesh mesh = loadMesh(v.meshPath);
                ASSERT_FALSE(mesh.triangles.empty());
                for (const Vec3& p : mesh.vertices) drawn.extend(v.origin * p.cwiseProduct(v.meshScale));
            }
            if (drawn.isEmpty()) continue;  // a small joint link drawn by its neighbours
            ++meshed;
            for (const LinkShape& c : link.collisions) {
                const double r = c.kind == LinkShape::Box ? 0.5 * c.size.norm() : c.kind == LinkShape::Cylinder ? std::hypot(c.size.x(), 0.5 * c.size.y()) : c.size.x();
                EXPECT_TRUE(drawn.contains(c.origin.t)) << "collision centre " << c.origin.t.transpose() << " outside the drawing "
                                                        << drawn.min().transpose() << " .. " << drawn.max().transpose();
                collides.extend(c.origin.t + Vec3::Constant(r));
                collides.extend(c.origin.t - Vec3::Constant(r));
            }
            const Vec3 beyond = (drawn.max() - collides.max()).cwiseMax(collides.min() - drawn.min());
            EXPECT_LT(beyond.maxCoeff(), 0.08) << "the drawing reaches " << beyond.transpose() << " beyond the collisions";
        }
        EXPECT_GE(meshed, 6);
    }
}
