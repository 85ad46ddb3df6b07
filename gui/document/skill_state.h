#pragma once
// One immutable version of the skill being edited: constraints and the nullspace they allow, with the
// fit that produced it. Every edit makes a new one, so undo commands just swap shared pointers.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <algorithm>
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
    // Which constraints the operator changed (parallel to `constraints`; saved in the skill's provenance
    // as "edited_constraints"): a re-fit carries these over instead of replacing them silently.
    std::vector<bool> edited;

    bool isEdited(size_t i) const { return i < edited.size() && edited[i]; }
    bool hasEdits() const { return std::find(edited.begin(), edited.end(), true) != edited.end(); }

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

// A fresh fit's state with the operator's edits of `old` carried over: each edited constraint's value
// (range, lead) goes to the fresh constraint of the same kind between the same geometries. `lost` names
// the edits that have no such constraint in the fresh fit, or that it refuses (with why).
struct CarriedEdits
{
    std::shared_ptr<const SkillState> skill;
    std::vector<std::string> lost;
};
CarriedEdits carryEdits(const SkillState& old, std::shared_ptr<const SkillState> fresh);

// A state from a SKILL.json document (as in a project file); throws InputError naming `file`.
std::shared_ptr<const SkillState> skillFromDocument(const Json& document, const std::string& file);
// The SKILL.json document of a state (constraints as edited).
Json skillDocument(const SkillState& state);

} // namespace nss::gui
