// `nullspace-studio export`: a skill in a form robot software reads (INTERFACES.md, export). URDF: the
// nullspace as virtual joints, exact or refused with exit 1; TSR and MoveIt constraints: exact where the
// format holds the model, else an outer approximation that says so, with its largest error.
#include "cli_common.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/skill_file.h"

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct ExportArgs
{
    std::string skill, format, fixedFrame, constrainedFrame, output;
    bool fromConstraints = false;
};

int runExport(const ExportArgs& a)
{
    Skill s = readSkillFile(a.skill);
    const std::unique_ptr<NullspaceModel> rebuilt = a.fromConstraints ? s.nullspaceFromConstraints() : nullptr;
    const NullspaceModel& nullspace = rebuilt ? *rebuilt : *s.nullspace;
    ExportLinks o;
    o.fixedLink = a.fixedFrame.empty() ? s.fixed : a.fixedFrame;
    o.constrainedLink = a.constrainedFrame.empty() ? s.constrained : a.constrainedFrame;
    if (a.format == "urdf") {
        const ExportSummary e = skillUrdf(nullspace, o);
        emit(a.output, e.text);
        std::cerr << "exported the " << nullspace.name() << " nullspace as " << e.joints << " joint" << (e.joints == 1 ? "" : "s")
                  << (e.mimics ? " and " + std::to_string(e.mimics) + " mimic joint" + (e.mimics == 1 ? "" : "s") : std::string())
                  << " from link '" << o.fixedLink << "' to link '" << o.constrainedLink << "' (exact)\n";
        return Done;
    }
    const ExportSummary e = a.format == "tsr" ? skillTsr(nullspace, o) : skillMoveItConstraints(nullspace, o);
    emit(a.output, e.text);
    std::cerr << "exported the " << nullspace.name() << " nullspace as " << (a.format == "tsr" ? "a Task Space Region" : "MoveIt constraints")
              << ": ";
    if (e.exact) std::cerr << "exact\n";
    else
        std::cerr << "outer approximation, largest error " << formatNumber(e.errorM) << " m and " << formatNumber(e.errorRad)
                  << " rad (poses it allows that the skill does not); it holds " << formatNumber(100 * e.coverage)
                  << "% of the skill's samples\n";
    return Done;
}

} // namespace

Action addExportCommand(CLI::App& app)
{
    auto a = std::make_shared<ExportArgs>();
    auto* c = app.add_subcommand("export", "Write a skill as robot software reads it: URDF joints, a TSR, MoveIt constraints");
    c->add_option("skill", a->skill, "SKILL.json")->required()->check(CLI::ExistingFile);
    c->add_option("--format", a->format,
                  "urdf: the nullspace as a chain of virtual joints (exact, or refused); tsr: a Task Space Region (JSON); "
                  "moveit: moveit_msgs/Constraints (YAML); the last two exact or an outer approximation that says so")
        ->required()
        ->check(CLI::IsMember({"urdf", "tsr", "moveit"}));
    c->add_option("--fixed-frame", a->fixedFrame, "Name of the fixed frame's link (default: the skill's fixed frame)");
    c->add_option("--constrained-frame", a->constrainedFrame,
                  "Name of the constrained frame's link (default: the skill's constrained frame)");
    c->add_flag("--from-constraints", a->fromConstraints,
                "Export the nullspace the skill's (edited) constraints allow instead of the fitted one");
    c->add_option("-o,--output", a->output, "Write the file here (default: stdout)");
    return [a] { return runExport(*a); };
}

} // namespace nss::cli
