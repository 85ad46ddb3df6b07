// Every nullspace model, by property: charts round-trip, projections are idempotent and land on the model,
// the distance is zero there and exact off it, and samples satisfy the model and cover its bounds.
#include "nullspace_studio/manifolds/manifolds.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <algorithm>
#include <gtest/gtest.h>

using namespace nss;

namespace {

// A cloud of poses to fit each model to: the fit gives the model valid parameters and bounds.
std::vector<Pose> cloud(uint64_t seed)
{
    Rng rng(seed);
    std::normal_distribution<double> g;
    std::vector<Pose> out;
    for (int i = 0; i < 300; ++i)
        out.push_back({expSO3(Vec3(0.6 * g(rng), 0.4 * g(rng), 0.5 * g(rng))), Vec3(0.1 * g(rng), 0.05 * g(rng), 0.08 * g(rng))});
    return out;
}

class EveryModel : public ::testing::TestWithParam<std::string>
{
protected:
    void SetUp() override
    {
        model = makeModel(GetParam());
        ASSERT_NE(model, nullptr);
        data = cloud(std::hash<std::string>()(GetParam()));
        model->fit(data, true);
        model->setBoundsFrom(data);
    }
    std::unique_ptr<NullspaceModel> model;
    std::vector<Pose> data;
};

double poseGap(const Pose& a, const Pose& b) { return (a.t - b.t).norm() + rotationAngle(a.R, b.R); }

} // namespace

TEST_P(EveryModel, ChartRoundTrips)
{
    Rng rng(11);
    std::vector<double> xi(8), back(8);
    for (int i = 0; i < 200; ++i) {
        Pose p = model->sample(rng);
        model->toCoordinates(p, back.data());
        EXPECT_LT(poseGap(model->fromCoordinates(back.data()), p), 1e-7) << model->name();
    }
}

TEST_P(EveryModel, ProjectionIsIdempotentAndLandsOnTheModel)
{
    for (bool bounded : {false, true})
        for (const auto& x : cloud(99)) {
            Pose p = model->project(x, bounded);
            EXPECT_LT(poseGap(model->project(p, bounded), p), 1e-7) << model->name() << " bounded=" << bounded;
            PoseResidual r = model->residual(p, bounded);
            EXPECT_LT(r.translation, 1e-7);
            EXPECT_LT(r.rotation, 1e-7);
        }
}

// Products project position and rotation independently: each part must be the nearest of the model's.
class EveryProduct : public EveryModel
{
};

TEST_P(EveryProduct, ProjectionIsTheNearestPose)
{
    Rng rng(8);
    std::vector<Pose> samples;
    for (int i = 0; i < 3000; ++i) samples.push_back(model->sample(rng));
    for (const auto& x : cloud(42)) {
        PoseResidual r = model->residual(x, false);
        double bestT = HUGE_VAL, bestR = HUGE_VAL;
        for (const auto& s : samples) {
            bestT = std::min(bestT, (s.t - x.t).norm());
            bestR = std::min(bestR, rotationAngle(s.R, x.R));
        }
        EXPECT_LE(r.translation, bestT + 1e-9) << model->name();
        EXPECT_LE(r.rotation, bestR + 1e-9) << model->name();
    }
}

TEST_P(EveryModel, SamplesSatisfyTheModelAndCoverItsBounds)
{
    Rng rng(5);
    const auto& coords = model->coordinates();
    std::vector<double> lo(coords.size(), HUGE_VAL), hi(coords.size(), -HUGE_VAL), xi(8);
    for (int i = 0; i < 4000; ++i) {
        Pose s = model->sample(rng);
        PoseResidual r = model->residual(s, true);
        ASSERT_LT(r.translation, 1e-7) << model->name();
        ASSERT_LT(r.rotation, 1e-7) << model->name();
        model->toCoordinates(s, xi.data());
        for (size_t k = 0; k < coords.size(); ++k) {
            double v = coords[k].angle && !coords[k].fullCircle() ? coords[k].clamp(xi[k]) : xi[k];
            if (!coords[k].fullCircle()) {
                EXPECT_GE(v, coords[k].lo - 1e-7);
                EXPECT_LE(v, coords[k].hi + 1e-7);
            }
            lo[k] = std::min(lo[k], v);
            hi[k] = std::max(hi[k], v);
        }
    }
    for (size_t k = 0; k < coords.size(); ++k) {
        double span = coords[k].fullCircle() ? 2 * M_PI : coords[k].hi - coords[k].lo;
        EXPECT_GT(span, 0) << model->name() << " " << coords[k].name;
        EXPECT_LT(std::abs(hi[k] - lo[k] - span), 0.05 * span) << model->name() << " " << coords[k].name;
    }
}

TEST_P(EveryModel, JsonRoundTrip)
{
    auto back = modelFromJson(model->toJson());
    ASSERT_EQ(back->name(), model->name());
    Rng a(3), b(3);
    for (int i = 0; i < 50; ++i) EXPECT_LT(poseGap(back->sample(a), model->sample(b)), 1e-9);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info)
{
    std::string n = info.param;
    auto at = n.find("×");
    if (at != std::string::npos) n.replace(at, std::string("×").size(), "_x_");
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
}

std::vector<std::string> productNames()
{
    std::vector<std::string> out;
    for (const auto& n : candidateModelNames())
        if (n.find("×") != std::string::npos) out.push_back(n);
    return out;
}

INSTANTIATE_TEST_SUITE_P(All, EveryModel, ::testing::ValuesIn(candidateModelNames()), testName);
INSTANTIATE_TEST_SUITE_P(All, EveryProduct, ::testing::ValuesIn(productNames()), testName);

// The paper's Table II projections, against the geometry they describe.
TEST(TranslationManifolds, DistanceIsTheGeometricDistance)
{
    auto plane = makeTranslationManifold("plane");
    plane->setParameters({{"point", {0, 1, 0}}, {"normal", {0, 1, 0}}, {"u_axis", {1, 0, 0}}});
    auto line = makeTranslationManifold("line");
    line->setParameters({{"point", {0, 0, 0}}, {"direction", {0, 0, 2}}});
    auto circle = makeTranslationManifold("circle");
    circle->setParameters({{"center", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"radius", 0.5}, {"phi_zero", {1, 0, 0}}});
    auto cyl = makeTranslationManifold("cylinder");
    cyl->setParameters({{"point", {0, 0, 0}}, {"axis", {0, 0, 1}}, {"radius", 0.5}, {"phi_zero", {1, 0, 0}}});
    auto sphere = makeTranslationManifold("sphere");
    sphere->setParameters({{"center", {0, 0, 0}}, {"radius", 0.5}, {"pole", {0, 0, 1}}, {"azimuth_zero", {1, 0, 0}}});
    auto dist = [](const TranslationManifold& m, const Vec3& u) {
        double xi[3];
        m.toCoordinates(u, xi);
        return (m.fromCoordinates(xi) - u).norm();
    };
    const Vec3 u(0.3, 0.4, 1.2);
    EXPECT_NEAR(dist(*plane, u), 0.6, 1e-12);
    EXPECT_NEAR(dist(*line, u), 0.5, 1e-12);
    EXPECT_NEAR(dist(*cyl, u), 0.0, 1e-12);                      // |(0.3, 0.4)| = 0.5: on the wall
    EXPECT_NEAR(dist(*circle, u), 1.2, 1e-12);                   // straight above the rim
    EXPECT_NEAR(dist(*sphere, u), u.norm() - 0.5, 1e-12);
}
