#pragma once
// The Python Skill: a SKILL.json in memory (nullspace, constraints, document), shared with Python.
#include "conversions.h"

#include "nullspace_studio/io/skill_file.h"

#include <memory>

namespace nss::python {

using SkillPtr = std::shared_ptr<Skill>;

// A skill from its document (a fit's, a file's); errors name `file`.
SkillPtr skillFromDocument(const Json& document, const std::string& file);
void bindSkill(py::module_& m);

} // namespace nss::python
