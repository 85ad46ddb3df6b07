#pragma once
// Proposing an object's geometries from its mesh: the axis, bottom and top planes, radius and height of
// a revolved object (cup, bottle), or the top plane and extents of a flat box (tray, table).
#include "nullspace_studio/io/mesh.h"

#include <string>

namespace nss {

// A solid of revolution: its axis points from the bottom (the end it stands on) to the top.
struct RevolvedFit
{
    Vec3 axis = Vec3::UnitY();
    Vec3 bottomCenter = Vec3::Zero();   // on the axis, in the bottom plane
    double height = 0;                  // bottom plane to top plane along the axis
    double radius = 0;                  // outer wall (its largest radius)
    double innerRadius = 0;             // inner wall of a hollow object, facing the axis (0: none found)
    double rmsRadial = 0;               // how far the outer wall's vertices are from the fitted radius (m)
    double wallShare = 0;               // share of the surface that is wall (its normals across the axis)
    double normalDeviation = 0;         // RMS angle between wall normals and the radial direction (rad):
                                        // near 0 for a solid of revolution, large for a box
    Vec3 topCenter() const { return bottomCenter + height * axis; }
};

// A flat box-like object: `up` is its thin direction (the side it is used from: more area faces it).
struct BoxFit
{
    Vec3 up = Vec3::UnitY(), length = Vec3::UnitX(), width = Vec3::UnitZ();
    Vec3 topCenter = Vec3::Zero();
    double lengthExtent = 0, widthExtent = 0, thickness = 0;
};

// Throws JobError when the mesh is not close to a solid of revolution.
RevolvedFit fitRevolved(const Mesh& mesh);
BoxFit fitBox(const Mesh& mesh);

} // namespace nss
