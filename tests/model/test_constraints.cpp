// Constraint inference: the paper's skill figure, from the true nullspaces and from fits of the
// bundled takes, with the bundled object library.
#include "nss/constraints.h"
#include "nss/synth.h"

#include <gtest/gtest.h>

using namespace nss;

namespace {

const ObjectLibrary& objects()
{
    static const ObjectLibrary lib = readObjectLibrary(std::string(NSS_DEMOS) + "/../objects/objects.json");
    return lib;
}

struct Expect
{
    const char* type;
    const char* constrained;  // body/geometry
    const char* fixed;
};

std::string refName(const GeometryRef& g) { return g.body + "/" + g.name; }

InferredConstraints inferTruth(const std::string& skill, const std::string& fixed, const std::string& constrained,
                               const Pose& constrainedOffset = {})
{
    InferenceContext ctx{fixed, constrained, Pose{}, constrainedOffset, &objects()};
    return inferConstraints(*skillTruth(skill), ctx);
}

void expectHas(const InferredConstraints& got, const Expect& e)
{
    for (const auto& c : got.constraints)
        if (constraintTypeName(c.type) == std::string(e.type) && refName(c.constrained) == e.constrained && refName(c.fixed) == e.fixed)
            return;
    std::string all;
    for (const auto& c : got.constraints)
        all += std::string(constraintTypeName(c.type)) + "(" + refName(c.constrained) + ", " + refName(c.fixed) + ") ";
    ADD_FAILURE() << "missing " << e.type << "(" << e.constrained << ", " << e.fixed << "); got " << all;
}

const Constraint* find(const InferredConstraints& got, ConstraintType t, const std::string& fixed)
{
    for (const auto& c : got.constraints)
        if (c.type == t && refName(c.fixed) == fixed) return &c;
    return nullptr;
}

constexpr double kDeg = M_PI / 180;

} // namespace

TEST(Constraints, GraspIsConcentricWithAHeightRange)
{
    auto got = inferTruth("grasp", "Cup", "Hand");
    expectHas(got, {"Concentric", "Hand/grasp_axis", "Cup/axis"});
    const Constraint* d = find(got, ConstraintType::Distance, "Cup/bottom");
    ASSERT_NE(d, nullptr);
    EXPECT_NEAR(d->min, 0.02, 1e-9);  // the grasp height from the cup's bottom: H/2 -+ 3 cm
    EXPECT_NEAR(d->max, 0.08, 1e-9);
}

TEST(Constraints, PlaceMatesTheBottleBottomWithTheTable)
{
    expectHas(inferTruth("place", "Table", "Bottle"), {"Coincident", "Bottle/bottom", "Table/top"});
}

TEST(Constraints, MoveKeepsTheCupParallelToTheTable)
{
    expectHas(inferTruth("move", "Table", "Cup"), {"Parallel", "Cup/bottom", "Table/top"});
}

TEST(Constraints, PullRunsThePinchPointAlongTheTableLine)
{
    const Vec3 pinch(0.03, 0, 0.08);  // the Hand's pinch point: the truth is expressed in its frame
    auto got = inferTruth("pull", "Table", "Hand", Pose{Mat3::Identity(), pinch});
    expectHas(got, {"Coincident", "Hand/pinch_point", "Table/pull_line"});
    expectHas(got, {"Parallel", "Hand/palm", "Table/top"});
    for (const auto& c : got.constraints)
        if (c.about == "spin") {
            EXPECT_NEAR(c.max - c.min, 50 * kDeg, 1e-9);
        }
}

TEST(Constraints, MixRunsTheSpoonTipOnTheCircleWithTheSpoonUpright)
{
    auto got = inferTruth("mix", "Cup", "Spoon", Pose{Mat3::Identity(), Vec3(0, -0.13, 0)});
    expectHas(got, {"Coincident", "Spoon/tip", "Cup/stir_circle"});
    expectHas(got, {"Parallel", "Spoon/axis", "Cup/axis"});
}

TEST(Constraints, PourHoldsTheLipAtThePourPointAndBoundsTheTilt)
{
    auto got = inferTruth("pour", "Cup", "Bottle");
    expectHas(got, {"Coincident", "Bottle/lip", "Cup/pour_point"});
    const Constraint* tilt = find(got, ConstraintType::Angle, "Cup/axis");
    ASSERT_NE(tilt, nullptr);
    EXPECT_NEAR(tilt->min, 40 * kDeg, 1e-6);
    EXPECT_NEAR(tilt->max, 130 * kDeg, 1e-6);
}

TEST(Constraints, WithoutObjectsEverythingIsDerivedAndSaidSo)
{
    InferenceContext ctx{"Cup", "Hand", {}, {}, nullptr};
    auto got = inferConstraints(*skillTruth("grasp"), ctx);
    ASSERT_FALSE(got.constraints.empty());
    for (const auto& c : got.constraints) {
        EXPECT_TRUE(c.fixed.derived);
        EXPECT_TRUE(c.constrained.derived);
    }
    EXPECT_FALSE(got.notes.empty());
    // The derived axis is the fitted one.
    const Constraint& concentric = got.constraints.front();
    EXPECT_LT((concentric.fixed.geometry.direction.cross(Vec3::UnitY())).norm(), 1e-9);
}

TEST(Constraints, EveryModelMapsToConstraints)
{
    Rng rng(1);
    std::normal_distribution<double> g;
    std::vector<Pose> data;
    for (int i = 0; i < 200; ++i)
        data.push_back({expSO3(Vec3(0.5 * g(rng), 0.3 * g(rng), 0.4 * g(rng))), Vec3(0.1 * g(rng), 0.05 * g(rng), 0.08 * g(rng))});
    for (const auto& name : candidateModelNames()) {
        auto m = makeModel(name);
        m->fit(data, true);
        m->setBoundsFrom(data);
        InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
        auto got = inferConstraints(*m, ctx);
        if (name != "r3×so3") {  // SE(3): nothing is constrained
            EXPECT_FALSE(got.constraints.empty()) << name;
        }
        for (const auto& c : got.constraints) EXPECT_TRUE(toJson(c).contains("type")) << name;
    }
}
