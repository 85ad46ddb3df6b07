#pragma once
// Berenson's Task Space Regions as the exports build them (Berenson, Srinivasa, Kuffner 2011): a box of
// x, y, z, roll, pitch, yaw between two frames, or a chain of such boxes each relative to the one before;
// read off a skill's joint chain (exact), or grown to hold every pose of the skill (outer), with the
// largest error of an outer one computed as a bound. Internal to the solver library.
#include "nullspace_studio/manifolds/nullspace.h"

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace nss::detail {

constexpr double kPi = 3.14159265358979323846;

// One region: poses T0w * [R(roll, pitch, yaw), (x, y, z)] * Twe for each row k of B within [B[k][0], B[k][1]].
// In a chain, the first region's T0w places it and each later one starts where the one before ends.
struct Region
{
    Pose T0w, Twe;
    double B[6][2] = {};
};

Mat3 rpyMatrix(double roll, double pitch, double yaw);  // Rz(yaw) Ry(pitch) Rx(roll), as URDF and the tsr library
Pose regionPose(const Region& g, const double* b);
// The region's coordinates of a pose (angles unwrapped about the middle of their rows).
void regionCoordinates(const Region& g, const Pose& x, double* b);
// A chain's pose for one row of coordinates per region.
Pose chainPose(const std::vector<Region>& chain, const std::vector<std::array<double, 6>>& b);

// The skill's joint chain read as one region: slides first, then up to three turns about the z, y and x
// axes of one frame (axes within 3 degrees snapped: then no longer exact).
std::optional<Region> structuredRegion(const JointChain& chain);
// The skill's joint chain as a chain of regions, one per moving joint, exact for any chain without
// mimic joints (a coupling of two coordinates no chain of boxes holds).
std::optional<std::vector<Region>> regionChain(const JointChain& chain);

// Where poses lie: their centroid, the principal axes of their positions (right-handed, largest spread
// first) and their mean rotation.
struct PrincipalFrame
{
    Vec3 centre = Vec3::Zero();
    Mat3 axes = Mat3::Identity(), meanRotation = Mat3::Identity();
};
PrincipalFrame principalFrame(const std::vector<Pose>& poses);
// A region in the principal frame of the samples, its bounds still empty.
Region principalRegion(const std::vector<Pose>& samples);
// Grows the bounds to hold the samples (seeded: from the bounds it has), each row widened by `margin` of its span.
void growToHold(Region& g, const std::vector<Pose>& samples, double margin, bool seeded);
// Grows the bounds to hold every pose of the skill, not only samples: over a grid of the skill's
// coordinates, each row widened beyond the grid's extent by the most it changes between neighbours.
void holdTheSkill(Region& g, const NullspaceModel& skill);

// An upper bound on how far the region's poses lie from the skill: for every pose of the region there is
// a pose of the skill within `m` metres and `rad` radians. Branch and bound over the region's box: the
// residual at a cell's centre plus how far a pose can move within the cell (1 m per metre of x, y, z; per
// radian of roll, pitch or yaw at most 1 rad of turn and the lever of Twe in metres).
struct ErrorBound
{
    double m = 0, rad = 0;  // the bound
    double seenM = 0, seenRad = 0;  // the largest found at the cells' centres (a lower bound)
    long evaluations = 0;
};
ErrorBound errorBound(const Region& g, const NullspaceModel& skill);
// The same over any box of six coordinates: poseAt maps coordinates to a pose, moveWithin bounds how far
// (metres, radians) a pose moves within a cell of the given half-widths. Each bound is refined with up to
// `budget` residuals, and no further once it is below its goal.
ErrorBound boundOverBox(const double* lo, const double* hi, const std::function<Pose(const double*)>& poseAt,
                        const std::function<std::pair<double, double>(const double*)>& moveWithin, const NullspaceModel& skill,
                        long budget, double goalM, double goalRad);

} // namespace nss::detail
