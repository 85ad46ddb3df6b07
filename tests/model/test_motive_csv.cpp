// The Motive CSV reader against fixtures that reproduce what real exports look like (see tests/data/motive).
#include "nss/error.h"
#include "nss/motive_csv.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace nss;

namespace {
std::string fixture(const std::string& name) { return std::string(NSS_TEST_DATA) + "/motive/" + name; }

// Expects InputError whose message starts with FILE:LINE (or FILE: when line is 0) and mentions `what`.
void expectError(const std::string& name, long line, const std::string& what)
{
    try {
        readMotiveCsv(fixture(name));
        FAIL() << name << " was accepted";
    } catch (const InputError& e) {
        std::string prefix = fixture(name) + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
        EXPECT_EQ(e.message().rfind(prefix, 0), 0u) << e.message();
        EXPECT_NE(e.message().find(what), std::string::npos) << e.message();
        EXPECT_EQ(e.message().find('\n'), std::string::npos);
    }
}
} // namespace

TEST(MotiveCsv, Reads121LayoutWithoutRowLabels)
{
    Recording r = readMotiveCsv(fixture("motive121_layout.csv"));
    ASSERT_EQ(r.frameCount(), 4u);
    ASSERT_EQ(r.bodies.size(), 1u);
    EXPECT_EQ(r.bodies[0].name, "Rigid Body 1");
    EXPECT_EQ(r.bodies[0].id, "CF5107FCB3ED11E565670A50E6808782");  // quotes removed
    EXPECT_DOUBLE_EQ(r.frameRate, 120.0);
    EXPECT_EQ(r.header.at("Format Version"), "1.21");
    // W ~ -1: the rotation is close to identity whatever the sign.
    EXPECT_LT(rotationAngle(r.bodies[0].pose(0).R, Mat3::Identity()), 1e-3);
    EXPECT_NEAR(r.bodies[0].pose(2).t.z(), 0.076621, 1e-9);
    // Rigid body marker (with its Marker Quality column), unlabeled marker (always empty), labelled marker.
    ASSERT_EQ(r.markers.size(), 3u);
    EXPECT_EQ(r.markers[0].type, "Rigid Body Marker");
    EXPECT_NEAR(r.markers[0].position(0).y(), 0.019136, 1e-12);
    EXPECT_EQ(r.markers[1].name, "Unlabeled:108");
    for (size_t f = 0; f < 4; ++f) EXPECT_FALSE(r.markers[1].valid(f));  // missing, never zero
    EXPECT_EQ(r.markers[2].name, "Rigid Body 1:Marker1");
    EXPECT_NEAR(r.markers[2].position(3).z(), 0.009813, 1e-12);  // the last cell despite CRLF
}

TEST(MotiveCsv, ReadsResavedNumbersJumpsAndOcclusion)
{
    Recording r = readMotiveCsv(fixture("motive123_resaved.csv"));
    ASSERT_EQ(r.frameCount(), 4u);
    EXPECT_EQ(r.frames.front(), 72210);
    EXPECT_EQ(r.frames[2], 72215);  // a jump: frames are not assumed consecutive
    EXPECT_EQ(r.frames[3], 80000);
    EXPECT_DOUBLE_EQ(r.times[0], 722.1);  // frame / export rate
    ASSERT_EQ(r.bodies.size(), 2u);
    const BodyTrack* bird = r.body("bird 2:left");
    ASSERT_NE(bird, nullptr);
    EXPECT_TRUE(bird->valid(0));
    EXPECT_FALSE(bird->valid(1));  // all 8 cells empty: occluded
    EXPECT_TRUE(r.body("device02")->valid(1));
    EXPECT_DOUBLE_EQ(bird->pose(2).t.x(), 1051.0);  // trimmed integers are numbers too
    // The quaternion sign is kept continuous along the take.
    const auto& d = r.body("device02")->data;
    for (size_t f = 1; f < 4; ++f) {
        double dot = 0;
        for (int k = 0; k < 4; ++k) dot += d[7 * f + k] * d[7 * (f - 1) + k];
        EXPECT_GE(dot, 0.0);
    }
}

TEST(MotiveCsv, ReadsEulerDegreesAndMillimetres)
{
    Recording r = readMotiveCsv(fixture("euler_xyz_mm.csv"));
    ASSERT_EQ(r.frameCount(), 3u);
    const BodyTrack& h = r.bodies[0];
    EXPECT_NEAR(h.pose(0).t.x(), 0.1, 1e-12);
    EXPECT_NEAR(h.pose(1).t.x(), 0.1005, 1e-12);
    EXPECT_LT(rotationAngle(h.pose(0).R, rotAxis(Vec3::UnitX(), M_PI / 2)), 1e-9);
    EXPECT_LT(rotationAngle(h.pose(1).R, rotAxis(Vec3::UnitY(), M_PI / 2)), 1e-9);
    EXPECT_LT(rotationAngle(h.pose(2).R, rotAxis(Vec3::UnitZ(), M_PI / 2)), 1e-9);
}

TEST(MotiveCsv, RemapsZUpToYUp)
{
    MotiveReadOptions o;
    o.zUpToYUp = true;
    Recording r = readMotiveCsv(fixture("euler_xyz_mm.csv"), o);
    EXPECT_NEAR(r.bodies[0].pose(0).t.y(), 0.3, 1e-12);   // z up becomes y up
    EXPECT_NEAR(r.bodies[0].pose(0).t.z(), -0.2, 1e-12);
}

TEST(MotiveCsv, BadInputNamesFileAndLine)
{
    expectError("bad_truncated.csv", 9, "truncated");
    expectError("bad_columns.csv", 9, "fields");
    expectError("bad_number.csv", 9, "'zero' is not a finite number");
    expectError("bad_nan.csv", 9, "not a finite number");
    expectError("bad_rotation_type.csv", 1, "Rodrigues");
    expectError("bad_units.csv", 1, "Furlongs");
    expectError("bad_duplicate_body.csv", 4, "duplicate");
    expectError("bad_empty_take.csv", 7, "no data rows");
    expectError("bad_empty_file.csv", 0, "empty file");
    expectError("bad_no_header.csv", 1, "Format Version");
    expectError("bad_quaternion_norm.csv", 8, "quaternion");
    expectError("does_not_exist.csv", 0, "cannot open");
}

TEST(MotiveCsv, WriterRoundTrip)
{
    Recording r = readMotiveCsv(fixture("motive123_resaved.csv"));
    auto path = (std::filesystem::temp_directory_path() / "nss_roundtrip.csv").string();
    MotiveWriteOptions o;
    o.lengthUnits = "Millimeters";
    writeMotiveCsv(path, r, o);
    Recording back = readMotiveCsv(path);
    ASSERT_EQ(back.frameCount(), r.frameCount());
    EXPECT_EQ(back.frames, r.frames);
    for (size_t b = 0; b < r.bodies.size(); ++b)
        for (size_t f = 0; f < r.frameCount(); ++f) {
            ASSERT_EQ(back.bodies[b].valid(f), r.bodies[b].valid(f));
            if (!r.bodies[b].valid(f)) continue;
            EXPECT_LT((back.bodies[b].pose(f).t - r.bodies[b].pose(f).t).norm(), 1e-8);
            EXPECT_LT(rotationAngle(back.bodies[b].pose(f).R, r.bodies[b].pose(f).R), 1e-5);
        }
    std::filesystem::remove(path);
}
