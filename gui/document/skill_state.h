#pragma once
// One immutable version of the skill being edited: constraints and the nullspace they allow, with the
// fit that produced it. Every edit makes a new one, so undo commands just swap shared pointers.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <memory>
#include <string>
#include <vector>

namespace nss::gui {

struct SkillState
{
    FrameSpec fixed, constrained;
    std::vector<Constraint> constraints;
    std::shared_ptr<const NullspaceModel> nullspace;  // what the constraints allow
    std::shared_ptr<const FitOutcome> fit;            // null when the skill came from a file
    Json fitReport;                                   // SKILL.json's "fit" (kept for saving)
    std::vector<std::string> redundant;               // constraints the nullspace does not need

    InferenceContext context(const ObjectLibrary* objects = nullptr) const
    {
        return InferenceContext{fixed.body, constrained.body, fixed.offset, constrained.offset, objects};
    }
};

// The state of a finished fit: its constraints rebuilt into a nullspace (the fitted model itself where
// they do not rebuild one).
std::shared_ptr<const SkillState> skillFromFit(std::shared_ptr<const FitOutcome> fit, const FitRequest& request);

// The state with constraint `index` replaced. Throws JobError (naming the constraints) when the edited
// set contradicts itself or no longer describes a nullspace; the caller keeps the old state then.
std::shared_ptr<const SkillState> withConstraint(const SkillState& state, size_t index, const Constraint& edited);

// A state from a SKILL.json document (as in a project file); throws InputError naming `file`.
std::shared_ptr<const SkillState> skillFromDocument(const Json& document, const std::string& file);
// The SKILL.json document of a state (constraints as edited).
Json skillDocument(const SkillState& state);

} // namespace nss::gui
