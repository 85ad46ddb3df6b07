// Rigid bodies built from markers: the Kabsch fit against known template poses with noise, an
// occluded marker, a swapped pair (missing, never a wrong pose), and the same body from a Motive
// marker-only CSV and from a C3D file.
#include "c3d_writer.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/marker_bodies.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/take_io.h"
#include "nullspace_studio/manifolds/coordinates.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <fstream>
#include <unistd.h>

using namespace nss;

namespace {

const std::vector<Vec3> kTemplate = {Vec3(0.04, 0, 0), Vec3(-0.02, 0.03, 0.01), Vec3(0, -0.025, 0.035), Vec3(0.01, 0.02, -0.03)};

struct Truth
{
    Recording rec;
    std::vector<Pose> poses;
    std::vector<char> swapped;
};

// A body turning and moving, its four markers seen with 0.2 mm noise; marker 3 hidden every fifth
// frame, markers 1 and 2 also every 23rd (two left), markers 0 and 1 swapped every 31st.
Truth take(size_t frames)
{
    Truth t;
    Rng rng(4);
    std::normal_distribution<double> g(0, 0.0002);
    t.rec.file = "markers.csv";
    t.rec.frameRate = 120;
    for (int k = 0; k < 4; ++k) t.rec.markers.push_back({"Cup:" + std::to_string(k + 1), std::to_string(k), "Marker", {}});
    const double nan = std::nan("");
    for (size_t f = 0; f < frames; ++f) {
        const Pose p{expSO3(Vec3(0.02 * double(f), 0.5, -0.01 * double(f))), Vec3(0.3 + 0.001 * double(f), 0.8, -0.2)};
        t.poses.push_back(p);
        t.swapped.push_back(f % 31 == 7);
        t.rec.frames.push_back(int64_t(f));
        t.rec.times.push_back(double(f) / 120);
        t.rec.lines.push_back(long(f) + 8);
        for (size_t k = 0; k < 4; ++k) {
            size_t from = k;
            if (t.swapped.back() && k < 2) from = 1 - k;
            Vec3 x = p * kTemplate[from] + Vec3(g(rng), g(rng), g(rng));
            const bool hidden = (k == 3 && f % 5 == 0) || ((k == 1 || k == 2) && f % 23 == 0);
            auto& xyz = t.rec.markers[k].xyz;
            if (hidden) xyz.insert(xyz.end(), {nan, nan, nan});
            else xyz.insert(xyz.end(), {x.x(), x.y(), x.z()});
        }
    }
    return t;
}

ObjectLibrary cupFromMarkers(bool positions)
{
    ObjectLibrary lib;
    lib.file = "objects.json";
    ObjectDef cup;
    cup.name = "cup";
    cup.body = "Cup";
    cup.markers = {"Cup:1", "Cup:2", "Cup:3", "Cup:4"};
    if (positions) cup.markerPositions = kTemplate;
    lib.objects.push_back(cup);
    return lib;
}

// Every pose the body has is the true one (within the noise); returns how many frames have one.
size_t expectNoWrongPose(const Recording& rec, const Truth& t, const Pose& frameOnBody = {})
{
    const BodyTrack* b = rec.body("Cup");
    EXPECT_NE(b, nullptr);
    if (!b) return 0;
    size_t posed = 0;
    for (size_t f = 0; f < rec.frameCount(); ++f) {
        if (!b->valid(f)) continue;
        ++posed;
        const Pose want = t.poses[f] * frameOnBody;
        EXPECT_LT((b->pose(f).t - want.t).norm(), 0.0008) << "frame " << f;
        EXPECT_LT(rotationAngle(b->pose(f).R, want.R), 0.02) << "frame " << f;
    }
    return posed;
}

} // namespace

TEST(MarkerBodies, KabschRecoversThePoseAndNeverGivesAWrongOne)
{
    Truth t = take(400);
    Recording rec = t.rec;
    const auto reports = addMarkerBodies(rec, cupFromMarkers(true));
    ASSERT_EQ(reports.size(), 1u);
    const size_t posed = expectNoWrongPose(rec, t);
    // Missing: the frames with two markers seen; the swapped frames are left out (or fitted without
    // the swapped marker when the other three remain), never posed wrongly.
    size_t twoSeen = 0, swapped = 0;
    for (size_t f = 0; f < 400; ++f) twoSeen += f % 23 == 0, swapped += t.swapped[f];
    EXPECT_EQ(reports[0].tooFew, twoSeen);
    EXPECT_GE(posed, 400 - twoSeen - swapped);
    EXPECT_GT(reports[0].rejected + reports[0].leftOut, 0u);
    EXPECT_EQ(reports[0].fitted, posed);
}

TEST(MarkerBodies, WithoutPositionsTheFrameIsWhereAllAreFirstSeen)
{
    Truth t = take(100);
    Recording rec = t.rec;
    addMarkerBodies(rec, cupFromMarkers(false));
    // Frame 1 is the first with all four: the body frame is then the world's axes at their centroid.
    Vec3 c = Vec3::Zero();
    for (const auto& m : kTemplate) c += m;
    const Pose atFirst{t.poses[1].R.transpose(), c / 4.0};  // body -> template frame at frame 1
    expectNoWrongPose(rec, t, atFirst);
}

TEST(MarkerBodies, FromAMotiveMarkerCsvAndFromAC3dFile)
{
    Truth t = take(200);
    const std::string dir = std::filesystem::temp_directory_path() / ("nss_markers_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    writeMotiveCsv(dir + "/markers.csv", t.rec);
    nss::test::C3dSpec s;
    s.labels = {"Cup:1", "Cup:2", "Cup:3", "Cup:4"};
    for (size_t f = 0; f < 200; ++f) {
        std::vector<std::array<float, 4>> row;
        for (const auto& m : t.rec.markers) {
            const Vec3 p = m.position(f) * 1000;  // mm
            row.push_back({float(p.x()), float(p.y()), float(p.z()), m.valid(f) ? 1.0f : -1.0f});
        }
        s.data.push_back(row);
    }
    nss::test::saveC3d(dir + "/markers.c3d", s);
    for (const char* name : {"/markers.csv", "/markers.c3d"}) {
        Recording rec = readTake(dir + name);
        addMarkerBodies(rec, cupFromMarkers(true));
        EXPECT_GT(expectNoWrongPose(rec, t), 150u) << name;
    }
    std::filesystem::remove_all(dir);
}

TEST(MarkerBodies, AMarkerTheTakeLacksOrALineOfMarkersIsRefused)
{
    Truth t = take(10);
    ObjectLibrary lib = cupFromMarkers(true);
    lib.objects[0].markers[2] = "Cup:9";
    try {
        addMarkerBodies(t.rec, lib);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.message().find("objects.json: object 'cup': marker 'Cup:9' is not in markers.csv"), std::string::npos) << e.message();
    }
    lib = cupFromMarkers(true);
    lib.objects[0].markerPositions = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.02, 0, 0), Vec3(0.03, 0, 0)};
    EXPECT_THROW(addMarkerBodies(t.rec, lib), InputError);
}

TEST(MarkerBodies, TheLibraryReadsMarkersAndRefusesTooFew)
{
    const std::string path = std::filesystem::temp_directory_path() / ("nss_markers_lib_" + std::to_string(::getpid()) + ".json");
    std::ofstream(path) << R"({"objects": [{"name": "cup", "body": "Cup", "markers": ["a", "b", "c"],
        "marker_positions": [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0]], "geometries": []}]})";
    const ObjectLibrary lib = readObjectLibrary(path);
    EXPECT_EQ(lib.objects[0].markers.size(), 3u);
    EXPECT_NEAR(lib.objects[0].markerPositions[1].x(), 0.1, 1e-12);
    EXPECT_TRUE(hasMarkerBodies(lib));
    std::ofstream(path) << R"({"objects": [{"name": "cup", "markers": ["a", "b"]}]})";
    try {
        readObjectLibrary(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.message().find("'markers' must name three or more markers"), std::string::npos) << e.message();
    }
    std::filesystem::remove(path);
}
