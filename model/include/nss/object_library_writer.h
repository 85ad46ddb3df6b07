#pragma once
// Proposed geometries from a mesh, and the bundled object library of the paper's objects, as JSON.
#include "nss/json_util.h"
#include "nss/mesh_primitives.h"

#include <string>

namespace nss {

// The geometries a revolved object offers (OBJECTS.json form): axis, bottom, top, wall, rim.
Json revolvedGeometries(const RevolvedFit& fit);
// The geometries of a flat box: its top plane and the plane's long axis.
Json boxGeometries(const BoxFit& fit);

// Writes table/cup/bottle/tray/spoon/hand meshes (binary STL) and objects.json into dir, with the
// geometries that match the bundled demonstration takes. Throws InputError when a file cannot be written.
void writeBundledObjects(const std::string& dir);

} // namespace nss
