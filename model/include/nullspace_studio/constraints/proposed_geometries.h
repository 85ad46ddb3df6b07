#pragma once
// The geometries a mesh's fitted primitive offers, as OBJECTS.json entries (`mesh-fit`, the bundled objects).
#include "nullspace_studio/constraints/mesh_primitives.h"
#include "nullspace_studio/io/json_util.h"

namespace nss {

// The geometries a revolved object offers: axis, bottom, top, wall, rim.
Json revolvedGeometries(const RevolvedFit& fit);
// The geometries of a flat box: its top plane and the plane's long axis.
Json boxGeometries(const BoxFit& fit);

} // namespace nss
