// Screw-axis cosets (revolute, helical, cylindrical) and the spherical coset, with linear initialisation
// from the displacement invariant (DESIGN.md 2b) and joint non-linear refinement.
#include "manifolds/subgroup_models.h"

#include "manifolds/least_squares.h"

#include <Eigen/Dense>
#include <cmath>

namespace nss {

using detail::principalAxes;
using detail::evenSubsample;
using detail::refineLeastSquares;
using detail::unitOr;

namespace {

Mat3 meanOf(const std::vector<Pose>& s)
{
    Mat3 S = Mat3::Zero();
    for (const auto& p : s) S += p.R;
    return nearestRotation(S);
}

// Motion about/along one screw axis (point p, direction a) applied to a reference pose T0.
class ScrewCoset final : public NullspaceModel
{
public:
    enum Kind { Revolute, Helical, Cylindrical };
    ScrewCoset(Kind k, const PoseMetric& m) : mKind(k), mMetric(m)
    {
        mCoords.push_back({"theta", k != Helical, true});  // a helix never closes
        if (k == Cylindrical) mCoords.push_back({"h"});
    }
    std::string name() const override
    {
        return mKind == Revolute ? "revolute" : mKind == Helical ? "helical" : "cylindrical";
    }
    std::string subgroup() const override { return name(); }
    // axis (4) + reference rotation (3) + reference position off the orbit (2), plus the pitch
    int parameterCount() const override { return mKind == Helical ? 10 : 9; }

    // The cost of a pose at angle theta: |dt|^2 + L^2/2 |dR|_F^2 = (c - k theta)^2 - A cos(theta) - B sin(theta) + const.
    struct AngleCost
    {
        double A, B, c;
    };
    AngleCost angleCost(const Pose& x) const
    {
        const Vec3 d = mT0 - mP, v = x.t - mP;
        const Mat3 Q = x.R * mR0.transpose();
        const Vec3 w(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
        const double L2 = mMetric.lengthScale * mMetric.lengthScale;
        const Vec3 dPerp = d - d.dot(mA) * mA, vPerp = v - v.dot(mA) * mA;
        return {2 * vPerp.dot(dPerp) + L2 * (Q.trace() - mA.dot(Q * mA)), 2 * v.dot(mA.cross(d)) + L2 * mA.dot(w),
                (v - d).dot(mA)};
    }

    void toCoordinates(const Pose& x, double* xi) const override
    {
        const auto cost = angleCost(x);
        // Plain copies: lambdas below capture them (structured bindings cannot be captured before C++20).
        const double A = cost.A, B = cost.B, c = cost.c;
        double theta = std::atan2(B, A);
        if (mKind == Helical && std::abs(mPitch) > 1e-12) {
            auto f = [&](double t) { return std::pow(c - mPitch * t, 2) - A * std::cos(t) - B * std::sin(t); };
            // Newton from a start on the revolute angle's circle, staying within half a turn of it.
            auto newton = [&](double start) {
                double t = start;
                for (int it = 0; it < 12; ++it) {
                    double g = -2 * mPitch * (c - mPitch * t) + A * std::sin(t) - B * std::cos(t);
                    double h = 2 * mPitch * mPitch + A * std::cos(t) + B * std::sin(t);
                    if (h <= 1e-12) break;
                    double next = std::clamp(t - g / h, start - M_PI, start + M_PI);
                    bool done = std::abs(next - t) < 1e-12;
                    t = next;
                    if (done) break;
                }
                return f(t) < f(start) ? t : start;
            };
            // On the reference turn, so that a fit cannot trade axial scatter for whole turns; a thread whose
            // bounds reach past the reference turn (more than a turn, or across +-pi, where the reference
            // turn's angle wraps): the nearest of the turns within its bounds.
            const double base = theta;
            theta = newton(base);
            const Coordinate& turn = mCoords[0];
            if (turn.hi - turn.lo > 2 * M_PI || turn.lo < -M_PI || turn.hi > M_PI)
                for (int k = -64; k <= 64; ++k) {
                    const double start = base + 2 * M_PI * k;
                    if (start < turn.lo - M_PI || start > turn.hi + M_PI) continue;
                    const double t = newton(start);
                    if (f(t) < f(theta)) theta = t;
                }
        }
        xi[0] = theta;
        if (mKind == Cylindrical) xi[1] = c;
    }

    Pose nearest(const Pose& x) const override
    {
        if (mKind == Helical) return NullspaceModel::nearest(x);
        // As toCoordinates, with the angle kept as its cosine and sine.
        const auto [A, B, c] = angleCost(x);
        const double n = std::sqrt(A * A + B * B);
        const Mat3 Rot = n > 1e-300 ? rotAxis(mA, A / n, B / n) : Mat3::Identity();
        const double axial = mKind == Cylindrical ? c : 0.0;
        return {Rot * mR0, mP + Rot * (mT0 - mP) + axial * mA};
    }

    Pose fromCoordinates(const double* xi) const override
    {
        const Mat3 Rot = rotAxis(mA, xi[0]);
        double axial = mKind == Cylindrical ? xi[1] : mKind == Helical ? mPitch * xi[0] : 0.0;
        return {Rot * mR0, mP + Rot * (mT0 - mP) + axial * mA};
    }

    void fit(const std::vector<Pose>& samples, bool refine) override
    {
        if (samples.empty()) return;
        // Axis from the relative rotations; angles about it; then p, t0 (and pitch) by linear least squares.
        const Mat3 Rm = meanOf(samples);
        std::vector<Mat3> Rs;
        for (const auto& s : samples) Rs.push_back(s.R);
        mA = detail::dominantRotationAxis(Rs, Rm);
        mR0 = Rm;
        const int n = mKind == Helical ? 7 : 6;
        Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
        const Mat3 P = mKind == Cylindrical ? Mat3(Mat3::Identity() - mA * mA.transpose()) : Mat3::Identity();
        Vec3 tMean = Vec3::Zero();
        for (const auto& s : samples) tMean += s.t;
        tMean /= double(samples.size());
        for (const auto& s : samples) {
            const double th = spinAbout(s.R * Rm.transpose(), mA);
            const Mat3 Rot = rotAxis(mA, th);
            Eigen::MatrixXd M(3, n);
            M.block<3, 3>(0, 0) = P * Rot;
            M.block<3, 3>(0, 3) = P * (Mat3::Identity() - Rot);
            if (mKind == Helical) M.col(6) = th * mA;
            N += M.transpose() * M;
            b += M.transpose() * (P * s.t);
        }
        // Gauges: p is free along the axis (pin a.p to a.mean); for the cylinder, so is t0.
        const double ridge = 1e-6 * double(samples.size());
        Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
        g.segment<3>(3) = mA;
        N += double(samples.size()) * g * g.transpose();
        b += double(samples.size()) * g * mA.dot(tMean);
        if (mKind == Cylindrical) {
            g.setZero();
            g.head<3>() = mA;
            N += double(samples.size()) * g * g.transpose();
            b += double(samples.size()) * g * mA.dot(tMean);
        }
        // A weak pull towards the data's centre keeps p defined when the rotations barely vary.
        N.block<3, 3>(3, 3) += ridge * Mat3::Identity();
        b.segment<3>(3) += ridge * tMean;
        Eigen::VectorXd x = N.ldlt().solve(b);
        if (x.allFinite()) {
            mT0 = x.head<3>();
            mP = x.segment<3>(3);
            if (mKind == Helical) mPitch = x[6];
        } else {
            mT0 = tMean;
            mP = tMean;
        }
        if (refine) this->refine(evenSubsample(samples, 80));
    }

    Json parameters() const override
    {
        Json j = {{"point", vectorJson(mP)}, {"axis", vectorJson(mA)}, {"reference_rotation", quaternionJson(mR0)},
                  {"reference_position", vectorJson(mT0)}};
        if (mKind == Helical) j["pitch_m_per_rad"] = mPitch;
        return j;
    }
    void setParameters(const Json& j) override
    {
        mP = vec3Field(j, "point");
        mA = unitField(j, "axis");
        mR0 = rotationField(j, "reference_rotation");
        mT0 = vec3Field(j, "reference_position");
        if (mKind == Helical) mPitch = numberField(j, "pitch_m_per_rad");
    }
    std::unique_ptr<NullspaceModel> clone() const override { return std::make_unique<ScrewCoset>(*this); }
    // About the axis through p, along it (its own slide, or the helix's lead as a mimic), then the reference pose.
    std::optional<JointChain> jointChain(std::string*) const override
    {
        JointChain c;
        c.addFixed({Mat3::Identity(), mP});
        const int turn = c.addCoordinate(ChainJoint::Type::Revolute, {}, mA, mCoords[0], 0, mCoords[0].name);
        if (mKind == Cylindrical) c.addCoordinate(ChainJoint::Type::Prismatic, {}, mA, mCoords[1], 1, mCoords[1].name);
        if (mKind == Helical) c.addMimic(ChainJoint::Type::Prismatic, {}, mA, turn, mPitch, "lead");
        c.addFixed({mR0, mT0 - mP});
        return c;
    }

private:
    void refine(const std::vector<Pose>& sub)
    {
        // Parameters: axis (3, normalised), point (3), rotation increment of R0 (3), t0 (3), pitch.
        const int n = mKind == Helical ? 13 : 12;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        x.head<3>() = mA;
        x.segment<3>(3) = mP;
        x.segment<3>(9) = mT0;
        if (mKind == Helical) x[12] = mPitch;
        const ScrewCoset base = *this;
        const double L = mMetric.lengthScale;
        auto apply = [&base](const Eigen::VectorXd& v, ScrewCoset& m) {
            m.mA = unitOr(v.head<3>(), base.mA);
            m.mP = v.segment<3>(3);
            m.mR0 = expSO3(v.segment<3>(6)) * base.mR0;
            m.mT0 = v.segment<3>(9);
            if (m.mKind == Helical) m.mPitch = v[12];
        };
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            ScrewCoset m = base;
            apply(v, m);
            for (size_t i = 0; i < sub.size(); ++i) {
                Pose p = m.project(sub[i], false);
                r.segment<3>(6 * i) = sub[i].t - p.t;
                // The skew part of the rotation residual: sin(angle) * axis, cheaper than the logarithm.
                const Mat3 Q = p.R.transpose() * sub[i].R;
                r.segment<3>(6 * i + 3) = 0.5 * L * Vec3(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
            }
        };
        refineLeastSquares(f, x, int(6 * sub.size()), 30 * n);
        apply(x, *this);
    }

    Kind mKind;
    PoseMetric mMetric;
    Vec3 mP = Vec3::Zero(), mA = Vec3::UnitZ(), mT0 = Vec3::Zero();
    Mat3 mR0 = Mat3::Identity();
    double mPitch = 0;
};

// A point c of the constrained frame stays at the point p of the fixed frame; rotation is free.
class SphericalCoset final : public NullspaceModel
{
public:
    explicit SphericalCoset(const PoseMetric& m) : mMetric(m) { mCoords = {{"wx"}, {"wy"}, {"wz"}}; }
    std::string name() const override { return "spherical"; }
    std::string subgroup() const override { return "spherical"; }
    int parameterCount() const override { return 6; }

    void toCoordinates(const Pose& x, double* xi) const override
    {
        // Gauss-Newton on R: |t - p + R c|^2 + L^2 |log(R_in^T R)|^2.
        const double L2 = mMetric.lengthScale * mMetric.lengthScale;
        Mat3 R = x.R;
        for (int it = 0; it < 4; ++it) {
            Vec3 r = x.t - mP + R * mC;
            Mat3 J = -R * skew(mC);  // d(R c)/d(delta) for R <- R exp(delta)
            const Mat3 Q = x.R.transpose() * R;  // the skew part stands in for the log: same zero, cheaper
            Vec3 e = 0.5 * Vec3(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
            Mat3 H = J.transpose() * J + L2 * Mat3::Identity();
            Vec3 g = J.transpose() * r + L2 * e;
            Vec3 delta = -H.ldlt().solve(g);
            R = R * expSO3(delta);
            if (delta.norm() < 1e-10) break;
        }
        Vec3 w = logSO3(R * mRm.transpose());
        xi[0] = w.x(); xi[1] = w.y(); xi[2] = w.z();
    }
    Pose fromCoordinates(const double* xi) const override
    {
        Mat3 R = expSO3(Vec3(xi[0], xi[1], xi[2])) * mRm;
        return {R, mP - R * mC};  // X * c = p
    }
    void fit(const std::vector<Pose>& samples, bool) override
    {
        if (samples.empty()) return;
        // X_i * c = p, i.e. t_i = p - R_i c: linear in (p, c).
        Eigen::Matrix<double, 6, 6> N = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
        for (const auto& s : samples) {
            Eigen::Matrix<double, 3, 6> M;
            M << Mat3::Identity(), -s.R;
            N += M.transpose() * M;
            b += M.transpose() * s.t;
        }
        N.block<3, 3>(3, 3) += 1e-6 * double(samples.size()) * Mat3::Identity();
        Eigen::Matrix<double, 6, 1> x = N.ldlt().solve(b);
        mP = x.head<3>();
        mC = x.tail<3>();
        mRm = meanOf(samples);
    }
    Json parameters() const override
    {
        return {{"point", vectorJson(mP)}, {"constrained_point", vectorJson(mC)}, {"reference_rotation", quaternionJson(mRm)}};
    }
    void setParameters(const Json& j) override
    {
        mP = vec3Field(j, "point");
        mC = vec3Field(j, "constrained_point");
        mRm = rotationField(j, "reference_rotation");
    }
    std::unique_ptr<NullspaceModel> clone() const override { return std::make_unique<SphericalCoset>(*this); }
    std::optional<JointChain> jointChain(std::string* whyNot) const override
    {
        if (!wholeRotationGroup(mCoords.data())) {
            if (whyNot) *whyNot = "its rotation bounds are a box of rotation vectors, which no chain of revolute joints holds "
                                  "(only the whole SO(3) is)";
            return std::nullopt;
        }
        JointChain c;
        c.addFixed({Mat3::Identity(), mP});
        c.addAnyRotation();
        c.addFixed({mRm, Vec3(-mRm * mC)});
        return c;
    }

private:
    static Mat3 skew(const Vec3& v)
    {
        Mat3 S;
        S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
        return S;
    }
    PoseMetric mMetric;
    Vec3 mP = Vec3::Zero(), mC = Vec3::Zero();
    Mat3 mRm = Mat3::Identity();
};

} // namespace

const std::vector<std::string>& subgroupModelNames()
{
    static const std::vector<std::string> names = {"revolute", "helical", "cylindrical", "spherical"};
    return names;
}

std::unique_ptr<NullspaceModel> makeSubgroupModel(const std::string& name, const PoseMetric& metric)
{
    if (name == "revolute") return std::make_unique<ScrewCoset>(ScrewCoset::Revolute, metric);
    if (name == "helical") return std::make_unique<ScrewCoset>(ScrewCoset::Helical, metric);
    if (name == "cylindrical") return std::make_unique<ScrewCoset>(ScrewCoset::Cylindrical, metric);
    if (name == "spherical") return std::make_unique<SphericalCoset>(metric);
    return nullptr;
}

} // namespace nss
