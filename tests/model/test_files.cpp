// Object libraries and skill files: valid ones load, malformed ones give one clear line naming the file.
#include "nullspace_studio/error.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/io/skill_file.h"

#include <gtest/gtest.h>

using namespace nss;

namespace {
std::string data(const std::string& n) { return std::string(NSS_TEST_DATA) + "/" + n; }

template <class F>
void expectError(F load, const std::string& file, long line, const std::string& what)
{
    try {
        load(data(file));
        FAIL() << file << " was accepted";
    } catch (const InputError& e) {
        std::string prefix = data(file) + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
        EXPECT_EQ(e.message().rfind(prefix, 0), 0u) << e.message();
        EXPECT_NE(e.message().find(what), std::string::npos) << e.message();
    }
}
} // namespace

TEST(ObjectLibrary, ReadsTheInterfaceExample)
{
    ObjectLibrary lib = readObjectLibrary(data("objects/cup.json"));
    const ObjectDef* cup = lib.objectForBody("Cup");
    ASSERT_NE(cup, nullptr);
    EXPECT_EQ(cup->geometries.size(), 5u);
    const Geometry* wall = cup->geometry("wall");
    ASSERT_NE(wall, nullptr);
    EXPECT_DOUBLE_EQ(wall->radius, 0.04);
    // A geometry's frame has its z along the geometry's direction.
    Pose f = cup->geometry("axis")->frame();
    EXPECT_LT((f.R * Vec3::UnitZ() - Vec3::UnitY()).norm(), 1e-12);
    EXPECT_LT((cup->geometry("lip")->frame().t - Vec3(0, 0.11, 0)).norm(), 1e-12);
}

TEST(ObjectLibrary, MalformedFiles)
{
    // Values that parse but are wrong are reported at the line of the value (or of the object that
    // lacks it), not just the file.
    expectError(readObjectLibrary, "objects/missing_direction.json", 2, "direction");
    expectError(readObjectLibrary, "objects/unknown_type.json", 2, "torus");
    expectError(readObjectLibrary, "objects/negative_radius.json", 9, "must not be negative");
    expectError(readObjectLibrary, "objects/bad_mesh_units.json", 7, "furlongs");
    expectError(readObjectLibrary, "objects/syntax_error.json", 3, "invalid JSON");
    // A number no double holds (found by fuzzing: it escaped as an unexpected exception).
    expectError(readObjectLibrary, "objects/number_overflow.json", 2, "number overflow");
}

TEST(SkillFile, MalformedFiles)
{
    expectError(readSkillFile, "skills/future_version.json", 1, "unsupported skill version 7");
    expectError(readSkillFile, "skills/zero_axis.json", 2, "axis");
    expectError(readSkillFile, "skills/unknown_model.json", 2, "torus");
    expectError(readSkillFile, "skills/reversed_range.json", 105, "min <= max");
    expectError(readSkillFile, "skills/syntax_error.json", 3, "invalid JSON");
    expectError(readSkillFile, "skills/format_object.json", 0, "malformed skill");  // found by fuzzing
    expectError(readSkillFile, "skills/non_numeric.json", 2, "point");
    expectError(readSkillFile, "skills/does_not_exist.json", 0, "cannot open");
}
