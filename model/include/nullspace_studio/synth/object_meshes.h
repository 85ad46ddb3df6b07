#pragma once
// Meshes of the paper's objects, generated to match the bundled demonstration takes (body frames, metres).
#include "nullspace_studio/io/mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace nss {

// A surface of revolution about the frame's y axis from a profile of (radius, y) points; closed ends
// come from profile points on the axis (radius 0). Normals point outward.
Mesh latheMesh(const std::vector<std::pair<double, double>>& profile, int segments = 64);
// An axis-aligned box.
Mesh boxMesh(const Vec3& centre, const Vec3& halfExtents);

// "table", "cup", "bottle", "tray", "spoon", "hand"; throws std::invalid_argument otherwise.
Mesh objectMesh(const std::string& name);
const std::vector<std::string>& objectMeshNames();

} // namespace nss
