#pragma once
// Rigid transforms (SE(3)) as rotation matrix + translation, and the small Lie-group helpers we need.
#include "nullspace_studio/eigen_abi.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nss {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// A pose of a frame: x_parent = R * x_child + t. Units: metres.
struct Pose
{
    Mat3 R = Mat3::Identity();
    Vec3 t = Vec3::Zero();

    static Pose identity() { return {}; }
    static Pose fromQuat(const Quat& q, const Vec3& t) { return {q.normalized().toRotationMatrix(), t}; }
    Quat quat() const { return Quat(R); }
    Pose inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
    Pose operator*(const Pose& o) const { return {R * o.R, R * o.t + t}; }
    Vec3 operator*(const Vec3& p) const { return R * p + t; }
};

// Rotation about a unit axis by an angle (radians).
Mat3 rotAxis(const Vec3& unitAxis, double angle);
// The same from the angle's cosine and sine (no trigonometry: for hot loops).
Mat3 rotAxis(const Vec3& unitAxis, double cosAngle, double sinAngle);
// The cosine and sine of spinAbout(Q, axis), without trigonometry; false if the spin is undefined.
bool spinCosSin(const Mat3& Q, const Vec3& unitAxis, double& c, double& s);
// Rotation vector (axis * angle) of a rotation, angle in [0, pi].
Vec3 logSO3(const Mat3& R);
Mat3 expSO3(const Vec3& w);
// Geodesic angle between two rotations, in [0, pi].
double rotationAngle(const Mat3& A, const Mat3& B);
// The nearest rotation matrix (polar decomposition), for averaging and re-orthonormalising.
Mat3 nearestRotation(const Mat3& M);
// Chordal L2 mean of rotations (robust to the q / -q ambiguity by construction).
Mat3 meanRotation(const Mat3* Rs, size_t n);
// Any unit vector orthogonal to a unit vector; (e1, e2, n) is right-handed.
void orthonormalBasis(const Vec3& n, Vec3& e1, Vec3& e2);
// A rotation mapping unit vector a onto unit vector b by the shortest arc.
Mat3 rotationBetween(const Vec3& a, const Vec3& b);
// Signed angle of a rotation's component about a unit axis (its "spin" about the axis).
double spinAbout(const Mat3& Q, const Vec3& unitAxis);
// Angle between two directions, in [0, pi]; between two lines (either sense), in [0, pi/2].
double angleBetween(const Vec3& a, const Vec3& b);
double lineAngle(const Vec3& a, const Vec3& b);
// Distance of a point q from the line through p along the unit direction d.
double distanceToLine(const Vec3& q, const Vec3& p, const Vec3& d);
// Wrap an angle into (-pi, pi].
double wrapAngle(double a);

} // namespace nss
