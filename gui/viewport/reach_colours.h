#pragma once
// The reach map's colours: one per verdict (the legend's), and the manifold's vertices coloured by the
// verdict most of the map's poses near them have (near in the coordinates that move the position; the
// others, turns of the hand that do not move it, counted together).
#include "viewport/manifold_mesh.h"

#include "nullspace_studio/skills/reach_map.h"

#include <osg/Vec4>

#include <vector>

namespace nss::gui {

osg::Vec4 reachColour(Reach verdict);

// A colour per mesh vertex (its points' order) from the map's judged poses; empty when none is judged.
std::vector<osg::Vec4> reachVertexColours(const ManifoldMesh& mesh, const NullspaceModel& ns, const ReachMap& map);

} // namespace nss::gui
