// Constraint inference: the paper's skill figure, from the true nullspaces and from fits of the
// bundled takes, with the bundled object library.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/synth/synth.h"

#include "nullspace_studio/error.h"

#include <gtest/gtest.h>

#include <tuple>
#include <set>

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

// Each model fitted to a cloud of poses (which gives it valid parameters) with the cloud's extent as bounds.
std::unique_ptr<NullspaceModel> fittedToCloud(const std::string& name, uint64_t seed)
{
    Rng rng(seed);
    std::normal_distribution<double> g;
    std::vector<Pose> data;
    for (int i = 0; i < 200; ++i)
        data.push_back({expSO3(Vec3(0.5 * g(rng), 0.3 * g(rng), 0.4 * g(rng))), Vec3(0.1 * g(rng), 0.05 * g(rng), 0.08 * g(rng))});
    auto m = makeModel(name);
    m->fit(data, true);
    m->setBoundsFrom(data);
    return m;
}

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
    for (const auto& name : candidateModelNames()) {
        auto m = fittedToCloud(name, 1);
        InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
        auto got = inferConstraints(*m, ctx);
        if (name != "r3×so3") {  // SE(3): nothing is constrained
            EXPECT_FALSE(got.constraints.empty()) << name;
        }
        for (const auto& c : got.constraints) EXPECT_TRUE(toJson(c).contains("type")) << name;
    }
}

namespace {

// Largest offset of poses drawn from `from` from the set `to` (bounds included).
double worstGap(const NullspaceModel& from, const NullspaceModel& to)
{
    Rng rng(17);
    double worst = 0;
    for (int i = 0; i < 1000; ++i) {
        PoseResidual r = to.residual(from.sample(rng), true);
        worst = std::max(worst, r.translation + 0.1 * r.rotation);
    }
    return worst;
}

void expectRoundTrip(const NullspaceModel& m, const InferenceContext& ctx, double tol, const std::string& what)
{
    auto inferred = inferConstraints(m, ctx);
    // Through JSON too: the constraints in a skill file are all the way back needs.
    std::vector<Constraint> back;
    for (const auto& c : inferred.constraints) back.push_back(constraintFromJson(toJson(c)));
    auto rebuilt = nullspaceFromConstraints(back, ctx);
    EXPECT_EQ(rebuilt->name(), m.name()) << what;
    EXPECT_LT(worstGap(*rebuilt, m), tol) << what << ": poses of the rebuilt set outside the original";
    EXPECT_LT(worstGap(m, *rebuilt), tol) << what << ": poses of the original outside the rebuilt set";
}

} // namespace

TEST(Constraints, TheSixSkillsRoundTripExactly)
{
    struct Skill
    {
        const char *name, *fixed, *constrained;
        Vec3 point;
    };
    for (const Skill& s : {Skill{"grasp", "Cup", "Hand", Vec3::Zero()}, Skill{"place", "Table", "Bottle", Vec3::Zero()},
                           Skill{"move", "Table", "Cup", Vec3::Zero()}, Skill{"pull", "Table", "Hand", Vec3(0.03, 0, 0.08)},
                           Skill{"mix", "Cup", "Spoon", Vec3(0, -0.13, 0)}, Skill{"pour", "Cup", "Bottle", Vec3::Zero()}}) {
        auto truth = skillTruth(s.name);
        const Pose offset{Mat3::Identity(), s.point};
        expectRoundTrip(*truth, {s.fixed, s.constrained, {}, offset, nullptr}, 1e-7, std::string(s.name) + " (derived)");
        expectRoundTrip(*truth, {s.fixed, s.constrained, {}, offset, &objects()}, 1e-7, std::string(s.name) + " (objects)");
    }
}

TEST(Constraints, EveryRebuildableModelRoundTripsAndTheRestSaySo)
{
    Rng rng(2);
    std::normal_distribution<double> g;
    std::vector<Pose> data;
    for (int i = 0; i < 200; ++i)
        data.push_back({expSO3(Vec3(0.5 * g(rng), 0.3 * g(rng), 0.4 * g(rng))), Vec3(0.1 * g(rng), 0.05 * g(rng), 0.08 * g(rng))});
    const std::set<std::string> rebuildable = {"point×fixed", "point×oneparallel", "line×fixed", "line×oneparallel",
                                               "cylinder×fixed", "cylinder×oneparallel",
                                               "plane×fixed", "plane×oneparallel", "circle×fixed", "circle×oneparallel",
                                               "r3×fixed", "r3×oneparallel", "cylindrical", "revolute", "helical",
                                               "revolute-on-line", "revolute-on-circle"};
    const InferenceContext ctx{"Cup", "Hand", {}, {}, nullptr};
    for (const auto& name : candidateModelNames()) {
        auto m = makeModel(name);
        m->fit(data, true);
        m->setBoundsFrom(data);
        if (rebuildable.count(name)) {
            expectRoundTrip(*m, ctx, 1e-7, name);
        } else if (name.find("×so3") != std::string::npos || name.find("×oneangle") != std::string::npos ||
                   name.find("sphere×") == 0 || name == "spherical") {
            // Bounds of a free rotation, a cone or of the place on a sphere are not constraints: the way
            // back frees them, a superset that holds every pose of the fitted model.
            auto rebuilt = nullspaceFromConstraints(inferConstraints(*m, ctx).constraints, ctx);
            EXPECT_EQ(rebuilt->name(), name);
            EXPECT_LT(worstGap(*m, *rebuilt), 1e-7) << name;
        } else {
            ADD_FAILURE() << name << " has no way back from its constraints";
        }
    }
}

TEST(Constraints, EditingTheHeightRangeMovesTheGraspsByExactlyTheEdit)
{
    const InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
    auto got = inferConstraints(*skillTruth("grasp"), ctx);
    for (auto& c : got.constraints)
        if (c.type == ConstraintType::Distance && c.fixed.geometry.type == "plane") {  // grasp 1 cm higher up the cup: [2, 8] cm -> [3, 9] cm
            c.min += 0.01;
            c.max += 0.01;
        }
    auto edited = nullspaceFromConstraints(got.constraints, ctx);
    auto original = skillTruth("grasp");
    Rng rng(5);
    for (int i = 0; i < 500; ++i) {
        Pose p = original->sample(rng);
        p.t.y() += 0.01;  // the cup axis is y
        PoseResidual r = edited->residual(p, true);
        EXPECT_LT(r.translation, 1e-9);
        EXPECT_LT(r.rotation, 1e-9);
    }
    EXPECT_GT(worstGap(*original, *edited), 0.005);  // and it did move
}

namespace {

// How far the hand's palm plane stands off the cup's axis, per sampled grasp.
double palmToAxis(const Pose& handInCup, const ObjectLibrary& lib)
{
    const Geometry& palm = *lib.objectForBody("Hand")->geometry("palm");
    const Vec3 p = handInCup * palm.point, n = handInCup.R * palm.direction;
    // The cup's axis is its y axis through the origin: the plane's distance to it (the plane runs along it).
    return std::abs(Vec3(p.x(), 0, p.z()).dot(Vec3(n.x(), 0, n.z()).normalized()));
}

} // namespace

TEST(Constraints, TheGraspStandsOffTheCupWallSoAWiderCupMovesTheHandOut)
{
    const InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
    auto got = inferConstraints(*skillTruth("grasp"), ctx);
    const Constraint* standOff = nullptr;
    for (const auto& c : got.constraints)
        if (c.type == ConstraintType::Distance && c.fixed.name == "wall") standOff = &c;
    ASSERT_NE(standOff, nullptr) << "the grasp names the palm's stand-off from the cup's wall";
    EXPECT_EQ(standOff->constrained.name, "palm");
    EXPECT_NEAR(standOff->min, 0.025, 1e-6);  // 6.5 cm from palm to grasp axis, 4 cm wall radius
    Rng rng(3);
    auto original = nullspaceFromConstraints(got.constraints, ctx);
    for (int i = 0; i < 50; ++i) EXPECT_NEAR(palmToAxis(original->sample(rng), objects()), 0.065, 1e-9);
    // Editing the stand-off by 5 mm moves every grasp out by exactly 5 mm.
    auto edited = got.constraints;
    for (auto& c : edited)
        if (&c - edited.data() == standOff - got.constraints.data()) c.min = c.max = c.min + 0.005;
    auto out = nullspaceFromConstraints(edited, ctx);
    for (int i = 0; i < 50; ++i) EXPECT_NEAR(palmToAxis(out->sample(rng), objects()), 0.070, 1e-9);
    // Retargeted to a wider cup (4 -> 5 cm radius) on another body: the hand opens by the difference.
    ObjectLibrary wider = objects();
    ObjectDef cup = *wider.objectForBody("Cup");
    cup.name = "wide_cup";
    cup.body = "WideCup";
    for (auto& g : cup.geometries)
        if (g.name == "wall") g.radius = 0.05;
    wider.objects.push_back(cup);
    auto retargeted = got.constraints;
    rebindConstraints(retargeted, wider, "Cup", "WideCup", "Hand", "Hand");
    const InferenceContext wctx{"WideCup", "Hand", {}, {}, &wider};
    auto wide = nullspaceFromConstraints(retargeted, wctx);
    for (int i = 0; i < 50; ++i) {
        const Pose p = wide->sample(rng);
        EXPECT_NEAR(palmToAxis(p, wider), 0.075, 1e-9);
        for (const auto& c : retargeted) EXPECT_LT(violation(c, p, wctx), 1e-9) << describe(c);
    }
}

TEST(Constraints, AStandOffIntoTheCupOrMetresAwayIsRefusedNamingIt)
{
    // A stand-off of -5 m would put the palm on the far side of the axis and build a cylinder of 4.96 m; one
    // of 5 m a grasp from across the room. Both are refused, naming the constraint; a few millimetres into the
    // wall (tracking noise) and the fitted 25 mm are not.
    const InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
    const auto got = inferConstraints(*skillTruth("grasp"), ctx);
    size_t standOff = got.constraints.size();
    for (size_t i = 0; i < got.constraints.size(); ++i)
        if (got.constraints[i].type == ConstraintType::Distance && got.constraints[i].fixed.name == "wall") standOff = i;
    ASSERT_LT(standOff, got.constraints.size());
    for (const auto& [value, accepted, says] : std::vector<std::tuple<double, bool, std::string>>{
             {-5.0, false, "inside Cup/wall"}, {-0.02, false, "inside Cup/wall"}, {5.0, false, "a metre or more away from Cup/wall"},
             {-0.003, true, ""}, {0.025, true, ""}, {0.3, true, ""}}) {
        auto edited = got.constraints;
        edited[standOff].min = edited[standOff].max = value;
        try {
            nullspaceFromConstraints(edited, ctx);
            EXPECT_TRUE(accepted) << value << " m was accepted";
        } catch (const JobError& e) {
            EXPECT_FALSE(accepted) << value << " m: " << e.what();
            EXPECT_NE(std::string(e.what()).find("contradictory constraints: Distance(Hand/palm, Cup/wall)"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    }
}

TEST(Constraints, AntiAlignedObjectGeometriesKeepTheirSense)
{
    // The same objects with every direction of the cup and the table reversed (a CAD file may say either).
    ObjectLibrary flipped = objects();
    for (auto& o : flipped.objects)
        if (o.body == "Cup" || o.body == "Table")
            for (auto& g : o.geometries) g.direction = -g.direction;
    for (const char* skill : {"grasp", "move", "place", "mix"}) {
        const std::string fixed = std::string(skill) == "grasp" || std::string(skill) == "mix" ? "Cup" : "Table";
        const std::string constrained = std::string(skill) == "grasp" ? "Hand" : std::string(skill) == "mix" ? "Spoon" : std::string(skill) == "place" ? "Bottle" : "Cup";
        const Pose offset{Mat3::Identity(), std::string(skill) == "mix" ? Vec3(0, -0.13, 0) : Vec3::Zero()};
        const InferenceContext ctx{fixed, constrained, {}, offset, &flipped};
        auto inferred = inferConstraints(*skillTruth(skill), ctx);
        bool anyOpposite = false;
        for (const auto& c : inferred.constraints) anyOpposite = anyOpposite || c.opposite;
        EXPECT_EQ(anyOpposite, std::string(skill) != "move") << skill;  // move pairs two reversed geometries
        expectRoundTrip(*skillTruth(skill), ctx, 1e-7, std::string(skill) + " (anti-aligned)");
    }
}

TEST(Constraints, EveryInferredConstraintHoldsOnItsModel)
{
    for (const auto& name : candidateModelNames()) {
        auto m = fittedToCloud(name, 3);
        for (const ObjectLibrary* lib : {static_cast<const ObjectLibrary*>(nullptr), &objects()}) {
            const InferenceContext ctx{"Cup", "Hand", {}, {}, lib};
            auto inferred = inferConstraints(*m, ctx);
            Rng s(9);
            for (int i = 0; i < 200; ++i) {
                const Pose x = m->sample(s);
                for (const auto& c : inferred.constraints)
                    if (!lib || c.fixed.derived) {  // matched object geometry is only within the matching tolerance
                        ASSERT_LT(violation(c, x, ctx), 1e-6) << name << ": " << describe(c);
                    }
            }
        }
    }
}

TEST(Constraints, RedundantAndContradictoryConstraintsAreNamed)
{
    const InferenceContext ctx{"Table", "Bottle", {}, {}, &objects()};
    auto got = inferConstraints(*skillTruth("place"), ctx);
    // The bottle's bottom on the table a second time: redundant.
    got.constraints.push_back(got.constraints.front());
    std::vector<std::string> redundant;
    nullspaceFromConstraints(got.constraints, ctx, &redundant);
    ASSERT_EQ(redundant.size(), 1u);
    EXPECT_EQ(redundant[0], "Coincident(Bottle/bottom, Table/top)");
    // ... and also 5 cm above it: contradictory.
    Constraint above = got.constraints.front();
    above.fixed.name = "derived:5 cm above the top";
    above.fixed.geometry.point.y() += 0.05;
    got.constraints.push_back(above);
    try {
        nullspaceFromConstraints(got.constraints, ctx);
        FAIL() << "a contradiction was accepted";
    } catch (const JobError& e) {
        EXPECT_NE(std::string(e.what()).find("contradictory constraints: Coincident(Bottle/bottom, Table/derived:5 cm above the top)"),
                  std::string::npos) << e.what();
    }
}

// The paper's Table I: each geometric constraint and the transformation manifold it leaves, both ways.
TEST(Constraints, TableOneBothWays)
{
    const Json up = vectorJson(Vec3::UnitY()), x = vectorJson(Vec3::UnitX());
    const Json full = {{"name", "phi"}, {"min", -M_PI}, {"max", M_PI}};
    auto box = [](const char* n) { return Json{{"name", n}, {"min", -0.2}, {"max", 0.2}}; };
    auto so3 = Json{{"reference", quaternionJson(Mat3::Identity())}};
    auto so3c = Json::array({{{"name", "wx"}, {"min", -M_PI}, {"max", M_PI}}, {{"name", "wy"}, {"min", -M_PI}, {"max", M_PI}},
                             {{"name", "wz"}, {"min", -M_PI}, {"max", M_PI}}});
    auto cyl = Json{{"point", vectorJson(Vec3::Zero())}, {"axis", up}, {"radius", 0.05}, {"phi_zero", x}};
    auto plane = Json{{"point", vectorJson(Vec3(0, 0.1, 0))}, {"normal", up}, {"u_axis", x}};
    auto onePar = Json{{"fixed_vector", up}, {"constrained_vector", up}, {"reference", quaternionJson(Mat3::Identity())}};
    auto oneAng = Json{{"fixed_vector", up}, {"constrained_vector", up}, {"angle", 0.5}, {"reference", quaternionJson(rotAxis(Vec3::UnitX(), 0.5))}};
    auto coords = [](std::vector<Json> a, const Json& b) {
        Json j = Json::array();
        for (auto& c : a) j.push_back(c);
        for (auto& c : b) j.push_back(c);
        return j;
    };
    const Json spin = Json::array({{{"name", "spin"}, {"min", -M_PI}, {"max", M_PI}}});
    const Json cone = Json::array({{{"name", "cone"}, {"min", -M_PI}, {"max", M_PI}}, {{"name", "spin"}, {"min", -M_PI}, {"max", M_PI}}});
    struct Row
    {
        const char* table;  // Table I: fixed, constrained, constraint
        Json model;
        std::vector<std::string> types;
    };
    const Json r3 = Json::object();
    const std::vector<Row> rows = {
        {"Line-Point Distance", {{"model", "cylinder×so3"}, {"parameters", {{"translation", cyl}, {"rotation", so3}}}, {"coordinates", coords({full, box("h")}, so3c)}}, {"Distance"}},
        {"Line-Line Distance", {{"model", "cylinder×oneparallel"}, {"parameters", {{"translation", cyl}, {"rotation", onePar}}}, {"coordinates", coords({full, box("h")}, spin)}}, {"Distance", "Parallel"}},
        {"Line-Line Angle", {{"model", "r3×oneangle"}, {"parameters", {{"translation", r3}, {"rotation", oneAng}}}, {"coordinates", coords({box("x"), box("y"), box("z")}, cone)}}, {"Angle"}},
        {"Plane-Point Distance", {{"model", "plane×so3"}, {"parameters", {{"translation", plane}, {"rotation", so3}}}, {"coordinates", coords({box("u"), box("v")}, so3c)}}, {"Coincident"}},
        {"Plane-Line Distance", {{"model", "plane×oneangle"}, {"parameters", {{"translation", plane}, {"rotation", oneAng}}}, {"coordinates", coords({box("u"), box("v")}, cone)}}, {"Coincident", "Angle"}},
        {"Plane-Plane Distance", {{"model", "plane×oneparallel"}, {"parameters", {{"translation", plane}, {"rotation", onePar}}}, {"coordinates", coords({box("u"), box("v")}, spin)}}, {"Parallel", "Coincident"}},
    };
    const InferenceContext ctx{"Cup", "Hand", {}, {}, nullptr};
    for (const auto& row : rows) {
        auto m = modelFromJson(row.model);
        auto got = inferConstraints(*m, ctx);
        for (const auto& t : row.types) {
            bool found = false;
            for (const auto& c : got.constraints) found = found || constraintTypeName(c.type) == t;
            EXPECT_TRUE(found) << row.table << ": no " << t;
        }
        expectRoundTrip(*m, ctx, 1e-7, row.table);
    }
}

namespace {

// A screw: the lid turns down the jar's thread, 4 mm per turn, over one and a half turns.
std::unique_ptr<NullspaceModel> screwOnModel()
{
    Json j = {{"model", "helical"},
              {"parameters", {{"point", {0.0, 0.0, 0.0}}, {"axis", {0.0, 1.0, 0.0}}, {"reference_rotation", {0.0, 0.0, 0.0, 1.0}},
                              {"reference_position", {0.0, 0.08, 0.0}}, {"pitch_m_per_rad", -0.004 / (2 * M_PI)}}},
              {"coordinates", {{{"name", "theta"}, {"min", 0.0}, {"max", 3 * M_PI}}}}};
    return modelFromJson(j);
}

} // namespace

TEST(Constraints, AScrewIsAConcentricWithALeadAndItsEditsMoveTheThread)
{
    const InferenceContext ctx{"Cup", "Hand", {}, {}, nullptr};
    auto got = inferConstraints(*screwOnModel(), ctx);
    Constraint* screw = nullptr;
    for (auto& c : got.constraints)
        if (c.type == ConstraintType::Concentric) screw = &c;
    ASSERT_NE(screw, nullptr);
    EXPECT_NEAR(screw->lead, -0.004, 1e-12) << "metres along the fixed axis per turn about it";
    EXPECT_EQ(toJson(*screw).value("lead", 0.0), screw->lead);
    expectRoundTrip(*screwOnModel(), ctx, 1e-7, "screw");
    // A finer thread (2 mm per turn) over the same turn: the lid ends where it did, travelling half as far.
    std::vector<Constraint> finer = got.constraints;
    setScrewLead(finer, size_t(screw - got.constraints.data()), -0.002);
    auto edited = nullspaceFromConstraints(finer, ctx);
    EXPECT_EQ(edited->name(), "helical");
    auto extent = [](const NullspaceModel& m) {
        double lo = 1, hi = -1;
        Rng rng(4);
        for (int i = 0; i < 2000; ++i) {
            const double y = m.sample(rng).t.y();
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
        return std::make_pair(lo, hi);
    };
    const auto before = extent(*screwOnModel()), after = extent(*edited);
    EXPECT_NEAR(before.second - before.first, 0.006, 1e-5);  // 1.5 turns x 4 mm
    EXPECT_NEAR(after.second - after.first, 0.003, 1e-5);
    EXPECT_NEAR(after.first, before.first, 1e-5) << "the lid ends seated where it was (it advances down the axis)";
    // A lead that does not fit the height range and the turn is named, not silently re-fitted.
    std::vector<Constraint> clash = got.constraints;
    for (auto& c : clash)
        if (c.type == ConstraintType::Concentric) c.lead = -0.002;
    try {
        nullspaceFromConstraints(clash, ctx);
        ADD_FAILURE() << "a lead contradicting the height range was accepted";
    } catch (const JobError& e) {
        EXPECT_NE(std::string(e.what()).find("lead"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Distance("), std::string::npos) << e.what();
    }
}

TEST(Constraints, ATallerCupScalesTheGraspHeightRange)
{
    const InferenceContext ctx{"Cup", "Hand", {}, {}, &objects()};
    auto got = inferConstraints(*skillTruth("grasp"), ctx);
    const Constraint* height = nullptr;
    for (const auto& c : got.constraints)
        if (c.type == ConstraintType::Distance && c.fixed.geometry.type == "plane") height = &c;
    ASSERT_NE(height, nullptr);
    EXPECT_EQ(height->scalesWith, "wall") << "the range is a share of the cup's height";
    EXPECT_NEAR(height->scaleHeight, 0.1, 1e-9);
    EXPECT_EQ(constraintFromJson(toJson(*height)).scalesWith, "wall");
    const double lo = height->min, hi = height->max;
    // The same cup, half as tall again, on another body: the grasp band is half as tall again.
    ObjectLibrary taller = objects();
    ObjectDef cup = *taller.objectForBody("Cup");
    cup.name = "tall_cup";
    cup.body = "TallCup";
    for (auto& g : cup.geometries) {
        if (g.name == "wall") g.height = 0.15;
        if (g.type == "plane" || g.type == "point" || g.type == "circle") g.point *= 1.5;  // bottom, top, rim, pour point
    }
    taller.objects.push_back(cup);
    auto retargeted = got.constraints;
    const auto notes = rebindConstraints(retargeted, taller, "Cup", "TallCup", "Hand", "Hand");
    bool said = false;
    for (const auto& n : notes) said = said || n.find("height") != std::string::npos;
    EXPECT_TRUE(said) << "the re-binding says it scaled the range";
    for (const auto& c : retargeted)
        if (c.type == ConstraintType::Distance && c.fixed.geometry.type == "plane") {
            EXPECT_NEAR(c.min, 1.5 * lo, 1e-12);
            EXPECT_NEAR(c.max, 1.5 * hi, 1e-12);
            EXPECT_NEAR(c.scaleHeight, 0.15, 1e-12);
        }
    // A cup of the same height keeps the range as it was.
    auto same = got.constraints;
    ObjectLibrary wider = objects();
    ObjectDef wide = *wider.objectForBody("Cup");
    wide.body = "WideCup";
    wider.objects.push_back(wide);
    rebindConstraints(same, wider, "Cup", "WideCup", "Hand", "Hand");
    for (const auto& c : same) {
        if (c.type == ConstraintType::Distance && c.fixed.geometry.type == "plane") {
            EXPECT_EQ(c.min, lo);
        }
    }
}
