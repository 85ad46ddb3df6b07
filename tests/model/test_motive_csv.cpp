// The Motive CSV reader against fixtures that reproduce what real exports look like (see tests/data/motive).
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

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

TEST(MotiveCsv, ATakeCutShortIsReadWithWarningsThatNameWhatIsMissing)
{
    // As the real export it reproduces: the header promises 190951 frames, the file stops inside its
    // second row.
    const Recording r = readMotiveCsv(fixture("cut_short.csv"));
    ASSERT_EQ(r.frameCount(), 1u);
    EXPECT_EQ(r.frames[0], 1);
    EXPECT_TRUE(r.bodies.at(0).valid(0));
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0], fixture("cut_short.csv") + ":9: warning: the file is cut short: its last row is incomplete and was dropped");
    EXPECT_EQ(r.warnings[1], fixture("cut_short.csv") + ": warning: the take is cut short: its header promises 190951 frames "
                                                        "(Total Exported Frames), the file holds 1; frames 2-190951 are missing");
    // A whole take has no warnings.
    EXPECT_TRUE(readMotiveCsv(std::string(NSS_DEMOS) + "/grasp.csv").warnings.empty());
}

TEST(MotiveCsv, BadInputNamesFileAndLine)
{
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

namespace {

// A take of two bodies and `markers` markers moving a little, written with our writer.
std::string writeTake(const std::string& name, size_t frames, size_t markers)
{
    Recording rec;
    rec.frameRate = 120;
    for (const char* b : {"Cup", "Hand"}) {
        BodyTrack t;
        t.name = b;
        t.id = std::to_string(rec.bodies.size() + 1);
        t.type = "Rigid Body";
        rec.bodies.push_back(t);
    }
    for (size_t m = 0; m < markers; ++m) rec.markers.push_back({"Hand:M" + std::to_string(m), "", "Marker", {}});
    for (size_t f = 0; f < frames; ++f) {
        rec.frames.push_back(int64_t(f));
        rec.times.push_back(double(f) / 120);
        rec.lines.push_back(0);
        for (auto& b : rec.bodies) {
            const double s = 0.001 * double(f);
            const double v[7] = {0, std::sin(s), 0, std::cos(s), 0.1 * s, 0.2, double(&b - rec.bodies.data())};
            b.data.insert(b.data.end(), v, v + 7);
        }
        for (auto& m : rec.markers) {
            const double v[3] = {0.01 * double(f % 7), 0.3, 0.1};
            m.xyz.insert(m.xyz.end(), v, v + 3);
        }
    }
    const std::string path = (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".csv")).string();
    writeMotiveCsv(path, rec);
    return path;
}

} // namespace

TEST(MotiveCsv, ATakeThatWouldNotFitInMemoryIsRefusedWithWhatItNeeds)
{
    const std::string path = writeTake("big_take", 3000, 40);
    MotiveReadOptions small;
    small.memoryBudget = 1 << 20;  // 3000 frames x (2 bodies + 40 markers) need ~3.4 MB
    try {
        readMotiveCsv(path, small);
        ADD_FAILURE() << "a take needing more than the budget was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.message().rfind(path + ":", 0), 0u) << e.message();
        EXPECT_NE(e.message().find("needs about"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("40 markers"), std::string::npos) << e.message();
        EXPECT_EQ(e.message().find('\n'), std::string::npos);
    }
    // Only the body a fit needs, without markers: a fraction of the take, within the same budget, the
    // same numbers as a full read.
    MotiveReadOptions lean = small;
    lean.bodies = {"Hand"};
    lean.markers = false;
    const Recording part = readMotiveCsv(path, lean);
    const Recording all = readMotiveCsv(path);
    ASSERT_EQ(part.bodies.size(), 1u);
    EXPECT_TRUE(part.markers.empty());
    EXPECT_EQ(part.bodies[0].name, "Hand");
    EXPECT_EQ(part.bodies[0].data, all.bodies[1].data);
    EXPECT_EQ(part.frames, all.frames);
    // A body the take does not have is named, with the ones it has.
    lean.bodies = {"Bottle"};
    try {
        readMotiveCsv(path, lean);
        ADD_FAILURE() << "a missing body was not reported";
    } catch (const InputError& e) {
        EXPECT_NE(e.message().find("no rigid body 'Bottle' in the take (it has: 'Cup', 'Hand')"), std::string::npos) << e.message();
    }
    std::filesystem::remove(path);
}

TEST(MotiveCsv, ATwoGigabyteFileIsRefusedOrReadWithinBoundedMemory)
{
    // A real take padded to 2 GB with zeros (sparse: no disk used): either the memory check refuses it,
    // or the reader meets the padding as a line too long to be text. Never an allocation of 2 GB for a line.
    const std::string path = writeTake("two_gb", 200, 0);
    std::filesystem::resize_file(path, size_t(2) << 30);
    for (size_t budget : {size_t(0), size_t(100) << 20}) {
        MotiveReadOptions o;
        o.memoryBudget = budget;
        try {
            readMotiveCsv(path, o);
            ADD_FAILURE() << "the padded take was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.message().rfind(path + ":", 0), 0u) << e.message();
            if (budget) {
                EXPECT_NE(e.message().find("needs about"), std::string::npos) << e.message();
            } else {
                EXPECT_TRUE(e.message().find("longer than 64 MB") != std::string::npos ||
                            e.message().find("needs about") != std::string::npos) << e.message();
            }
        }
    }
    std::filesystem::remove(path);
}
