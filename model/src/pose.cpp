#include "nullspace_studio/pose.h"

#include <Eigen/SVD>
#include <cmath>

namespace nss {

Mat3 rotAxis(const Vec3& a, double angle)
{
    return Eigen::AngleAxisd(angle, a).toRotationMatrix();
}

Mat3 rotAxis(const Vec3& a, double c, double s)
{
    Mat3 K;
    K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return c * Mat3::Identity() + s * K + (1 - c) * a * a.transpose();
}

bool spinCosSin(const Mat3& Q, const Vec3& a, double& c, double& s)
{
    const double A = Q.trace() - a.dot(Q * a);
    const double B = a.dot(Vec3(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1)));
    const double n = std::sqrt(A * A + B * B);
    if (!(n > 1e-300)) { c = 1; s = 0; return false; }
    c = A / n;
    s = B / n;
    return true;
}

Vec3 logSO3(const Mat3& R)
{
    Eigen::AngleAxisd aa(R);
    double ang = aa.angle();
    Vec3 ax = aa.axis();
    if (ang > M_PI) { ang = 2 * M_PI - ang; ax = -ax; }
    return ax * ang;
}

Mat3 expSO3(const Vec3& w)
{
    double n = w.norm();
    if (n < 1e-15) return Mat3::Identity();
    return Eigen::AngleAxisd(n, w / n).toRotationMatrix();
}

double rotationAngle(const Mat3& A, const Mat3& B)
{
    double c = ((A.transpose() * B).trace() - 1.0) * 0.5;
    c = std::clamp(c, -1.0, 1.0);
    // acos is ill-conditioned near 0: use the skew part for small angles.
    if (c > 0.99) {
        Mat3 Q = A.transpose() * B;
        Vec3 w(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
        return std::asin(std::min(1.0, 0.5 * w.norm()));
    }
    return std::acos(c);
}

Mat3 nearestRotation(const Mat3& M)
{
    Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 U = svd.matrixU(), V = svd.matrixV();
    Mat3 D = Mat3::Identity();
    D(2, 2) = (U * V.transpose()).determinant() < 0 ? -1.0 : 1.0;
    return U * D * V.transpose();
}

Mat3 meanRotation(const Mat3* Rs, size_t n)
{
    Mat3 S = Mat3::Zero();
    for (size_t i = 0; i < n; ++i) S += Rs[i];
    return nearestRotation(S);
}

void orthonormalBasis(const Vec3& n, Vec3& e1, Vec3& e2)
{
    Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e1 = (helper - helper.dot(n) * n).normalized();
    e2 = n.cross(e1);
}

Mat3 rotationBetween(const Vec3& a, const Vec3& b)
{
    return Quat::FromTwoVectors(a, b).toRotationMatrix();
}

double spinAbout(const Mat3& Q, const Vec3& a)
{
    // argmax_theta tr(Rot(a,theta)^T Q): the closest pure spin about a.
    Vec3 w(Q(2, 1) - Q(1, 2), Q(0, 2) - Q(2, 0), Q(1, 0) - Q(0, 1));
    double A = Q.trace() - a.dot(Q * a);
    double B = a.dot(w);
    return std::atan2(B, A);
}

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double lineAngle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))); }

double distanceToLine(const Vec3& q, const Vec3& p, const Vec3& d)
{
    const Vec3 v = q - p;
    return (v - v.dot(d) * d).norm();
}

double wrapAngle(double a)
{
    a = std::fmod(a + M_PI, 2 * M_PI);
    if (a <= 0) a += 2 * M_PI;
    return a - M_PI;
}

} // namespace nss
