#pragma once
// Where a nullspace puts the constrained frame's position, as the 3D view draws it: a point, a curve
// or a rows x cols grid over the coordinates that move the position (the others at their middle),
// finely enough that no step along it is longer than a given chord, so that a widened range stays
// smooth up to its bounds.
#include "nullspace_studio/manifolds/nullspace.h"
#include "nullspace_studio/pose.h"

#include <vector>

namespace nss::gui {

struct ManifoldMesh
{
    std::vector<Vec3> points;  // row-major: rows x cols (a curve: rows = 1; a point: 1 x 1)
    int rows = 0, cols = 0;
    std::vector<int> moving;   // the coordinates along the rows and columns (none, one or two)
    // The moving coordinates' values along the rows (the first moving coordinate, for a surface) and the
    // columns (the curve's one, or the surface's second); the others sit at the middle of their range.
    std::vector<double> rowValues, colValues;
};

// The manifold of `ns` placed by `fixedWorld`, each step at most `maxChord` metres (with at least 16
// and at most `maxSteps` steps per coordinate).
ManifoldMesh tessellateManifold(const NullspaceModel& ns, const Pose& fixedWorld, double maxChord = 0.002, int maxSteps = 256);

// The grid's outline (its bounds), closed; the curve itself for a curve.
std::vector<Vec3> manifoldOutline(const ManifoldMesh& mesh);

} // namespace nss::gui
