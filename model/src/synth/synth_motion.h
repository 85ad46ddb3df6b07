#pragma once
// Motion primitives shared by the synthetic demonstrations (internal).
#include "nullspace_studio/pose.h"

#include <algorithm>

namespace nss::detail {

// Minimum-jerk time scaling, the usual model of a human reaching movement: 0 -> 1 as tau goes 0 -> 1.
inline double minJerk(double tau)
{
    tau = std::clamp(tau, 0.0, 1.0);
    return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

// Pose between a and b: positions interpolated linearly, rotations by slerp.
inline Pose interpolate(const Pose& a, const Pose& b, double s)
{
    Quat qa(a.R), qb(b.R);
    return {qa.slerp(s, qb).toRotationMatrix(), (1 - s) * a.t + s * b.t};
}

} // namespace nss::detail
