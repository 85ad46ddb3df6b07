// Every model's joint chain (what export --format urdf writes) is its nullspace exactly: joint values
// within the limits give poses of the bounded set, and the chart's coordinates as joint values give
// the model's own pose. Models no chain holds say why.
#include "nullspace_studio/manifolds/joint_chain.h"
#include "nullspace_studio/manifolds/nullspace.h"
#include "scattered_models.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace nss;

namespace {

using test::scatteredModel;

double poseGap(const Pose& a, const Pose& b) { return (a.t - b.t).norm() + rotationAngle(a.R, b.R); }

bool hasBoxOfRotationVectors(const NullspaceModel& m)
{
    for (const Coordinate& c : m.coordinates())
        if (c.name == "wx") return true;
    return false;
}

} // namespace

TEST(JointChain, EveryModelsChainIsItsNullspaceExactly)
{
    Rng rng(11);
    int exported = 0, refused = 0;
    for (bool whole : {false, true})
        for (const std::string& name : candidateModelNames()) {
            SCOPED_TRACE(name + (whole ? " (full turns)" : ""));
            auto m = scatteredModel(name, rng, whole);
            std::string why;
            const std::optional<JointChain> chain = m->jointChain(&why);
            if (!chain) {
                // Only a box of rotation vectors short of the whole group has no chain, and it says so.
                EXPECT_TRUE(hasBoxOfRotationVectors(*m) && !whole) << why;
                EXPECT_NE(why.find("rotation vectors"), std::string::npos) << why;
                ++refused;
                continue;
            }
            ++exported;
            const std::vector<int> own = chain->ownJoints();
            ASSERT_EQ(int(own.size()), m->dof());
            // Random joint values within the limits: poses of the bounded nullspace.
            for (int k = 0; k < 200; ++k) {
                std::vector<double> v;
                for (int j : own) {
                    const ChainJoint& cj = chain->joints[size_t(j)];
                    const double lo = cj.continuous ? -M_PI : cj.lo, hi = cj.continuous ? M_PI : cj.hi;
                    v.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
                }
                const Pose x = chainPose(*chain, chain->values(v));
                const PoseResidual r = m->residual(x);
                ASSERT_LT(r.translation, 1e-9);
                ASSERT_LT(r.rotation, 1e-9);
            }
            // Samples of the nullspace are reached: by their own coordinates where the joints are the chart's.
            const bool chart = std::all_of(own.begin(), own.end(), [&](int j) { return chain->joints[size_t(j)].coordinate >= 0; });
            EXPECT_EQ(chart, !hasBoxOfRotationVectors(*m));
            if (!chart) continue;
            for (int k = 0; k < 200; ++k) {
                const Pose s = m->sample(rng);
                std::vector<double> xi(size_t(m->dof()));
                m->toCoordinates(s, xi.data());
                const Pose x = chainPose(*chain, chain->values(chain->ownValuesFromCoordinates(xi.data())));
                ASSERT_LT(poseGap(x, m->fromCoordinates(xi.data())), 1e-9);
                ASSERT_LT(poseGap(x, s), 1e-9);
            }
        }
    // 34 models twice; refused: the seven T×so3 products and the spherical coset, with bounded rotations only.
    EXPECT_EQ(exported, 68 - 8);
    EXPECT_EQ(refused, 8);
}

TEST(JointChain, MimicJointsFollowTheirLeaderAndFullTurnsAreContinuous)
{
    Rng rng(3);
    auto m = scatteredModel("circle×fixed", rng, true);
    const std::optional<JointChain> c = m->jointChain();
    ASSERT_TRUE(c);
    ASSERT_EQ(c->ownJoints().size(), 1u);
    EXPECT_TRUE(c->hasMimics());
    const ChainJoint& turn = c->joints[size_t(c->ownJoints()[0])];
    EXPECT_TRUE(turn.continuous);
    const std::vector<double> v = c->values({0.7});
    int mimics = 0;
    for (size_t i = 0; i < c->joints.size(); ++i)
        if (c->joints[i].mimic >= 0) {
            ++mimics;
            EXPECT_DOUBLE_EQ(v[i], -0.7);
        }
    EXPECT_EQ(mimics, 1);
    // A cylindrical coset needs none: its turn and slide are joints of their own.
    auto cyl = scatteredModel("cylindrical", rng, false);
    ASSERT_TRUE(cyl->jointChain());
    EXPECT_FALSE(cyl->jointChain()->hasMimics());
    EXPECT_EQ(cyl->jointChain()->ownJoints().size(), 2u);
}
