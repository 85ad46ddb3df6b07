// Translation manifolds of the paper's Table II (R3, Point, Line, Circle, Plane, Cylinder) and Sphere.
#include "manifolds/least_squares.h"
#include "nullspace_studio/manifolds/manifolds.h"

#include <Eigen/Dense>
#include <cmath>

namespace nss {

using detail::principalAxes;
using detail::evenSubsample;
using detail::refineLeastSquares;
using detail::unitOr;

void TranslationManifold::sample(Rng& rng, const Coordinate* c, double* xi) const
{
    for (int i = 0; i < dof(); ++i) xi[i] = c[i].uniform(rng);
}

double TranslationManifold::distance(const Vec3& u) const
{
    double xi[3];
    toCoordinates(u, xi);
    return (fromCoordinates(xi) - u).norm();
}

namespace {

// Algebraic (Kasa) circle fit in 2-D; returns false when degenerate.
bool fitCircle2D(const std::vector<Eigen::Vector2d>& q, Eigen::Vector2d& centre, double& r)
{
    if (q.size() < 3) return false;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const auto& p : q) {
        Eigen::Vector3d row(p.x(), p.y(), 1.0);
        A += row * row.transpose();
        b -= row * p.squaredNorm();
    }
    Eigen::Vector3d s = A.ldlt().solve(b);
    if (!s.allFinite()) return false;
    centre = Eigen::Vector2d(-s[0] / 2, -s[1] / 2);
    double r2 = centre.squaredNorm() - s[2];
    if (!(r2 > 0)) return false;
    r = std::sqrt(r2);
    return true;
}

// Andrew's monotone chain; counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p)
{
    std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    if (p.size() < 3) return p;
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

class R3Manifold final : public TranslationManifold
{
public:
    std::string name() const override { return "r3"; }
    int parameterCount() const override { return 0; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"x"}, {"y"}, {"z"}}; }
    void toCoordinates(const Vec3& u, double* xi) const override { xi[0] = u.x(); xi[1] = u.y(); xi[2] = u.z(); }
    Vec3 fromCoordinates(const double* xi) const override { return Vec3(xi[0], xi[1], xi[2]); }
    void fit(const std::vector<Vec3>&, bool) override {}
    Json parameters() const override { return Json::object(); }
    void setParameters(const Json&) override {}
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<R3Manifold>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        for (int i = 0; i < 3; ++i) c.addCoordinate(ChainJoint::Type::Prismatic, {}, Vec3::Unit(i), k[i], first + i, k[i].name);
        return true;
    }
};

class PointManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "point"; }
    int parameterCount() const override { return 3; }
    std::vector<Coordinate> coordinateSpecs() const override { return {}; }
    void toCoordinates(const Vec3&, double*) const override {}
    Vec3 fromCoordinates(const double*) const override { return mP; }
    void fit(const std::vector<Vec3>& pts, bool) override
    {
        mP.setZero();
        for (const auto& p : pts) mP += p;
        if (!pts.empty()) mP /= double(pts.size());
    }
    Json parameters() const override { return {{"point", vectorJson(mP)}}; }
    void setParameters(const Json& j) override { mP = vec3Field(j, "point"); }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<PointManifold>(*this); }
    bool appendJoints(JointChain& c, const Coordinate*, int, std::string*) const override
    {
        c.addFixed({Mat3::Identity(), mP});
        return true;
    }

private:
    Vec3 mP = Vec3::Zero();
};

class LineManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "line"; }
    int parameterCount() const override { return 4; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"s"}}; }
    void toCoordinates(const Vec3& u, double* xi) const override { xi[0] = (u - mP).dot(mA); }
    Vec3 fromCoordinates(const double* xi) const override { return mP + xi[0] * mA; }
    double distance(const Vec3& u) const override { Vec3 d = u - mP; return (d - d.dot(mA) * mA).norm(); }
    void fit(const std::vector<Vec3>& pts, bool) override
    {
        Mat3 axes;
        Vec3 var;
        principalAxes(pts, mP, axes, var);
        mA = axes.col(0);
    }
    Json parameters() const override { return {{"point", vectorJson(mP)}, {"direction", vectorJson(mA)}}; }
    void setParameters(const Json& j) override { mP = vec3Field(j, "point"); mA = unitField(j, "direction"); }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<LineManifold>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        c.addFixed({Mat3::Identity(), mP});
        c.addCoordinate(ChainJoint::Type::Prismatic, {}, mA, k[0], first, k[0].name);
        return true;
    }

private:
    Vec3 mP = Vec3::Zero(), mA = Vec3::UnitX();
};

class PlaneManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "plane"; }
    int parameterCount() const override { return 3; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"u"}, {"v"}}; }
    void toCoordinates(const Vec3& u, double* xi) const override
    {
        xi[0] = (u - mP).dot(mE1);
        xi[1] = (u - mP).dot(mE2);
    }
    Vec3 fromCoordinates(const double* xi) const override { return mP + xi[0] * mE1 + xi[1] * mE2; }
    double distance(const Vec3& u) const override { return std::abs((u - mP).dot(mE1.cross(mE2))); }
    void fit(const std::vector<Vec3>& pts, bool) override
    {
        Mat3 axes;
        Vec3 var;
        principalAxes(pts, mP, axes, var);
        mE1 = axes.col(0);
        mE2 = axes.col(1);
    }
    void alignChart(const std::vector<Vec3>& pts) override
    {
        // The minimum-area rectangle of the points in the plane (rotating calipers on the convex hull).
        std::vector<Eigen::Vector2d> q;
        for (const auto& u : pts) q.emplace_back((u - mP).dot(mE1), (u - mP).dot(mE2));
        std::vector<Eigen::Vector2d> hull = convexHull(q);
        if (hull.size() < 3) return;
        double bestArea = HUGE_VAL, bestAngle = 0;
        for (size_t i = 0; i < hull.size(); ++i) {
            Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
            if (e.norm() < 1e-12) continue;
            e.normalize();
            Eigen::Vector2d f(-e.y(), e.x());
            double a0 = HUGE_VAL, a1 = -HUGE_VAL, b0 = HUGE_VAL, b1 = -HUGE_VAL;
            for (const auto& h : hull) {
                a0 = std::min(a0, h.dot(e)); a1 = std::max(a1, h.dot(e));
                b0 = std::min(b0, h.dot(f)); b1 = std::max(b1, h.dot(f));
            }
            if ((a1 - a0) * (b1 - b0) < bestArea) { bestArea = (a1 - a0) * (b1 - b0); bestAngle = std::atan2(e.y(), e.x()); }
        }
        Vec3 n = mE1.cross(mE2);
        Vec3 e1 = std::cos(bestAngle) * mE1 + std::sin(bestAngle) * mE2;
        mE1 = e1.normalized();
        mE2 = n.cross(mE1);
    }
    Json parameters() const override
    {
        return {{"point", vectorJson(mP)}, {"normal", vectorJson(Vec3(mE1.cross(mE2)))}, {"u_axis", vectorJson(mE1)}};
    }
    void setParameters(const Json& j) override
    {
        mP = vec3Field(j, "point");
        Vec3 n = unitField(j, "normal");
        Vec3 e1 = vec3Field(j, "u_axis");
        mE1 = unitOr(e1 - e1.dot(n) * n, Vec3::Zero());
        if (mE1.isZero()) orthonormalBasis(n, mE1, mE2);
        mE2 = n.cross(mE1);
    }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<PlaneManifold>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        c.addFixed({Mat3::Identity(), mP});
        c.addCoordinate(ChainJoint::Type::Prismatic, {}, mE1, k[0], first, k[0].name);
        c.addCoordinate(ChainJoint::Type::Prismatic, {}, mE2, k[1], first + 1, k[1].name);
        return true;
    }

private:
    Vec3 mP = Vec3::Zero(), mE1 = Vec3::UnitX(), mE2 = Vec3::UnitY();
};

// Shared by circle and cylinder: an axis (p, a) with an in-plane reference direction for angles.
struct AxisFrame
{
    Vec3 p = Vec3::Zero(), a = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
    void setAxis(const Vec3& axis)
    {
        a = axis.normalized();
        Vec3 r = e1 - e1.dot(a) * a;
        if (r.norm() < 1e-6) orthonormalBasis(a, e1, e2);
        else { e1 = r.normalized(); e2 = a.cross(e1); }
    }
    double angleOf(const Vec3& u) const { return std::atan2((u - p).dot(e2), (u - p).dot(e1)); }
    Vec3 radial(double phi) const { return std::cos(phi) * e1 + std::sin(phi) * e2; }
    // JSON with the given key names for point, axis and angle origin, plus the radius.
    Json toJson(const char* pointKey, const char* axisKey, const char* zeroKey, double radius) const
    {
        return {{pointKey, vectorJson(p)}, {axisKey, vectorJson(a)}, {"radius", radius}, {zeroKey, vectorJson(e1)}};
    }
    double read(const Json& j, const char* pointKey, const char* axisKey, const char* zeroKey)
    {
        p = vec3Field(j, pointKey);
        e1 = vec3Field(j, zeroKey);
        setAxis(unitField(j, axisKey));
        double r = numberField(j, "radius");
        if (r < 0) throw JsonFieldError("field 'radius' must not be negative");
        return r;
    }
};

class CircleManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "circle"; }
    int parameterCount() const override { return 6; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"phi", true}}; }
    void toCoordinates(const Vec3& u, double* xi) const override { xi[0] = mF.angleOf(u); }
    Vec3 fromCoordinates(const double* xi) const override { return mF.p + mR * mF.radial(xi[0]); }
    double distance(const Vec3& u) const override
    {
        Vec3 d = u - mF.p;
        double axial = d.dot(mF.a);
        double radial = (d - axial * mF.a).norm();
        return radial < 1e-12 ? std::hypot(axial, mR) : std::hypot(axial, radial - mR);
    }
    void fit(const std::vector<Vec3>& pts, bool refine) override
    {
        Mat3 axes;
        Vec3 var, mean;
        principalAxes(pts, mean, axes, var);
        mF.p = mean;
        mF.e1 = axes.col(0);
        mF.setAxis(axes.col(2));
        std::vector<Eigen::Vector2d> q;
        for (const auto& u : pts) q.emplace_back((u - mean).dot(mF.e1), (u - mean).dot(mF.e2));
        Eigen::Vector2d c;
        double r;
        if (fitCircle2D(q, c, r)) {
            mF.p = mean + c.x() * mF.e1 + c.y() * mF.e2;
            mR = r;
        } else {
            mR = std::sqrt(std::max(0.0, var[0] + var[1]));
        }
        if (refine) this->refine(pts);
    }
    Json parameters() const override { return mF.toJson("center", "normal", "phi_zero", mR); }
    void setParameters(const Json& j) override { mR = mF.read(j, "center", "normal", "phi_zero"); }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<CircleManifold>(*this); }
    // Turned to the angle about the axis, out along the radius, turned back (a mimic joint): the frame
    // keeps the fixed frame's orientation for the rotation factor.
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        const Vec3 n = mF.e1.cross(mF.e2);
        c.addFixed({Mat3::Identity(), mF.p});
        const int turn = c.addCoordinate(ChainJoint::Type::Revolute, {}, n, k[0], first, k[0].name);
        c.addMimic(ChainJoint::Type::Revolute, {Mat3::Identity(), mR * mF.e1}, n, turn, -1, k[0].name + "_turn_back");
        return true;
    }

private:
    void refine(const std::vector<Vec3>& pts)
    {
        const std::vector<Vec3> sub = evenSubsample(pts, 150);
        Eigen::VectorXd x(7);
        x << mF.p, mF.a, mR;
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            Vec3 p = v.head<3>(), a = unitOr(v.segment<3>(3), mF.a);
            for (size_t i = 0; i < sub.size(); ++i) {
                Vec3 d = sub[i] - p;
                Vec3 inPlane = d - d.dot(a) * a;
                Vec3 proj = p + v[6] * unitOr(inPlane, mF.e1);
                r.segment<3>(3 * i) = sub[i] - proj;
            }
        };
        refineLeastSquares(f, x, int(3 * sub.size()));
        mF.p = x.head<3>();
        mF.setAxis(unitOr(x.segment<3>(3), mF.a));
        mR = std::abs(x[6]);
    }
    AxisFrame mF;
    double mR = 0;
};

class CylinderManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "cylinder"; }
    int parameterCount() const override { return 5; }
    std::vector<Coordinate> coordinateSpecs() const override { return {{"phi", true}, {"h"}}; }
    void toCoordinates(const Vec3& u, double* xi) const override
    {
        xi[0] = mF.angleOf(u);
        xi[1] = (u - mF.p).dot(mF.a);
    }
    Vec3 fromCoordinates(const double* xi) const override { return mF.p + mR * mF.radial(xi[0]) + xi[1] * mF.a; }
    double distance(const Vec3& u) const override
    {
        Vec3 d = u - mF.p;
        double radial = (d - d.dot(mF.a) * mF.a).norm();
        return radial < 1e-12 ? mR : std::abs(radial - mR);
    }
    void fit(const std::vector<Vec3>& pts, bool refine) override
    {
        // Search axis directions over a hemisphere, fitting a circle to the points projected along each.
        const std::vector<Vec3> sub = evenSubsample(pts, 80);
        Vec3 mean = Vec3::Zero();
        for (const auto& p : sub) mean += p;
        mean /= double(std::max<size_t>(1, sub.size()));
        double best = HUGE_VAL;
        const int nDir = 400;
        for (int k = 0; k < nDir; ++k) {
            double z = 1.0 - (k + 0.5) / nDir;  // hemisphere z in (0, 1]
            double rho = std::sqrt(1 - z * z), phi = k * M_PI * (3 - std::sqrt(5.0));
            Vec3 a(rho * std::cos(phi), rho * std::sin(phi), z);
            Vec3 e1, e2;
            orthonormalBasis(a, e1, e2);
            std::vector<Eigen::Vector2d> q;
            for (const auto& p : sub) q.emplace_back((p - mean).dot(e1), (p - mean).dot(e2));
            Eigen::Vector2d c;
            double r;
            if (!fitCircle2D(q, c, r)) continue;
            double cost = 0;
            for (const auto& v : q) cost += std::pow((v - c).norm() - r, 2);
            if (cost < best) {
                best = cost;
                mF.p = mean + c.x() * e1 + c.y() * e2;
                mF.e1 = e1;
                mF.setAxis(a);
                mR = r;
            }
        }
        if (best == HUGE_VAL) {  // degenerate (e.g. collinear): fall back to the principal axis
            Mat3 axes;
            Vec3 var;
            principalAxes(pts, mF.p, axes, var);
            mF.setAxis(axes.col(0));
            mR = 0;
        }
        if (refine) this->refine(evenSubsample(pts, 150));
        // Put the axis origin at the middle of the data along the axis.
        double h = 0;
        for (const auto& p : pts) h += (p - mF.p).dot(mF.a);
        if (!pts.empty()) mF.p += h / double(pts.size()) * mF.a;
    }
    Json parameters() const override { return mF.toJson("point", "axis", "phi_zero", mR); }
    void setParameters(const Json& j) override { mR = mF.read(j, "point", "axis", "phi_zero"); }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<CylinderManifold>(*this); }
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        const Vec3 n = mF.e1.cross(mF.e2);
        c.addFixed({Mat3::Identity(), mF.p});
        c.addCoordinate(ChainJoint::Type::Prismatic, {}, mF.a, k[1], first + 1, k[1].name);
        const int turn = c.addCoordinate(ChainJoint::Type::Revolute, {}, n, k[0], first, k[0].name);
        c.addMimic(ChainJoint::Type::Revolute, {Mat3::Identity(), mR * mF.e1}, n, turn, -1, k[0].name + "_turn_back");
        return true;
    }

private:
    void refine(const std::vector<Vec3>& sub)
    {
        Eigen::VectorXd x(7);
        x << mF.p, mF.a, mR;
        auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
            Vec3 p = v.head<3>(), a = unitOr(v.segment<3>(3), mF.a);
            for (size_t i = 0; i < sub.size(); ++i) {
                Vec3 d = sub[i] - p;
                Vec3 radial = d - d.dot(a) * a;
                r[i] = radial.norm() - v[6];
            }
        };
        refineLeastSquares(f, x, int(sub.size()));
        mF.p = x.head<3>();
        mF.setAxis(unitOr(x.segment<3>(3), mF.a));
        mR = std::abs(x[6]);
    }
    AxisFrame mF;
    double mR = 0;
};

class SphereManifold final : public TranslationManifold
{
public:
    std::string name() const override { return "sphere"; }
    int parameterCount() const override { return 4; }
    // polar: angle from the cap's centre direction (radians, linear in [0, pi]); azimuth about it.
    std::vector<Coordinate> coordinateSpecs() const override { return {{"polar"}, {"azimuth", true}}; }
    void toCoordinates(const Vec3& u, double* xi) const override
    {
        Vec3 d = u - mF.p;
        xi[0] = std::atan2(d.cross(mF.a).norm(), d.dot(mF.a));
        xi[1] = std::atan2(d.dot(mF.e2), d.dot(mF.e1));
    }
    Vec3 fromCoordinates(const double* xi) const override
    {
        return mF.p + mR * (std::cos(xi[0]) * mF.a + std::sin(xi[0]) * mF.radial(xi[1]));
    }
    double distance(const Vec3& u) const override
    {
        double r = (u - mF.p).norm();
        return r < 1e-12 ? mR : std::abs(r - mR);
    }
    void sample(Rng& rng, const Coordinate* c, double* xi) const override
    {
        // Uniform on the spherical zone: cos(polar) is uniform.
        double c0 = std::cos(std::max(0.0, c[0].lo)), c1 = std::cos(std::min(M_PI, c[0].hi));
        xi[0] = std::acos(std::uniform_real_distribution<double>(std::min(c0, c1), std::max(c0, c1))(rng));
        xi[1] = c[1].uniform(rng);
    }
    void fit(const std::vector<Vec3>& pts, bool refine) override
    {
        // Algebraic fit |u|^2 = 2 p.u + k, then geometric refinement.
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
        Eigen::Vector4d b = Eigen::Vector4d::Zero();
        for (const auto& u : pts) {
            Eigen::Vector4d row(2 * u.x(), 2 * u.y(), 2 * u.z(), 1.0);
            A += row * row.transpose();
            b += row * u.squaredNorm();
        }
        Eigen::Vector4d s = A.ldlt().solve(b);
        Vec3 mean = Vec3::Zero();
        for (const auto& u : pts) mean += u;
        mean /= double(std::max<size_t>(1, pts.size()));
        if (s.allFinite() && s.head<3>().squaredNorm() + s[3] > 0) {
            mF.p = s.head<3>();
            mR = std::sqrt(s.head<3>().squaredNorm() + s[3]);
        } else {
            mF.p = mean;
            mR = 0;
        }
        if (refine) {
            const std::vector<Vec3> sub = evenSubsample(pts, 150);
            Eigen::VectorXd x(4);
            x << mF.p, mR;
            auto f = [&](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
                for (size_t i = 0; i < sub.size(); ++i) r[i] = (sub[i] - v.head<3>()).norm() - v[3];
            };
            refineLeastSquares(f, x, int(sub.size()));
            mF.p = x.head<3>();
            mR = std::abs(x[3]);
        }
        mF.setAxis(unitOr(mean - mF.p, Vec3::UnitZ()));
    }
    Json parameters() const override { return mF.toJson("center", "pole", "azimuth_zero", mR); }
    void setParameters(const Json& j) override { mR = mF.read(j, "center", "pole", "azimuth_zero"); }
    std::unique_ptr<TranslationManifold> clone() const override { return std::make_unique<SphereManifold>(*this); }
    // Azimuth about the cap's axis, polar angle away from it, out along the radius, both turned back.
    bool appendJoints(JointChain& c, const Coordinate* k, int first, std::string*) const override
    {
        const Vec3 n = mF.e1.cross(mF.e2), b = mF.a.cross(mF.e1).normalized();
        c.addFixed({Mat3::Identity(), mF.p});
        const int azimuth = c.addCoordinate(ChainJoint::Type::Revolute, {}, n, k[1], first + 1, k[1].name);
        const int polar = c.addCoordinate(ChainJoint::Type::Revolute, {}, b, k[0], first, k[0].name);
        c.addMimic(ChainJoint::Type::Revolute, {Mat3::Identity(), mR * mF.a}, b, polar, -1, k[0].name + "_turn_back");
        c.addMimic(ChainJoint::Type::Revolute, {}, n, azimuth, -1, k[1].name + "_turn_back");
        return true;
    }

private:
    AxisFrame mF;
    double mR = 0;
};

} // namespace

const std::vector<std::string>& translationManifoldNames()
{
    static const std::vector<std::string> names = {"point", "line", "circle", "plane", "sphere", "cylinder", "r3"};
    return names;
}

TranslationManifold::~TranslationManifold() = default;

std::unique_ptr<TranslationManifold> makeTranslationManifold(const std::string& n)
{
    if (n == "r3") return std::make_unique<R3Manifold>();
    if (n == "point") return std::make_unique<PointManifold>();
    if (n == "line") return std::make_unique<LineManifold>();
    if (n == "circle") return std::make_unique<CircleManifold>();
    if (n == "plane") return std::make_unique<PlaneManifold>();
    if (n == "cylinder") return std::make_unique<CylinderManifold>();
    if (n == "sphere") return std::make_unique<SphereManifold>();
    return nullptr;
}

} // namespace nss
