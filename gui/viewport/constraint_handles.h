#pragma once
// Handles in the 3D view for the skill's constraint values: a Distance's value or range ends (a radius,
// a stand-off, a height range) slide along a line, an Angle's limits (a spin, a tilt, an arc) turn on
// a circle. Each handle sits where the constrained geometry is when the constraint is at that end, so
// dragging it to a point gives the value that puts the geometry there. CPU-only, no GL.
#include "document/skill_state.h"

#include "nullspace_studio/pose.h"

#include <optional>
#include <vector>

namespace nss::gui {

// A line of sight through a pixel, in the world.
struct Ray
{
    Vec3 origin, direction;
};

struct ConstraintHandle
{
    enum class End { Value, Min, Max };  // Value: a single value (min == max), both move together
    enum class Shape { Line, Circle };
    size_t constraint = 0;
    End end = End::Value;
    Shape shape = Shape::Line;
    double value = 0;   // the constraint's value at this end (m or rad)
    Vec3 position = Vec3::Zero();  // where the handle is drawn (world)
    // Line: position = origin + axis * (value + offset). Circle: position = origin + radius * (cos(value)
    // zero + sin(value) axis x zero), the angle measured right-handed about `axis`.
    Vec3 origin = Vec3::Zero(), axis = Vec3::UnitZ(), zero = Vec3::UnitX();
    double offset = 0, radius = 0;
    bool nonNegative = false;  // a distance from a point or an axis, a tilt: never below 0
};

// Where the handle stands at `value` on its line or circle (position is pointAt(h, h.value)).
Vec3 pointAt(const ConstraintHandle& h, double value);

// The handles of every Distance and Angle constraint with a value that the view can show, for the fixed
// frame at `fixedWorld`; the geometry's other coordinates come from poses sampled from the nullspace.
std::vector<ConstraintHandle> constraintHandles(const SkillState& skill, const Pose& fixedWorld);

// The value a handle takes when dragged to the point of its line or circle nearest the ray (for a
// circle: where the ray meets its plane, the turn unwrapped next to the handle's value); nullopt when
// the ray runs along the line or the circle's plane.
std::optional<double> draggedValue(const ConstraintHandle& handle, const Ray& ray);

// Constraint `handle.constraint` with the dragged end set to `value` (the range kept ordered: an end
// dragged past the other stops there).
Constraint withHandleValue(const Constraint& c, const ConstraintHandle& handle, double value);

} // namespace nss::gui
