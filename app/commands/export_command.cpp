// `nullspace-studio export`: a skill in a form robot software reads (INTERFACES.md, export). URDF: the
// nullspace as virtual joints, exact or refused with exit 1; TSR and MoveIt constraints: exact where the
// format holds the model, else an outer approximation that says so, with its largest error.
#include "cli_common.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct ExportArgs
{
    std::string skill, format, fixedFrame, constrainedFrame, output, attach, tip, tcp;
    std::vector<std::string> packagePaths;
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
    if (!a.attach.empty() && a.format != "urdf") throw std::invalid_argument("--attach goes with --format urdf");
    if (!a.attach.empty() != !a.tip.empty()) throw std::invalid_argument("--attach and --tip go together");
    if (!a.tcp.empty() && a.attach.empty()) throw std::invalid_argument("--tcp goes with --attach");
    if (!a.attach.empty()) {
        UrdfOptions uo;
        uo.packagePaths = a.packagePaths;
        const ExportSummary e = skillUrdfAttached(nullspace, o, a.attach, a.tip, a.tcp.empty() ? Pose{} : parsePose(a.tcp, "--tcp"), uo);
        emit(a.output, e.text);
        std::cerr << "attached the " << nullspace.name() << " nullspace to " << a.attach << " after link '" << a.tip << "': " << e.joints
                  << " joint" << (e.joints == 1 ? "" : "s")
                  << (e.mimics ? " and " + std::to_string(e.mimics) + " mimic joint" + (e.mimics == 1 ? "" : "s") : std::string())
                  << " reversed, one chain from the robot's root to link '" << o.fixedLink << "' (exact)\n";
        return Done;
    }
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
    c->add_option("--attach", a->attach,
                  "urdf: ROBOT.urdf, written whole with the skill's chain appended reversed after --tip: one chain from its "
                  "root to a link named after the fixed frame, for a serial IK given the object's pose")
        ->check(CLI::ExistingFile);
    c->add_option("--tip", a->tip, "With --attach: the robot's link the skill's constrained frame rides on");
    c->add_option("--tcp", a->tcp, "With --attach: x,y,z,qx,qy,qz,qw, the constrained frame in the tip link (default identity)");
    c->add_option("--package-path", a->packagePaths, "With --attach: where package://NAME/... URIs resolve (DIR/NAME/...)");
    c->add_option("-o,--output", a->output, "Write the file here (default: stdout)");
    return [a] { return runExport(*a); };
}

} // namespace nss::cli
