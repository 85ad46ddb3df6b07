// `nullspace-studio retarget`: a skill's constraints re-bound to other objects (a wider cup), nullspace rebuilt.
#include "cli_common.h"

#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/skill_file.h"

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct RetargetArgs
{
    std::string skill, objects, fixed, constrained, output;
};

int runRetarget(const RetargetArgs& a)
{
    Skill s = readSkillFile(a.skill);
    if (s.constraints.empty()) throw InputError(a.skill, 0, "the skill has no constraints to retarget (fit it with --objects)");
    const ObjectLibrary lib = readObjectLibrary(a.objects);
    const std::string fixed = a.fixed.empty() ? s.fixed : a.fixed, constrained = a.constrained.empty() ? s.constrained : a.constrained;
    std::vector<Constraint> cs = s.constraints;
    auto notes = rebindConstraints(cs, lib, s.fixed, fixed, s.constrained, constrained);
    std::vector<std::string> redundant;
    auto model = nullspaceFromConstraints(cs, InferenceContext{fixed, constrained, s.fixedOffset, s.constrainedOffset, nullptr}, &redundant);
    Json doc = s.document;
    doc["fixed"] = fixed;
    doc["constrained"] = constrained;
    doc["nullspace"] = model->toJson();
    Json cj = Json::array();
    for (const auto& c : cs) cj.push_back(toJson(c));
    doc["constraints"] = cj;
    doc["retargeted"] = {{"from", a.skill}, {"objects", a.objects}, {"rebound", notes}, {"redundant", redundant}};
    emit(a.output, jsonText(doc));
    for (const auto& n : notes) std::cerr << "retarget: " << n << "\n";
    return Done;
}

} // namespace

Action addRetargetCommand(CLI::App& app)
{
    auto a = std::make_shared<RetargetArgs>();
    auto* c = app.add_subcommand("retarget", "Re-bind a skill's constraints to other objects and rebuild its nullspace");
    c->add_option("skill", a->skill, "SKILL.json (with constraints)")->required()->check(CLI::ExistingFile);
    c->add_option("--objects", a->objects, "Object library with the new objects")->required()->check(CLI::ExistingFile);
    c->add_option("--fixed", a->fixed, "The new fixed body (default: the skill's)");
    c->add_option("--constrained", a->constrained, "The new constrained body (default: the skill's)");
    c->add_option("-o,--output", a->output, "Write the retargeted SKILL.json here (default: stdout)");
    return [a] { return runRetarget(*a); };
}

} // namespace nss::cli
