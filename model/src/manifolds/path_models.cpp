// A pivot point c (fixed in the constrained body) travels along a line or a circle of the fixed frame
// while the body spins about an axis a through it: pull with the gripper turning about its own axis,
// mix with the spoon wobbling about its shaft, when the tracked frame is not on that axis.
//   R = Rot(a, theta) R0,   t = q(s) - R c     (q: the path; c: the pivot in the body frame, X * c = q(s))
#include "manifolds/path_models.h"

#include "manifolds/least_squares.h"

#include <Eigen/Dense>
#include <cmath>

namespace nss {

using detail::principalAxes;
using detail::refineLeastSquares;
using detail::unitOr;

namespace {

class RevoluteOnPath final : public NullspaceModel
{
public:
    explicit RevoluteOnPath(bool circle) : mCircle(circle)
    {
        mCoords = {circle ? Coordinate{"phi", true} : Coordinate{"s"}, Coordinate{"theta", true}};
    }
    std::string name() const override { return mCircle ? "revolute-on-circle" : "revolute-on-line"; }
    std::string subgroup() const override { return ""; }
    // spin axis (2) + reference rotation (3) + pivot in the body (3) + path (line 4, circle 6)
    int parameterCount() const override { return 8 + (mCircle ? 6 : 4); }

    void toCoordinates(const Pose& x, double* xi) const override
    {
        xi[1] = spinAbout(x.R * mR0.transpose(), mA);
        const Vec3 q = x.t + rotAxis(mA, xi[1]) * mR0 * mC;
        xi[0] = mCircle ? std::atan2((q - mQ).dot(mE2), (q - mQ).dot(mE1)) : (q - mQ).dot(mD);
    }
    Pose nearest(const Pose& x) const override
    {
        double c, s;
        spinCosSin(x.R * mR0.transpose(), mA, c, s);
        const Mat3 R = rotAxis(mA, c, s) * mR0;
        const Vec3 q = x.t + R * mC;
        return {R, q - offPath(q) - R * mC};
    }
    Pose fromCoordinates(const double* xi) const override
    {
        const Mat3 R = rotAxis(mA, xi[1]) * mR0;
        return {R, path(xi[0]) - R * mC};
    }

    void fit(const std::vector<Pose>& samples, bool refine) override
    {
        if (samples.size() < 3) return;
        // Spin axis from the relative rotations, as for the revolute coset.
        std::vector<Mat3> Rs;
        for (const auto& s : samples) Rs.push_back(s.R);
        mR0 = meanRotation(Rs.data(), Rs.size());
        mA = detail::dominantRotationAxis(Rs, mR0);
        for (auto& R : Rs) R = rotAxis(mA, spinAbout(R * mR0.transpose(), mA)) * mR0;  // onto the spin
        // Alternate: the pivot's path through q_i = t_i + R_i c, then c by linear least squares.
        mC.setZero();
        for (int round = 0; round < 8; ++round) {
            std::vector<Vec3> q;
            for (size_t i = 0; i < samples.size(); ++i) q.push_back(samples[i].t + Rs[i] * mC);
            fitPath(q);
            solvePivot(samples, Rs);
        }
        if (refine) this->refine(samples);
    }

    Json parameters() const override
    {
        Json path = mCircle ? Json{{"center", vectorJson(mQ)}, {"normal", vectorJson(Vec3(mE1.cross(mE2)))}, {"radius", mRadius},
                                   {"phi_zero", vectorJson(mE1)}}
                            : Json{{"point", vectorJson(mQ)}, {"direction", vectorJson(mD)}};
        return {{"path", path}, {"axis", vectorJson(mA)}, {"reference_rotation", quaternionJson(mR0)}, {"pivot_in_body", vectorJson(mC)}};
    }
    void setParameters(const Json& j) override
    {
        if (!j.is_object() || !j.contains("path")) throw JsonFieldError("missing field 'path'");
        const Json& p = j["path"];
        if (mCircle) {
            mQ = vec3Field(p, "center");
            Vec3 n = unitField(p, "normal"), e = vec3Field(p, "phi_zero");
            setPlane(n, e);
            mRadius = numberField(p, "radius");
            if (mRadius < 0) throw JsonFieldError("field 'radius' must not be negative");
        } else {
            mQ = vec3Field(p, "point");
            mD = unitField(p, "direction");
        }
        mA = unitField(j, "axis");
        mR0 = rotationField(j, "reference_rotation");
        mC = vec3Field(j, "pivot_in_body");
    }
    std::unique_ptr<NullspaceModel> clone() const override { return std::make_unique<RevoluteOnPath>(*this); }
    // The pivot along its path (a circle's turn taken back by a mimic joint), the spin about the axis
    // through it, then the reference rotation with the pivot's offset in the body.
    std::optional<JointChain> jointChain(std::string*) const override
    {
        JointChain c;
        c.addFixed({Mat3::Identity(), mQ});
        if (mCircle) {
            const Vec3 n = mE1.cross(mE2);
            const int turn = c.addCoordinate(ChainJoint::Type::Revolute, {}, n, mCoords[0], 0, mCoords[0].name);
            c.addMimic(ChainJoint::Type::Revolute, {Mat3::Identity(), mRadius * mE1}, n, turn, -1, mCoords[0].name + "_turn_back");
        } else {
            c.addCoordinate(ChainJoint::Type::Prismatic, {}, mD, mCoords[0], 0, mCoords[0].name);
        }
        c.addCoordinate(ChainJoint::Type::Revolute, {}, mA, mCoords[1], 1, mCoords[1].name);
        c.addFixed({mR0, Vec3(-mR0 * mC)});
        return c;
    }

private:
    Vec3 path(double s) const
    {
        return mCircle ? Vec3(mQ + mRadius * (std::cos(s) * mE1 + std::sin(s) * mE2)) : Vec3(mQ + s * mD);
    }
    // Offset of a pivot position from the path (the translation residual).
    Vec3 offPath(const Vec3& q) const
    {
        if (!mCircle) {
            Vec3 d = q - mQ;
            return d - d.dot(mD) * mD;
        }
        Vec3 d = q - mQ, n = mE1.cross(mE2);
        Vec3 inPlane = d - d.dot(n) * n;
        return d - mRadius * unitOr(inPlane, mE1);
    }
    void setPlane(const Vec3& n, const Vec3& e1)
    {
        Vec3 e = e1 - e1.dot(n) * n;
        if (e.norm() < 1e-9) orthonormalBasis(n, mE1, mE2);
        else { mE1 = e.normalized(); mE2 = n.cross(mE1); }
    }
    void fitPath(const std::vector<Vec3>& q)
    {
        Mat3 axes;
        Vec3 mean, var;
        principalAxes(q, mean, axes, var);
        if (!mCircle) {
            mQ = mean;
            mD = axes.col(0);
            return;
        }
        setPlane(axes.col(2), axes.col(0));
        // Algebraic circle in the plane of the points.
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        for (const auto& p : q) {
            Eigen::Vector3d row((p - mean).dot(mE1), (p - mean).dot(mE2), 1.0);
            A += row * row.transpose();
            b -= row * (row.x() * row.x() + row.y() * row.y());
        }
        Eigen::Vector3d s = A.ldlt().solve(b);
        double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
        if (s.allFinite() && r2 > 0) {
            mQ = mean + cx * mE1 + cy * mE2;
            mRadius = std::sqrt(r2);
        } else {
            mQ = mean;
            mRadius = std::sqrt(std::max(0.0, var[0] + var[1]));
        }
    }
    // Given the path, the pivot c minimising the pivots' distance from it (linearised about the current c).
    void solvePivot(const std::vector<Pose>& samples, const std::vector<Mat3>& Rs)
    {
        Mat3 N = Mat3::Zero();
        Vec3 g = Vec3::Zero();
        for (size_t i = 0; i < samples.size(); ++i) {
            const Vec3 q = samples[i].t + Rs[i] * mC;
            // Jacobian of offPath(q) w.r.t. c, by finite differences on the three axes.
            Mat3 J;
            const Vec3 r0 = offPath(q);
            for (int k = 0; k < 3; ++k) J.col(k) = (offPath(q + Rs[i] * (1e-6 * Vec3::Unit(k))) - r0) / 1e-6;
            N += J.transpose() * J;
            g += J.transpose() * r0;
        }
        N += 1e-6 * double(samples.size()) * Mat3::Identity();  // the offset along the spin axis is not seen
        Vec3 step = -N.ldlt().solve(g);
        if (step.allFinite()) mC += step;
    }
    void refine(const std::vector<Pose>& all)
    {
        std::vector<Pose> sub;
        for (size_t i = 0, n = std::min<size_t>(all.size(), 80); i < n; ++i) sub.push_back(all[i * all.size() / n]);
        // Parameters: axis (3), rotation increment (3), pivot (3), path origin (3), path direction/normal (3), radius.
        const int n = mCircle ? 16 : 15;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        x.segment<3>(0) = mA;
        x.segment<3>(6) = mC;
        x.segment<3>(9) = mQ;
        x.segment<3>(12) = mCircle ? Vec3(mE1.cross(mE2)) : mD;
        if (mCircle) x[15] = mRadius;
        const RevoluteOnPath base = *this;
        auto apply = [&base](const Eigen::VectorXd& v, RevoluteOnPath& m) {
            m.mA = unitOr(v.segment<3>(0), base.mA);
            m.mR0 = expSO3(v.segment<3>(3)) * base.mR0;
            m.mC = v.segment<3>(6);
            m.mQ = v.segment<3>(9);
            if (m.mCircle) {
                m.setPlane(unitOr(v.segment<3>(12), base.mE1.cross(base.mE2)), base.mE1);
                m.mRadius = std::abs(v[15]);
            } else {
                m.mD = unitOr(v.segment<3>(12), base.mD);
            }
        };
        const double L = 0.1;
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            RevoluteOnPath m = base;
            apply(v, m);
            for (size_t i = 0; i < sub.size(); ++i) {
                Pose p = m.project(sub[i], false);
                const Mat3 Q = p.R.transpose() * sub[i].R;
                r.segment<3>(6 * i) = sub[i].t - p.t;
                r.segment<3>(6 * i + 3) = 0.5 * L * Vec3(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
            }
        };
        refineLeastSquares(f, x, int(6 * sub.size()), 30 * n);
        apply(x, *this);
    }

    bool mCircle;
    Vec3 mA = Vec3::UnitZ(), mC = Vec3::Zero(), mQ = Vec3::Zero(), mD = Vec3::UnitX();
    Vec3 mE1 = Vec3::UnitX(), mE2 = Vec3::UnitY();
    Mat3 mR0 = Mat3::Identity();
    double mRadius = 0;
};

} // namespace

const std::vector<std::string>& pathModelNames()
{
    static const std::vector<std::string> names = {"revolute-on-line", "revolute-on-circle"};
    return names;
}

std::unique_ptr<NullspaceModel> makePathModel(const std::string& name)
{
    if (name == "revolute-on-line") return std::make_unique<RevoluteOnPath>(false);
    if (name == "revolute-on-circle") return std::make_unique<RevoluteOnPath>(true);
    return nullptr;
}

} // namespace nss
