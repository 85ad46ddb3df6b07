// Mesh import through assimp (STL, OBJ, PLY, Collada, glTF; units; Z-up) and primitive fitting on meshes.
#include "nullspace_studio/error.h"
#include "nullspace_studio/constraints/mesh_primitives.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/synth/object_meshes.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace nss;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / ("nss_mesh_" + std::to_string(::getpid()) + "_" + name)).string(); }
constexpr double kDeg = M_PI / 180;

Mesh transformed(const Mesh& m, const Pose& p, double scale = 1)
{
    Mesh out = m;
    for (auto& v : out.vertices) v = p * (scale * v);
    return out;
}
} // namespace

TEST(Mesh, EveryFormatRoundTripsAndTheCupIsRecoveredWithinAMillimetre)
{
    const Mesh cup = objectMesh("cup");
    for (const char* format : {"stlb", "stl", "objnomtl", "ply", "collada", "glb2"}) {
        const std::string ext = std::string(format) == "stlb" || std::string(format) == "stl" ? ".stl"
                                : std::string(format) == "objnomtl" ? ".obj" : std::string(format) == "collada" ? ".dae"
                                : std::string(format) == "glb2" ? ".glb" : ".ply";
        const std::string path = tmp(std::string("cup_") + format + ext);
        saveMesh(path, cup, format);
        Mesh back = loadMesh(path);
        fs::remove(path);
        ASSERT_EQ(back.triangles.size(), cup.triangles.size()) << format;
        RevolvedFit f = fitRevolved(back);
        EXPECT_LT(angleBetween(f.axis, Vec3::UnitY()), 1 * kDeg) << format;  // points from the bottom up
        EXPECT_NEAR(f.radius, 0.04, 0.001) << format;
        EXPECT_NEAR(f.innerRadius, 0.036, 0.001) << format;
        EXPECT_NEAR(f.height, 0.10, 0.001) << format;
        EXPECT_LT((f.bottomCenter - Vec3(0, -0.05, 0)).norm(), 0.001) << format;
        EXPECT_LT(f.rmsRadial, 1e-4) << format;
    }
}

TEST(Mesh, MillimetresAndZUpAreConverted)
{
    // A CAD export in millimetres with Z up: turn the cup so that its axis is z, scale by 1000.
    Mesh mm = transformed(objectMesh("cup"), Pose{rotAxis(Vec3::UnitX(), M_PI / 2), Vec3::Zero()}, 1000);
    const std::string path = tmp("cup_mm_zup.stl");
    saveMesh(path, mm, "stlb");
    Mesh back = loadMesh(path, {meshUnitScale("mm"), true});
    fs::remove(path);
    RevolvedFit f = fitRevolved(back);
    EXPECT_LT(angleBetween(f.axis, Vec3::UnitY()), 1 * kDeg);
    EXPECT_NEAR(f.radius, 0.04, 0.001);
    EXPECT_NEAR(f.height, 0.10, 0.001);
    EXPECT_THROW(meshUnitScale("furlongs"), std::invalid_argument);
}

TEST(Mesh, AxisAndPlanesOfAPlacedBottle)
{
    const Pose where{rotAxis(Vec3(1, 0.3, -0.2).normalized(), 0.7), Vec3(0.3, -0.1, 0.25)};
    RevolvedFit f = fitRevolved(transformed(objectMesh("bottle"), where));
    EXPECT_LT(angleBetween(f.axis, where.R * Vec3::UnitY()), 1 * kDeg);
    EXPECT_NEAR(f.radius, 0.035, 0.001);
    EXPECT_NEAR(f.height, 0.27, 0.001);
    EXPECT_LT((f.bottomCenter - where * Vec3(0, -0.11, 0)).norm(), 0.001);
    EXPECT_LT((f.topCenter() - where * Vec3(0, 0.16, 0)).norm(), 0.001);
    EXPECT_EQ(f.innerRadius, 0.0);  // a closed bottle has no inner wall
}

TEST(Mesh, TrayTopAndExtents)
{
    BoxFit b = fitBox(objectMesh("tray"));
    EXPECT_LT(angleBetween(b.up, Vec3::UnitY()), 1 * kDeg);
    EXPECT_NEAR(b.lengthExtent, 0.40, 0.001);
    EXPECT_NEAR(b.widthExtent, 0.30, 0.001);
    EXPECT_NEAR(b.thickness, 0.04, 0.001);
    EXPECT_NEAR(b.topCenter.y(), 0.03, 0.001);
    // A box is no solid of revolution: its wall normals are far from radial, a cup's are not.
    EXPECT_GT(fitRevolved(objectMesh("tray")).normalDeviation, 10 * kDeg);
    EXPECT_LT(fitRevolved(objectMesh("cup")).normalDeviation, 3 * kDeg);
}

TEST(Mesh, BadFilesNameTheFile)
{
    const std::string garbage = tmp("garbage.stl");
    std::ofstream(garbage) << "solid nothing\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n";
    for (const std::string& p : {garbage, tmp("missing.obj")}) {
        try {
            loadMesh(p);
            FAIL() << p;
        } catch (const InputError& e) {
            EXPECT_EQ(e.message().rfind(p + ": ", 0), 0u) << e.message();
            EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        }
    }
    fs::remove(garbage);
}
