// SE(3)/SO(3) helpers: checked by algebraic properties on identity, tiny and random inputs.
#include "nullspace_studio/pose.h"

#include <gtest/gtest.h>
#include <random>

using namespace nss;

namespace {
std::vector<Mat3> rotations()
{
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g;
    std::vector<Mat3> out = {Mat3::Identity(), expSO3(Vec3(1e-9, -2e-9, 1e-9)), expSO3(Vec3(0, 0, M_PI - 1e-9))};
    for (int i = 0; i < 50; ++i) out.push_back(Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix());
    return out;
}
} // namespace

TEST(Pose, ExpLogRoundTrip)
{
    for (const auto& R : rotations()) {
        Mat3 back = expSO3(logSO3(R));
        EXPECT_LT(rotationAngle(back, R), 1e-8);
        EXPECT_LE(logSO3(R).norm(), M_PI + 1e-12);
    }
}

TEST(Pose, InverseComposesToIdentity)
{
    for (const auto& R : rotations()) {
        Pose p{R, Vec3(0.1, -2, 3)};
        Pose id = p * p.inverse();
        EXPECT_LT((id.R - Mat3::Identity()).norm(), 1e-12);
        EXPECT_LT(id.t.norm(), 1e-12);
    }
}

TEST(Pose, RotationAngleIsTheGeodesic)
{
    for (double a : {0.0, 1e-7, 0.01, 1.0, 3.0}) {
        Vec3 axis = Vec3(1, 2, -1).normalized();
        EXPECT_NEAR(rotationAngle(Mat3::Identity(), rotAxis(axis, a)), a, 1e-9);
    }
}

TEST(Pose, SpinAboutRecoversTheAngle)
{
    Vec3 a = Vec3(0.3, -0.2, 0.9).normalized();
    for (double th : {-3.0, -1.0, 0.0, 0.5, 2.9}) EXPECT_NEAR(spinAbout(rotAxis(a, th), a), th, 1e-12);
}

TEST(Pose, MeanRotationIgnoresQuaternionSign)
{
    Mat3 R = rotAxis(Vec3::UnitZ(), 0.4);
    Quat q(R);
    Quat nq(-q.w(), -q.x(), -q.y(), -q.z());
    std::vector<Mat3> Rs = {q.toRotationMatrix(), nq.toRotationMatrix()};
    EXPECT_LT(rotationAngle(meanRotation(Rs.data(), Rs.size()), R), 1e-12);
}

TEST(Pose, WrapAngle)
{
    EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapAngle(-M_PI / 2 + 4 * M_PI), -M_PI / 2, 1e-12);
}
