// Mutated takes and skill files: every mutation either reads or fails with one InputError line naming
// the file; never a crash, never an exception of another kind, never NaN in what was read.
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/skill_file.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

using namespace nss;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Byte flips, deletions, insertions of CSV-significant characters, truncations and duplicated lines.
std::string mutate(std::string s, std::mt19937_64& rng)
{
    static const std::string alphabet = ",\r\n\"-.eE+0123456789 naNIfx\xff";
    std::uniform_int_distribution<int> kind(0, 4), count(1, 4);
    for (int n = count(rng); n > 0 && !s.empty(); --n) {
        std::uniform_int_distribution<size_t> at(0, s.size() - 1);
        size_t i = at(rng);
        switch (kind(rng)) {
        case 0: s[i] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(i, 1 + rng() % 8); break;
        case 2: s.insert(i, 1, alphabet[rng() % alphabet.size()]); break;
        case 3: s.resize(i); break;
        default: {
            size_t a = s.rfind('\n', i), b = s.find('\n', i);
            if (a != std::string::npos && b != std::string::npos) s.insert(b + 1, s.substr(a + 1, b - a));
        }
        }
    }
    return s;
}

template <class Read>
void fuzz(const std::string& fixture, Read read, int rounds)
{
    const std::string original = slurp(fixture);
    ASSERT_FALSE(original.empty());
    const std::string path = (fs::temp_directory_path() / ("nss_fuzz_" + std::to_string(::getpid()) + fs::path(fixture).extension().string())).string();
    std::mt19937_64 rng(12345);
    int accepted = 0, rejected = 0;
    for (int r = 0; r < rounds; ++r) {
        std::ofstream(path, std::ios::binary) << mutate(original, rng);
        try {
            read(path);
            ++accepted;
        } catch (const InputError& e) {
            ++rejected;
            ASSERT_EQ(e.message().rfind(path, 0), 0u) << e.message();
            ASSERT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        }
    }
    fs::remove(path);
    EXPECT_GT(rejected, 0);
    ::testing::Test::RecordProperty("accepted", accepted);
}

} // namespace

TEST(Malformed, MotiveTakesNeverCrashNorInventValues)
{
    for (const char* f : {"motive121_layout.csv", "motive123_resaved.csv", "euler_xyz_mm.csv"})
        fuzz(std::string(NSS_TEST_DATA) + "/motive/" + f,
             [](const std::string& p) {
                 Recording r = readMotiveCsv(p);
                 for (const auto& b : r.bodies)
                     for (size_t i = 0; i < r.frameCount(); ++i)
                         if (b.valid(i)) {
                             for (int k = 0; k < 7; ++k) ASSERT_TRUE(std::isfinite(b.data[7 * i + k]));
                             ASSERT_NEAR(b.pose(i).quat().norm(), 1.0, 1e-9);
                         }
             },
             700);
}

TEST(Malformed, SkillFilesNeverCrash)
{
    // A skill written by the fit command, mutated.
    const std::string skill = (fs::temp_directory_path() / ("nss_fuzz_skill_" + std::to_string(::getpid()) + ".json")).string();
    std::ofstream(skill) << R"({"format": "nullspace-studio.skill", "version": 1, "fixed": "Cup", "constrained": "Hand",
 "nullspace": {"model": "cylindrical", "dof": 2, "parameters": {"point": [0, 0, 0], "axis": [0, 1, 0],
   "reference_rotation": [0, 0, 0, 1], "reference_position": [0.065, 0, 0]},
   "coordinates": [{"name": "theta", "min": -1.7, "max": 1.7}, {"name": "h", "min": -0.03, "max": 0.03}]},
 "constraints": [], "fit": {}})";
    fuzz(skill, [](const std::string& p) { readSkillFile(p); }, 700);
    fs::remove(skill);
}
