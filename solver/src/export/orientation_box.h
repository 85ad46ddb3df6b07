#pragma once
// MoveIt's goal region for a link: its origin in an oriented box and its orientation within
// rotation-vector tolerances of a target (moveit_msgs PositionConstraint with a BOX, OrientationConstraint
// with ROTATION_VECTOR); built to hold every pose of a skill over a box of its coordinates, its largest
// error a computed bound, and a skill covered by as many such alternatives as it takes (MoveIt reads a list
// of goal_constraints as OR). Internal to the solver library.
#include "nullspace_studio/manifolds/nullspace.h"

#include <vector>

namespace nss::detail {

// Poses {target * exp(w), centre + axes * u} for |u_k| <= dims_k / 2 and |w_k| <= tolerance_k.
struct OrientedBox
{
    Vec3 centre = Vec3::Zero(), dims = Vec3::Zero(), tolerance = Vec3::Zero();
    Mat3 axes = Mat3::Identity(), target = Mat3::Identity();
    double errorM = 0, errorRad = 0;  // computed bound: every pose of the box within these of a pose of the skill
    double lo[8] = {}, hi[8] = {};    // the skill's coordinates it was built over
};

// The box holding every pose of the skill whose coordinates lie within [lo, hi] (over a grid of them,
// widened by the most a pose moves between neighbours), at least 1 mm and 1 mrad wide, its error bounded.
OrientedBox boxHolding(const NullspaceModel& skill, const double* lo, const double* hi);

// The skill covered by boxes each within errorM / errorRad of it, splitting its coordinates where one box
// is not (at most maxBoxes; past that the worst boxes stay as they are and say their error).
std::vector<OrientedBox> coverWithBoxes(const NullspaceModel& skill, double errorM, double errorRad, size_t maxBoxes);

} // namespace nss::detail
