#pragma once
// Coupled nullspace models (DESIGN.md 2b): cosets {g * T0 : g in G} of displacement subgroups G of SE(3).
#include "nullspace_studio/manifolds/nullspace.h"

namespace nss {

const std::vector<std::string>& subgroupModelNames();  // revolute, helical, cylindrical, spherical
std::unique_ptr<NullspaceModel> makeSubgroupModel(const std::string& name, const PoseMetric& metric);

} // namespace nss
