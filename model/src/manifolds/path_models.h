#pragma once
// Coupled models for continuous skills: a revolute joint whose axis travels along a bounded 1-D path.
#include "nullspace_studio/manifolds/nullspace.h"

namespace nss {

const std::vector<std::string>& pathModelNames();  // revolute-on-line, revolute-on-circle
std::unique_ptr<NullspaceModel> makePathModel(const std::string& name);

} // namespace nss
