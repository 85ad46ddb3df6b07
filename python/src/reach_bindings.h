#pragma once
// Robots from Python arguments (solve and Skill.reach share them) and Skill.reach with its Reach result.
#include "conversions.h"

#include "nullspace_studio/skills/robot_setup.h"

#include <filesystem>
#include <string>
#include <vector>

namespace nss::python {

// The robot as `solve` and `reach` load it: FileNotFoundError for a missing file, InputError for a bad one.
RobotSetupOptions robotSetupOptions(const std::filesystem::path& robot, const std::string& base, const std::string& tip,
                                    const py::object& tcp, const std::vector<std::string>& packagePaths, const std::string& srdf,
                                    const std::string& scene);
// Adds Skill.reach and the Reach class (after bindSkill).
void bindReach(py::module_& m);

} // namespace nss::python
