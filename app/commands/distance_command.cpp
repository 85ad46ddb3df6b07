// `nullspace-studio distance`: how far each pose of POSES.csv is from a skill's bounded nullspace.
#include "cli_common.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/skill_file.h"

#include <fstream>
#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct DistanceArgs
{
    std::string skill, poses, output;
    bool fromConstraints = false;
};

std::vector<Pose> readPoses(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open");
    std::string line;
    long lineNo = 0;
    std::vector<Pose> poses;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        if (!header) {
            if (line != "x,y,z,qx,qy,qz,qw") throw InputError(path, lineNo, "expected the header x,y,z,qx,qy,qz,qw");
            header = true;
            continue;
        }
        try {
            poses.push_back(parsePose(line, "pose"));
        } catch (const std::invalid_argument& e) {
            throw InputError(path, lineNo, e.what());
        }
    }
    if (!header) throw InputError(path, lineNo, "empty file: expected the header x,y,z,qx,qy,qz,qw");
    return poses;
}

int runDistance(const DistanceArgs& a)
{
    Skill s = readSkillFile(a.skill);
    const std::unique_ptr<NullspaceModel> rebuilt = a.fromConstraints ? s.nullspaceFromConstraints() : nullptr;
    const NullspaceModel& nullspace = rebuilt ? *rebuilt : *s.nullspace;
    std::vector<Pose> poses = readPoses(a.poses);
    std::string out = "translation_m,rotation_rad\n";
    for (const auto& p : poses) {
        PoseResidual r = nullspace.residual(p, true);
        out += formatNumber(r.translation) + ',' + formatNumber(r.rotation) + '\n';
    }
    emit(a.output, out);
    return Done;
}

} // namespace

Action addDistanceCommand(CLI::App& app)
{
    auto a = std::make_shared<DistanceArgs>();
    auto* c = app.add_subcommand("distance", "Distance of poses from a skill's nullspace (bounds included)");
    c->add_option("skill", a->skill, "SKILL.json")->required()->check(CLI::ExistingFile);
    c->add_option("poses", a->poses, "POSES.csv (header x,y,z,qx,qy,qz,qw)")->required()->check(CLI::ExistingFile);
    c->add_flag("--from-constraints", a->fromConstraints,
                "Use the nullspace the skill's (edited) constraints allow instead of the fitted one");
    c->add_option("-o,--output", a->output, "Write OUT.csv here (default: stdout)");
    return [a] { return runDistance(*a); };
}

} // namespace nss::cli
