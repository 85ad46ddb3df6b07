// Fitting accuracy on synthetic demonstrations with known truth (2 mm / 1.5 deg per-demo scatter,
// 0.3 mm / 0.15 deg tracking noise, occlusion gaps, approach motions): each of the paper's six skills.
#include "nullspace_studio/fitting/model_selection.h"
#include "nullspace_studio/fitting/relative_poses.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/synth/synth.h"

#include <gtest/gtest.h>

using namespace nss;

namespace {

struct SkillCase
{
    std::string skill, model;
    int dof;
    friend void PrintTo(const SkillCase& c, std::ostream* os) { *os << c.skill; }
};

struct Fitted
{
    SynthTake take;
    RelativePoses all, used;
    Segmentation seg;
    Selection sel;
};

Fitted fitSkill(const std::string& skill, uint64_t seed = 1)
{
    Fitted f;
    SynthOptions o;
    o.seed = seed;
    f.take = synthesizeSkill(skill, o);
    Pose offset{Mat3::Identity(), f.take.constrainedPoint.value_or(Vec3::Zero())};
    f.all = relativePoses(f.take.recording, 0, f.take.fixedBody, f.take.constrainedBody, {}, {}, offset);
    SelectionOptions so;
    f.seg = detectSegments(f.all, f.take.recording.frameRate, so);
    std::vector<char> keep(f.all.size(), 0);
    for (size_t i = 0; i < f.all.size(); ++i)
        for (const auto& r : f.seg.ranges) keep[i] |= f.all.frame[i] >= r.first && f.all.frame[i] <= r.last;
    f.used = f.all.subset(keep);
    f.sel = selectModel(f.used.poses, so);
    return f;
}

Json params(const NullspaceModel& m) { return m.toJson()["parameters"]; }
Vec3 vec(const Json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }
double axisError(const Vec3& a, const Vec3& b) { return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))); }
double pointToLine(const Vec3& q, const Vec3& p, const Vec3& a) { return distanceToLine(q, p, a.normalized()); }
constexpr double kDeg = M_PI / 180;

// Share of poses drawn from `from` that lie within 5 mm / 3 deg of `to` (bounds included).
double coverage(const NullspaceModel& from, const NullspaceModel& to, uint64_t seed)
{
    Rng rng(seed);
    int ok = 0, n = 2000;
    for (int i = 0; i < n; ++i) {
        PoseResidual r = to.residual(from.sample(rng), true);
        ok += r.translation <= 0.005 && r.rotation <= 3 * kDeg;
    }
    return double(ok) / n;
}

class SixSkills : public ::testing::TestWithParam<SkillCase>
{
};

} // namespace

TEST_P(SixSkills, RightModelAndSetFromDetectedSegments)
{
    const SkillCase c = GetParam();
    Fitted f = fitSkill(c.skill);
    const CandidateFit* best = f.sel.best();
    ASSERT_NE(best, nullptr);
    EXPECT_EQ(best->model->name(), c.model);
    EXPECT_EQ(best->model->dof(), c.dof);
    // Detected segments lie inside the true ones (a few frames of approach end may be in the set).
    size_t inside = 0;
    for (size_t i = 0; i < f.used.size(); ++i)
        for (auto [a, b] : f.take.segments) inside += f.used.frame[i] >= a && f.used.frame[i] <= b;
    EXPECT_GE(double(inside) / double(f.used.size()), 0.9) << f.seg.mode;
    // 99% of poses from the fitted skill are valid; 95% of valid poses are in the fitted skill.
    EXPECT_GE(coverage(*best->model, *f.take.truth, 21), 0.99);
    EXPECT_GE(coverage(*f.take.truth, *best->model, 22), 0.95);
}

INSTANTIATE_TEST_SUITE_P(Paper, SixSkills,
                         ::testing::Values(SkillCase{"grasp", "cylindrical", 2}, SkillCase{"place", "plane×oneparallel", 3},
                                           SkillCase{"move", "r3×oneparallel", 4}, SkillCase{"pull", "line×oneparallel", 2},
                                           SkillCase{"mix", "circle×oneparallel", 2}, SkillCase{"pour", "revolute", 1}),
                         [](const auto& info) { return info.param.skill; });

TEST(FitAccuracy, GeometryWithinOneDegreeAndTwoMillimetres)
{
    {  // grasp: the cup axis, and the hand's distance from it
        auto p = params(*fitSkill("grasp").sel.best()->model);
        EXPECT_LT(axisError(vec(p["axis"]), Vec3::UnitY()), 1 * kDeg);
        EXPECT_LT(pointToLine(Vec3::Zero(), vec(p["point"]), vec(p["axis"])), 0.002);
        EXPECT_NEAR(pointToLine(vec(p["reference_position"]), vec(p["point"]), vec(p["axis"])), 0.065, 0.002);
    }
    {  // place: the table plane and the spin axis
        auto p = params(*fitSkill("place").sel.best()->model);
        Vec3 n = vec(p["translation"]["normal"]);
        EXPECT_LT(axisError(n, Vec3::UnitY()), 1 * kDeg);
        EXPECT_LT(std::abs((Vec3(0, 0.11, 0) - vec(p["translation"]["point"])).dot(n.normalized())), 0.002);
        EXPECT_LT(axisError(vec(p["rotation"]["fixed_vector"]), Vec3::UnitY()), 1 * kDeg);
    }
    {  // move: the upright axis
        auto p = params(*fitSkill("move").sel.best()->model);
        EXPECT_LT(axisError(vec(p["rotation"]["fixed_vector"]), Vec3::UnitY()), 1 * kDeg);
        EXPECT_LT(axisError(vec(p["rotation"]["constrained_vector"]), Vec3::UnitY()), 1 * kDeg);
    }
    {  // pull: the line on the table
        auto p = params(*fitSkill("pull").sel.best()->model);
        EXPECT_LT(axisError(vec(p["translation"]["direction"]), Vec3::UnitX()), 1 * kDeg);
        EXPECT_LT(pointToLine(Vec3(0, 0.05, 0.1), vec(p["translation"]["point"]), vec(p["translation"]["direction"])), 0.002);
        EXPECT_LT(axisError(vec(p["rotation"]["fixed_vector"]), Vec3::UnitY()), 1 * kDeg);
    }
    {  // mix: the circle the spoon tip follows
        auto p = params(*fitSkill("mix").sel.best()->model);
        EXPECT_LT(axisError(vec(p["translation"]["normal"]), Vec3::UnitY()), 1 * kDeg);
        EXPECT_LT((vec(p["translation"]["center"]) - Vec3(0, -0.02, 0)).norm(), 0.002);
        EXPECT_NEAR(p["translation"]["radius"].get<double>(), 0.025, 0.002);
    }
    {  // pour: the pivot axis through the bottle lip, found without any lip point given
        auto p = params(*fitSkill("pour").sel.best()->model);
        EXPECT_LT(axisError(vec(p["axis"]), Vec3::UnitZ()), 1 * kDeg);
        EXPECT_LT(pointToLine(Vec3(0.03, 0.14, 0), vec(p["point"]), vec(p["axis"])), 0.002);
    }
}

TEST(FitAccuracy, RobustToTenPercentApproachFramesInsideTheGivenFrames)
{
    for (const std::string skill : {"grasp", "pull", "pour"}) {
        SynthTake take = synthesizeSkill(skill, {});
        Pose offset{Mat3::Identity(), take.constrainedPoint.value_or(Vec3::Zero())};
        std::vector<FrameRange> segs, apps;
        for (auto [a, b] : take.segments) segs.push_back({0, a, b});
        for (auto [a, b] : take.approaches) apps.push_back({0, a, b});
        RelativePoses in = relativePoses(take.recording, 0, take.fixedBody, take.constrainedBody, segs, {}, offset);
        RelativePoses approach = relativePoses(take.recording, 0, take.fixedBody, take.constrainedBody, apps, {}, offset);
        std::vector<Pose> poses = in.poses;
        size_t want = in.size() / 9;  // 10% of the total
        for (size_t k = 0; k < want; ++k) poses.push_back(approach.poses[k * approach.size() / want]);
        Selection sel = selectModel(poses);
        ASSERT_NE(sel.best(), nullptr) << skill;
        EXPECT_EQ(sel.best()->model->name(), skillTruth(skill)->name()) << skill;
        EXPECT_GE(coverage(*sel.best()->model, *take.truth, 5), 0.99) << skill;
    }
}

TEST(FitAccuracy, CoupledGraspFacesTheCupWhereTheProductDoesNot)
{
    Fitted f = fitSkill("grasp");
    const CandidateFit* coupled = f.sel.best();
    ASSERT_EQ(coupled->model->name(), "cylindrical");
    const CandidateFit* product = nullptr;
    for (const auto& c : f.sel.candidates)
        if (c.model->name() == "cylinder×oneparallel") product = &c;
    ASSERT_NE(product, nullptr);
    auto independent = product->model->clone();
    std::vector<Pose> in;
    for (size_t i = 0; i < f.used.size(); ++i)
        if (f.sel.inliers[i]) in.push_back(f.used.poses[i]);
    independent->setBoundsFrom(in);
    double validCoupled = coverage(*coupled->model, *f.take.truth, 1);
    double validProduct = coverage(*independent, *f.take.truth, 1);
    RecordProperty("valid_coupled", std::to_string(validCoupled));
    RecordProperty("valid_product", std::to_string(validProduct));
    std::printf("grasp poses facing the cup: coupled %.1f%%, cylinder x spin product %.1f%%\n", 100 * validCoupled,
                100 * validProduct);
    EXPECT_GE(validCoupled, 0.99);
    EXPECT_LT(validProduct, 0.5);
}

TEST(TeaMaking, StepsInThePapersOrderAndEachFitsItsSkill)
{
    SynthSequence seq = synthesizeTeaMaking({});
    std::vector<std::string> order;
    for (const auto& s : seq.steps) order.push_back(s.skill);
    const std::vector<std::string> paper = {"grasp", "pull", "grasp", "pour", "place", "grasp", "pour", "place", "mix", "grasp", "move"};
    EXPECT_EQ(order, paper);
    for (const auto& s : seq.steps) {
        Pose offset{Mat3::Identity(), s.constrainedPoint.value_or(Vec3::Zero())};
        RelativePoses rel = relativePoses(seq.recording, 0, s.fixedBody, s.constrainedBody, {{0, s.first, s.last}}, {}, offset);
        EXPECT_GE(double(rel.size()), 0.8 * double(s.last - s.first + 1)) << s.skill;
        Selection sel = selectModel(rel.poses);
        ASSERT_NE(sel.best(), nullptr) << s.skill;
        const std::string m = sel.best()->model->name();
        if (s.skill == "grasp" || s.skill == "place") {
            EXPECT_EQ(m, "point×fixed") << "one demonstration is one pose";
        }
        if (s.skill == "pull") {
            EXPECT_EQ(m, "line×fixed");
        }
        if (s.skill == "pour") {
            EXPECT_EQ(m, "revolute");
            auto p = params(*sel.best()->model);
            EXPECT_LT(pointToLine(Vec3(0.03, 0.14, 0), vec(p["point"]), vec(p["axis"])), 0.003);
        }
        if (s.skill == "mix") {
            EXPECT_EQ(m, "circle×oneparallel");
        }
        if (s.skill == "move") {  // one carry: whatever path the model found, the cup stays upright on it
            auto model = sel.best()->model->clone();
            std::vector<Pose> in;
            for (size_t i = 0; i < rel.size(); ++i)
                if (sel.inliers[i]) in.push_back(rel.poses[i]);
            model->setBoundsFrom(in);
            Rng rng(4);
            for (int i = 0; i < 200; ++i) EXPECT_GT((model->sample(rng).R * Vec3::UnitY()).y(), std::cos(3 * kDeg)) << m;
        }
    }
}

TEST(FitAccuracy, PullWithoutTheGripperPointIsARevoluteSlidingOnTheLine)
{
    // The tracked hand frame is 8.5 cm off the gripper's spin axis: without --point the spin moves the
    // frame on a circle about that axis while the axis slides along the table line.
    SynthTake take = synthesizeSkill("pull", {});
    ASSERT_TRUE(take.constrainedPoint.has_value());
    RelativePoses all = relativePoses(take.recording, 0, take.fixedBody, take.constrainedBody, {});
    std::vector<Pose> poses;
    for (size_t i = 0; i < all.size(); ++i)
        for (auto [a, b] : take.segments)
            if (all.frame[i] >= a && all.frame[i] <= b) poses.push_back(all.poses[i]);
    Selection sel = selectModel(poses);
    ASSERT_NE(sel.best(), nullptr);
    EXPECT_EQ(sel.best()->model->name(), "revolute-on-line");
    auto p = params(*sel.best()->model);
    EXPECT_LT(axisError(vec(p["path"]["direction"]), Vec3::UnitX()), 1 * kDeg);
    EXPECT_LT(axisError(vec(p["axis"]), Vec3::UnitY()), 1 * kDeg);
    const Vec3 g = *take.constrainedPoint;
    // Its poses, moved to the gripper point, are valid pulls.
    Rng rng(2);
    int ok = 0;
    for (int i = 0; i < 2000; ++i) {
        Pose x = sel.best()->model->sample(rng) * Pose{Mat3::Identity(), g};
        PoseResidual r = take.truth->residual(x, true);
        ok += r.translation <= 0.005 && r.rotation <= 3 * kDeg;
    }
    EXPECT_GE(ok, 1980);
    // And the true pulls, seen from the tracked hand frame, are in it.
    ok = 0;
    for (int i = 0; i < 2000; ++i) {
        Pose x = take.truth->sample(rng) * Pose{Mat3::Identity(), -g};
        PoseResidual r = sel.best()->model->residual(x, true);
        ok += r.translation <= 0.005 && r.rotation <= 3 * kDeg;
    }
    EXPECT_GE(ok, 1900);
}
