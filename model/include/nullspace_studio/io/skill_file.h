#pragma once
// Skill documents (SKILL.json, INTERFACES.md): writing a fitted skill and reading one back.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <memory>
#include <string>

namespace nss {

inline constexpr const char* kSkillFormat = "nullspace-studio.skill";
inline constexpr int kSkillVersion = 1;

struct Skill
{
    std::string fixed, constrained;
    std::unique_ptr<NullspaceModel> nullspace;
    std::vector<Constraint> constraints;
    Pose fixedOffset, constrainedOffset;  // the frames on their bodies (provenance), identity if absent
    Json document;  // the whole file as read (constraints, fit report, provenance)

    // The nullspace the (possibly edited) constraints allow; throws JobError when they do not rebuild one.
    std::unique_ptr<NullspaceModel> nullspaceFromConstraints() const;
};

// Reads and validates SKILL.json; throws InputError("FILE", line, what).
Skill readSkillFile(const std::string& path);
// The same checks on a skill document already parsed (a skill inside a project file); errors name `file`.
Skill skillFromJson(Json document, const std::string& file);

// Reads a JSON file; syntax errors become InputError with the line. Shared by all our JSON readers.
Json readJsonFile(const std::string& path);

} // namespace nss
