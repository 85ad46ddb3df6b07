// The C3D reader against files our test writer makes, one quirk of real files each: DEC floats, SGI
// byte order, integer data, float data with a scale, analog samples between the points, a first frame
// that is not 1, 70,000 frames, invalid residuals, a file cut short, a DATA_START that disagrees, a
// ROTATION group; and malformed files refused with the byte or parameter at fault.
#include "c3d_writer.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/c3d.h"
#include "nullspace_studio/io/take_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace nss;
using nss::test::C3dSpec;

namespace {

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() / ("nss_c3d_" + std::to_string(::getpid()) + "_" + name)).string();
}

// A take of three markers moving on circles, the second hidden every seventh frame.
C3dSpec circles(size_t frames, int processor, bool floats)
{
    C3dSpec s;
    s.processor = processor;
    s.floats = floats;
    s.labels = {"Cup:1", "Cup:2", "Hand:1"};
    for (size_t f = 0; f < frames; ++f) {
        std::vector<std::array<float, 4>> row;
        for (size_t k = 0; k < 3; ++k) {
            const double a = 0.01 * double(f) + double(k);
            row.push_back({float(100 * std::cos(a) + 10 * k), float(100 * std::sin(a)), float(500 + 20 * k), k == 1 && f % 7 == 0 ? -1.0f : 2.0f});
        }
        s.data.push_back(row);
    }
    return s;
}

Recording readSpec(const C3dSpec& s, const std::string& name)
{
    const std::string path = tempPath(name);
    nss::test::saveC3d(path, s);
    Recording rec = readC3d(path);
    std::filesystem::remove(path);
    return rec;
}

void expectSame(const C3dSpec& s, const Recording& rec, double tol, const std::string& what)
{
    ASSERT_EQ(rec.markers.size(), s.labels.size()) << what;
    ASSERT_EQ(rec.frameCount(), std::min(s.data.size(), s.framesWritten)) << what;
    for (size_t k = 0; k < s.labels.size(); ++k) {
        EXPECT_EQ(rec.markers[k].name, s.labels[k]) << what;
        for (size_t f = 0; f < rec.frameCount(); f += 13) {
            const auto& v = s.data[f][k];
            if (v[3] < 0) {
                EXPECT_FALSE(rec.markers[k].valid(f)) << what << " frame " << f;
                continue;
            }
            ASSERT_TRUE(rec.markers[k].valid(f)) << what << " frame " << f;
            const Vec3 p = rec.markers[k].position(f);
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], v[size_t(a)] / 1000.0, tol) << what << " frame " << f;  // mm in the file
        }
    }
}

} // namespace

TEST(C3d, EveryProcessorAndDataTypeRoundTrips)
{
    for (int proc : {84, 85, 86})
        for (bool floats : {true, false}) {
            C3dSpec s = circles(300, proc, floats);
            s.first = 705;  // real files start anywhere
            const std::string what = "processor " + std::to_string(proc) + (floats ? " float" : " int16");
            const Recording rec = readSpec(s, "rt.c3d");
            EXPECT_EQ(rec.format, "c3d");
            EXPECT_DOUBLE_EQ(rec.frameRate, 120);
            EXPECT_EQ(rec.frames.front(), 705) << what;
            EXPECT_EQ(rec.frames.back(), 705 + 299) << what;
            EXPECT_EQ(rec.header.at("Length Units"), "mm");
            EXPECT_TRUE(rec.warnings.empty()) << what << ": " << rec.warnings.front();
            // int16 at scale 0.1 mm: within half a step.
            expectSame(s, rec, floats ? 1e-6 : 0.051e-3, what);
        }
}

TEST(C3d, FloatDataIsNotScaledAndAnalogSamplesAreSkipped)
{
    C3dSpec s = circles(120, 84, true);
    s.scale = 0.25f;  // written negative: float data, the values as they are
    s.analogChannels = 6, s.analogSamples = 10;  // 60 analog values between each frame's points
    expectSame(s, readSpec(s, "analog.c3d"), 1e-6, "float with analog");
    C3dSpec i = circles(120, 85, false);
    i.analogChannels = 3, i.analogSamples = 4;
    expectSame(i, readSpec(i, "analog-int.c3d"), 0.051e-3, "DEC int16 with analog");
}

TEST(C3d, SeventyThousandFramesAreReadFromTrialAndFloatFrames)
{
    C3dSpec s = circles(70000, 84, true);
    s.first = 3;
    const Recording rec = readSpec(s, "long.c3d");
    ASSERT_EQ(rec.frameCount(), 70000u);
    EXPECT_EQ(rec.frames.front(), 3);
    EXPECT_EQ(rec.frames.back(), 70002);
    expectSame(s, rec, 1e-6, "70,000 frames");
}

TEST(C3d, ATakeThatWouldNotFitInMemoryIsRefusedWithWhatItNeeds)
{
    // 3000 frames x 3 markers need ~0.3 MB: refused within 0.1 MB, one line naming the file; read within 1 MB.
    const std::string path = tempPath("big.c3d");
    nss::test::saveC3d(path, circles(3000, 84, true));
    C3dReadOptions small;
    small.memoryBudget = 100 << 10;
    try {
        readC3d(path, small);
        ADD_FAILURE() << "a take needing more than the budget was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.message().rfind(path + ":", 0), 0u) << e.message();
        EXPECT_NE(e.message().find("needs about"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("3000 frames"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("3 markers"), std::string::npos) << e.message();
        EXPECT_EQ(e.message().find('\n'), std::string::npos);
    }
    small.memoryBudget = 1 << 20;
    EXPECT_EQ(readC3d(path, small).frameCount(), 3000u);
    std::filesystem::remove(path);
}

TEST(C3d, AFileCutShortIsReadToItsEndWithAWarning)
{
    C3dSpec s = circles(500, 84, true);
    s.framesWritten = 321;
    const Recording rec = readSpec(s, "short.c3d");
    EXPECT_EQ(rec.frameCount(), 321u);
    ASSERT_EQ(rec.warnings.size(), 1u);
    EXPECT_NE(rec.warnings[0].find("the file is cut short: its header promises 500 frames, the file holds 321; frames 322-500 are missing"),
              std::string::npos)
        << rec.warnings[0];
    expectSame(s, rec, 1e-6, "cut short");
}

TEST(C3d, ADataStartThatDisagreesTrustsTheHeaderAndSaysSo)
{
    C3dSpec s = circles(50, 85, true);
    s.dataStartParameter = 0;  // as in a real DEC file
    const Recording rec = readSpec(s, "datastart.c3d");
    ASSERT_EQ(rec.warnings.size(), 1u);
    EXPECT_NE(rec.warnings[0].find("POINT:DATA_START says block 0, the header block"), std::string::npos) << rec.warnings[0];
    expectSame(s, rec, 1e-6, "DATA_START");
}

TEST(C3d, TheRotationGroupGivesRigidBodies)
{
    C3dSpec s = circles(60, 86, true);
    s.rotationLabels = {"pelvis_4X4", "hand_4X4"};
    for (size_t f = 0; f < 60; ++f) {
        std::vector<std::array<float, 17>> row;
        for (size_t k = 0; k < 2; ++k) {
            const Mat3 R = expSO3(Vec3(0.01 * double(f), 0.3 * double(k), 0.2));
            std::array<float, 17> m{};
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) m[size_t(4 * c + r)] = float(R(r, c));
            m[12] = float(100 + f), m[13] = float(200 * k), m[14] = 900, m[15] = 1;  // translation, mm
            m[16] = k == 1 && f == 5 ? -1.0f : 0.5f;
            row.push_back(m);
        }
        s.rotations.push_back(row);
    }
    const Recording rec = readSpec(s, "rotation.c3d");
    ASSERT_EQ(rec.bodies.size(), 2u);
    EXPECT_EQ(rec.bodies[1].name, "hand_4X4");
    EXPECT_FALSE(rec.bodies[1].valid(5));
    const Pose p = rec.bodies[1].pose(17);
    EXPECT_NEAR(p.t.x(), 0.117, 1e-6);
    EXPECT_NEAR(p.t.y(), 0.2, 1e-6);
    EXPECT_LT(rotationAngle(p.R, expSO3(Vec3(0.17, 0.3, 0.2))), 1e-6);
    expectSame(s, rec, 1e-6, "with rotations");
}

TEST(C3d, ReadTakeTellsTheFormatsApartAndTurnsZUpToYUp)
{
    const std::string path = tempPath("take.c3d");
    nss::test::saveC3d(path, circles(30, 84, true));
    EXPECT_TRUE(looksLikeC3d(path));
    TakeReadOptions o;
    o.zUpToYUp = true;
    const Recording rec = readTake(path, o);
    EXPECT_EQ(rec.format, "c3d");
    // (x, y, z) Z-up -> (x, z, -y) Y-up: the third marker stands 540 mm up.
    EXPECT_NEAR(rec.markers[2].position(0).y(), 0.540, 1e-6);
    std::filesystem::remove(path);
}

TEST(C3d, MalformedFilesAreRefusedNamingTheByteOrParameter)
{
    auto refused = [](std::vector<uint8_t> bytes, const std::string& expect) {
        const std::string path = tempPath("bad.c3d");
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        try {
            readC3d(path);
            ADD_FAILURE() << "read: " << expect;
        } catch (const InputError& e) {
            EXPECT_NE(e.message().find(expect), std::string::npos) << e.message();
            EXPECT_EQ(e.message().find('\n'), std::string::npos);
        }
        std::filesystem::remove(path);
    };
    const auto good = nss::test::writeC3d(circles(20, 84, true));
    refused(std::vector<uint8_t>(good.begin(), good.begin() + 100), "shorter than its 512-byte header");
    auto key = good;
    key[1] = 0x51;
    refused(key, "byte 1: not a C3D file");
    auto proc = good;
    proc[512 + 3] = 90;
    refused(proc, "byte 515: unknown processor type 90");
    auto cut = good;
    cut.resize(512 + 40);  // inside the parameter records
    refused(cut, "the file ends inside a value");
    auto type = good;
    // The first parameter record after the POINT group: its type byte made 3.
    const size_t first = 512 + 4 + 2 + 5 + 2 + 1;  // group POINT: len, id, name, offset, description length
    const size_t typeAt = first + 2 + 4 + 2;         // USED: len, id, name, offset
    type[typeAt] = 3;
    refused(type, "parameter USED has type 3");
}

TEST(C3d, ThreeHundredLabelsFromLabelsAndLabels2AndUnitsInMetres)
{
    C3dSpec s;
    s.units = "m";
    for (int k = 0; k < 300; ++k) s.labels.push_back("M" + std::to_string(k));
    for (int f = 0; f < 4; ++f) {
        std::vector<std::array<float, 4>> row;
        for (int k = 0; k < 300; ++k) row.push_back({0.001f * float(k), 1.5f, float(f), 1});
        s.data.push_back(row);
    }
    const Recording rec = readSpec(s, "labels2.c3d");
    ASSERT_EQ(rec.markers.size(), 300u);
    EXPECT_EQ(rec.markers[254].name, "M254");
    EXPECT_EQ(rec.markers[255].name, "M255");  // from LABELS2
    EXPECT_EQ(rec.markers[299].name, "M299");
    EXPECT_NEAR(rec.markers[299].position(3).x(), 0.299, 1e-6);  // metres as they are
    EXPECT_NEAR(rec.markers[7].position(2).z(), 2.0, 1e-6);
}
