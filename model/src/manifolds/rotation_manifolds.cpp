// Rotation manifolds of the paper's Table III (SO(3), OneParallel, OneAngle) and Fixed.
#include "manifolds/least_squares.h"
#include "nullspace_studio/manifolds/manifolds.h"

#include <Eigen/Dense>
#include <cmath>

namespace nss {

using detail::principalAxes;
using detail::evenSubsample;
using detail::refineLeastSquares;
using detail::unitOr;

void RotationManifold::sample(Rng& rng, const Coordinate* c, double* xi) const
{
    for (int i = 0; i < dof(); ++i) xi[i] = c[i].uniform(rng);
}

double RotationManifold::distance(const Mat3& R) const
{
    double xi[3];
    toCoordinates(R, xi);
    return rotationAngle(fromCoordinates(xi), R);
}

namespace {

Mat3 mean(const std::vector<Mat3>& Rs) { return Rs.empty() ? Mat3::Identity() : meanRotation(Rs.data(), Rs.size()); }

// Rotation vectors of the rotations relative to their mean, in the fixed frame.
std::vector<Vec3> relativeRotationVectors(const std::vector<Mat3>& Rs, const Mat3& Rm)
{
    std::vector<Vec3> w;
    w.reserve(Rs.size());
    for (const auto& R : Rs) w.push_back(logSO3(R * Rm.transpose()));
    return w;
}

// The minimal rotation taking R*vc onto vf, applied to R.
Mat3 alignVector(const Mat3& R, const Vec3& vc, const Vec3& vf) { return rotationBetween(R * vc, vf) * R; }

class SO3Manifold final : public RotationManifold
{
public:
    std::string name() const override { return "so3"; }
    int parameterCount() const override { return 0; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"wx"}, {"wy"}, {"wz"}}; }
    void toCoordinates(const Mat3& R, double* xi) const override
    {
        Vec3 w = logSO3(R * mRm.transpose());
        xi[0] = w.x(); xi[1] = w.y(); xi[2] = w.z();
    }
    Mat3 fromCoordinates(const double* xi) const override { return expSO3(Vec3(xi[0], xi[1], xi[2])) * mRm; }
    double distance(const Mat3&) const override { return 0; }
    void sample(Rng& rng, const Coordinate* c, double* xi) const override
    {
        // Within the box of rotation vectors; the whole group (bounds past pi) is sampled uniformly (Haar).
        bool whole = true;
        for (int i = 0; i < 3; ++i) whole = whole && c[i].lo <= -M_PI + 1e-6 && c[i].hi >= M_PI - 1e-6;
        if (!whole) return RotationManifold::sample(rng, c, xi);
        std::normal_distribution<double> g;
        Quat q(g(rng), g(rng), g(rng), g(rng));
        Vec3 w = logSO3(q.normalized().toRotationMatrix() * mRm.transpose());
        xi[0] = w.x(); xi[1] = w.y(); xi[2] = w.z();
    }
    void fit(const std::vector<Mat3>& Rs, bool) override { mRm = mean(Rs); }
    Json parameters() const override { return {{"reference", quaternionJson(mRm)}}; }
    void setParameters(const Json& j) override { mRm = rotationField(j, "reference"); }
    std::unique_ptr<RotationManifold> clone() const override { return std::make_unique<SO3Manifold>(*this); }
    // The whole group only: three revolute joints (Z-Y-X Euler angles) reach every rotation, but a box of
    // rotation vectors is no chain's range.
    bool appendJoints(JointChain& c, const Coordinate* k, int, std::string* whyNot) const override
    {
        if (!wholeRotationGroup(k)) {
            if (whyNot) *whyNot = "its rotation bounds are a box of rotation vectors, which no chain of revolute joints holds "
                                  "(only the whole SO(3) is)";
            return false;
        }
        c.addAnyRotation();
        c.addFixed({mRm, Vec3::Zero()});
        return true;
    }

private:
    Mat3 mRm = Mat3::Identity();
};

class FixedRotation final : public RotationManifold
{
public:
    std::string name() const override { return "fixed"; }
    int parameterCount() const override { return 3; }
    std::vector<Coordinate> coordinateSpecs() const override { return {}; }
    void toCoordinates(const Mat3&, double*) const override {}
    Mat3 fromCoordinates(const double*) const override { return mR0; }
    double distance(const Mat3& R) const override { return rotationAngle(mR0, R); }
    void fit(const std::vector<Mat3>& Rs, bool) override { mR0 = mean(Rs); }
    Json parameters() const override { return {{"rotation", quaternionJson(mR0)}}; }
    void setParameters(const Json& j) override { mR0 = rotationField(j, "rotation"); }
    std::unique_ptr<RotationManifold> clone() const override { return std::make_unique<FixedRotation>(*this); }
    bool appendJoints(JointChain& c, const Coordinate*, int, std::string*) const override
    {
        c.addFixed({mR0, Vec3::Zero()});
        return true;
    }

private:
    Mat3 mR0 = Mat3::Identity();
};

// R * vc parallel to vf: a spin about vf (paper: OneParallel[v_f], with v_c fitted too).
class OneParallelRotation final : public RotationManifold
{
public:
    std::string name() const override { return "oneparallel"; }
    int parameterCount() const override { return 4; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"spin", true}}; }
    void toCoordinates(const Mat3& R, double* xi) const override
    {
        xi[0] = spinAbout(alignVector(R, mVc, mVf) * mB.transpose(), mVf);
    }
    Mat3 fromCoordinates(const double* xi) const override { return rotAxis(mVf, xi[0]) * mB; }
    // The minimal tilt that brings R * vc onto vf.
    double distance(const Mat3& R) const override
    {
        Vec3 u = R * mVc;
        return std::atan2(u.cross(mVf).norm(), u.dot(mVf));
    }
    void fit(const std::vector<Mat3>& Rs, bool refine) override
    {
        Mat3 Rm = mean(Rs);
        mVf = detail::dominantRotationAxis(Rs, Rm);
        Vec3 sum = Vec3::Zero();
        for (const auto& R : Rs) sum += R.transpose() * mVf;
        mVc = unitOr(sum, Rm.transpose() * mVf);
        if (refine) this->refine(evenSubsample(Rs, 150));
        mB = alignVector(Rm, mVc, mVf);
    }
    Json parameters() const override
    {
        return {{"fixed_vector", vectorJson(mVf)}, {"constrained_vector", vectorJson(mVc)}, {"reference", quaternionJson(mB)}};
    }
    void setParameters(const Json& j) override
    {
        mVf = unitField(j, "fixed_vector");
        mVc = unitField(j, "constrained_vector");
        mB = alignVector(rotationField(j, "reference"), mVc, mVf);
    }
    std::unique_ptr<RotationManifold> clone() const override { return std::make_unique<OneParallelRotation>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        c.addCoordinate(ChainJoint::Type::Revolute, {}, mVf, k[0], first, k[0].name);
        c.addFixed({mB, Vec3::Zero()});
        return true;
    }

private:
    void refine(const std::vector<Mat3>& Rs)
    {
        Eigen::VectorXd x(6);
        x << mVf, mVc;
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            Vec3 vf = unitOr(v.head<3>(), mVf), vc = unitOr(v.tail<3>(), mVc);
            // R vc - vf, not the cross product: that one is also zero for the antiparallel solution.
            for (size_t i = 0; i < Rs.size(); ++i) r.segment<3>(3 * i) = Rs[i] * vc - vf;
        };
        refineLeastSquares(f, x, int(3 * Rs.size()));
        mVf = unitOr(x.head<3>(), mVf);
        mVc = unitOr(x.tail<3>(), mVc);
    }
    Vec3 mVf = Vec3::UnitZ(), mVc = Vec3::UnitZ();
    Mat3 mB = Mat3::Identity();
};

// angle(vf, R * vc) = theta: R * vc on a cone about vf, plus a spin about vc (2 DoF).
class OneAngleRotation final : public RotationManifold
{
public:
    std::string name() const override { return "oneangle"; }
    int parameterCount() const override { return 5; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"cone", true}, {"spin", true}}; }
    void toCoordinates(const Mat3& R, double* xi) const override
    {
        Mat3 P = ontoCone(R);
        Vec3 u = P * mVc, u0 = mA * mVc;
        Vec3 a = u0 - u0.dot(mVf) * mVf, b = u - u.dot(mVf) * mVf;
        xi[0] = std::atan2(mVf.dot(a.cross(b)), a.dot(b));
        xi[1] = spinAbout(mA.transpose() * rotAxis(mVf, xi[0]).transpose() * P, mVc);
    }
    Mat3 fromCoordinates(const double* xi) const override
    {
        return rotAxis(mVf, xi[0]) * mA * rotAxis(mVc, xi[1]);
    }
    double distance(const Mat3& R) const override { return std::abs(angleBetween(mVf, R * mVc) - mTheta); }
    void fit(const std::vector<Mat3>& Rs, bool refine) override
    {
        Mat3 Rm = mean(Rs);
        Mat3 axes;
        Vec3 m, var;
        principalAxes(relativeRotationVectors(Rs, Rm), m, axes, var);
        const std::vector<Mat3> sub = evenSubsample(Rs, 150);
        // The two dominant rotation directions span {vf, R*vc}; try both assignments and their mixes.
        Vec3 e1 = axes.col(0), e2 = axes.col(1);
        const Vec3 tries[4][2] = {{e1, e2}, {e2, e1}, {(e1 + e2).normalized(), (e1 - e2).normalized()},
                                  {(e1 - e2).normalized(), (e1 + e2).normalized()}};
        // Refine only the most promising start: the cone residual of each, before refinement.
        double best = HUGE_VAL;
        Eigen::VectorXd start(7);
        for (const auto& t : tries) {
            Vec3 vc = Rm.transpose() * t[1];
            double theta = meanAngle(sub, t[0], vc), cost = 0;
            for (const auto& R : sub) cost += std::pow(angleBetween(t[0], R * vc) - theta, 2);
            if (cost < best) {
                best = cost;
                start << t[0], vc, theta;
            }
        }
        if (refine) this->refine(sub, start);
        mVf = unitOr(start.head<3>(), Vec3::UnitZ());
        mVc = unitOr(start.segment<3>(3), Vec3::UnitZ());
        mTheta = start[6];
        mA = Mat3::Identity();
        mA = ontoCone(Rm);
    }
    Json parameters() const override
    {
        return {{"fixed_vector", vectorJson(mVf)}, {"constrained_vector", vectorJson(mVc)}, {"angle", mTheta},
                {"reference", quaternionJson(mA)}};
    }
    void setParameters(const Json& j) override
    {
        mVf = unitField(j, "fixed_vector");
        mVc = unitField(j, "constrained_vector");
        mTheta = numberField(j, "angle");
        if (mTheta < 0 || mTheta > M_PI) throw JsonFieldError("field 'angle' must lie in [0, pi]");
        mA = ontoCone(rotationField(j, "reference"));
    }
    std::unique_ptr<RotationManifold> clone() const override { return std::make_unique<OneAngleRotation>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        c.addCoordinate(ChainJoint::Type::Revolute, {}, mVf, k[0], first, k[0].name);
        c.addFixed({mA, Vec3::Zero()});
        c.addCoordinate(ChainJoint::Type::Revolute, {}, mVc, k[1], first + 1, k[1].name);
        return true;
    }

private:
    static double meanAngle(const std::vector<Mat3>& Rs, const Vec3& vf, const Vec3& vc)
    {
        double s = 0;
        for (const auto& R : Rs) s += angleBetween(vf, R * vc);
        return Rs.empty() ? 0 : s / double(Rs.size());
    }
    static double refine(const std::vector<Mat3>& Rs, Eigen::VectorXd& x)
    {
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            Vec3 vf = unitOr(v.head<3>(), Vec3::UnitZ()), vc = unitOr(v.segment<3>(3), Vec3::UnitZ());
            for (size_t i = 0; i < Rs.size(); ++i) r[i] = angleBetween(vf, Rs[i] * vc) - v[6];
        };
        return refineLeastSquares(f, x, int(Rs.size()));
    }
    // The nearest rotation (tilting R*vc along the great circle through vf) with angle(vf, R*vc) = theta.
    Mat3 ontoCone(const Mat3& R) const
    {
        Vec3 u = R * mVc;
        Vec3 w = mVf.cross(u);
        if (w.norm() < 1e-9) {
            Vec3 e1, e2;
            orthonormalBasis(mVf, e1, e2);
            w = e1;
        }
        return rotAxis(w.normalized(), mTheta - angleBetween(mVf, u)) * R;
    }
    Vec3 mVf = Vec3::UnitZ(), mVc = Vec3::UnitZ();
    double mTheta = 0;
    Mat3 mA = Mat3::Identity();
};

} // namespace

const std::vector<std::string>& rotationManifoldNames()
{
    static const std::vector<std::string> names = {"fixed", "oneparallel", "oneangle", "so3"};
    return names;
}

RotationManifold::~RotationManifold() = default;

std::unique_ptr<RotationManifold> makeRotationManifold(const std::string& n)
{
    if (n == "so3") return std::make_unique<SO3Manifold>();
    if (n == "fixed") return std::make_unique<FixedRotation>();
    if (n == "oneparallel") return std::make_unique<OneParallelRotation>();
    if (n == "oneangle") return std::make_unique<OneAngleRotation>();
    return nullptr;
}

} // namespace nss
