#include "document/skill_state.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/skill_file.h"

namespace nss::gui {
namespace {

std::shared_ptr<const NullspaceModel> rebuild(const SkillState& s, std::vector<std::string>* redundant)
{
    return std::shared_ptr<const NullspaceModel>(nullspaceFromConstraints(s.constraints, s.context(), redundant));
}

FrameSpec frameFromJson(const Json& j, const std::string& body)
{
    FrameSpec f;
    f.body = body;
    if (!j.is_object()) return f;
    f.geometry = j.value("geometry", std::string());
    if (j.contains("offset")) f.offset = Pose{rotationField(j["offset"], "rotation"), vec3Field(j["offset"], "position")};
    return f;
}

} // namespace

std::shared_ptr<const SkillState> skillFromFit(std::shared_ptr<const FitOutcome> fit, const FitRequest& request)
{
    auto s = std::make_shared<SkillState>();
    s->fixed = request.fixed;
    s->constrained = request.constrained;
    s->fit = fit;
    const CandidateFit* best = fit->best();
    if (!best) return s;
    s->constraints = fit->inferred.constraints;
    s->edited.assign(s->constraints.size(), false);
    s->fitReport = fitReportJson(*fit, request);
    try {
        s->nullspace = rebuild(*s, &s->redundant);
    } catch (const JobError&) {
        s->nullspace = std::shared_ptr<const NullspaceModel>(best->model->clone());
    }
    return s;
}

std::shared_ptr<const SkillState> withConstraint(const SkillState& state, size_t index, const Constraint& edited)
{
    if (index >= state.constraints.size()) throw JobError("no constraint " + std::to_string(index + 1));
    if (edited.hasValue && !(edited.min <= edited.max))
        throw JobError(describe(edited) + ": the minimum lies above the maximum");
    auto s = std::make_shared<SkillState>(state);
    const double leadBefore = state.constraints[index].lead;
    s->constraints[index] = edited;
    s->edited.resize(s->constraints.size(), false);
    s->edited[index] = true;
    if (leadBefore != 0 && edited.lead != leadBefore) {  // a new thread: the height range follows the lead
        s->constraints[index].lead = leadBefore;
        setScrewLead(s->constraints, index, edited.lead);
    }
    propagateStandOffs(s->constraints);  // a stand-off edit moves the grasp axis with it
    s->redundant.clear();
    s->nullspace = rebuild(*s, &s->redundant);
    return s;
}

namespace {

bool sameGeometry(const GeometryRef& a, const GeometryRef& b) { return a.body == b.body && a.name == b.name; }

// The constraint of `fresh` that says what `edited` says, between the same geometries; -1 when none.
int sameConstraint(const SkillState& fresh, const Constraint& edited)
{
    for (size_t j = 0; j < fresh.constraints.size(); ++j) {
        const Constraint& c = fresh.constraints[j];
        if (c.type == edited.type && c.about == edited.about && c.hasValue == edited.hasValue &&
            sameGeometry(c.constrained, edited.constrained) && sameGeometry(c.fixed, edited.fixed) &&
            (c.lead != 0) == (edited.lead != 0))
            return int(j);
    }
    return -1;
}

} // namespace

CarriedEdits carryEdits(const SkillState& old, std::shared_ptr<const SkillState> fresh)
{
    CarriedEdits out{std::move(fresh), {}};
    for (size_t i = 0; i < old.constraints.size(); ++i) {
        if (!old.isEdited(i)) continue;
        const Constraint& e = old.constraints[i];
        const int j = out.skill && out.skill->nullspace ? sameConstraint(*out.skill, e) : -1;
        if (j < 0) {
            out.lost.push_back(describe(e));
            continue;
        }
        Constraint c = out.skill->constraints[size_t(j)];
        c.min = e.min;
        c.max = e.max;
        c.lead = e.lead;
        try {
            out.skill = withConstraint(*out.skill, size_t(j), c);
        } catch (const std::exception& why) {
            out.lost.push_back(describe(e) + " (" + why.what() + ")");
        }
    }
    return out;
}

std::shared_ptr<const SkillState> skillFromDocument(const Json& document, const std::string& file)
{
    Skill skill = skillFromJson(document, file);
    auto s = std::make_shared<SkillState>();
    const Json prov = document.value("provenance", Json::object());
    try {
        s->fixed = frameFromJson(prov.value("fixed_frame", Json()), skill.fixed);
        s->constrained = frameFromJson(prov.value("constrained_frame", Json()), skill.constrained);
    } catch (const JsonFieldError& e) {
        throw InputError(file, 0, std::string("skill provenance: ") + e.what());
    }
    s->constraints = skill.constraints;
    s->edited.assign(s->constraints.size(), false);
    for (const Json& i : prov.value("edited_constraints", Json::array()))
        if (i.is_number_unsigned() && i.get<size_t>() < s->edited.size()) s->edited[i.get<size_t>()] = true;
    s->fitReport = document.value("fit", Json::object());
    try {
        s->nullspace = rebuild(*s, &s->redundant);
    } catch (const JobError&) {
        s->nullspace = std::shared_ptr<const NullspaceModel>(std::move(skill.nullspace));
    }
    return s;
}

Json skillDocument(const SkillState& s)
{
    Json constraints = Json::array();
    for (const auto& c : s.constraints) constraints.push_back(toJson(c));
    Json edited = Json::array();
    for (size_t i = 0; i < s.constraints.size(); ++i)
        if (s.isEdited(i)) edited.push_back(i);
    Json doc = {{"format", kSkillFormat},
                {"version", kSkillVersion},
                {"fixed", s.fixed.body},
                {"constrained", s.constrained.body},
                {"nullspace", s.nullspace ? s.nullspace->toJson() : Json()},
                {"constraints", constraints},
                {"fit", s.fitReport.is_null() ? Json::object() : s.fitReport},
                {"provenance", {{"fixed_frame", frameSpecJson(s.fixed)}, {"constrained_frame", frameSpecJson(s.constrained)},
                                {"edited_constraints", edited}, {"tool", std::string("nullspace-studio ") + NSS_VERSION}}}};
    return doc;
}

} // namespace nss::gui
