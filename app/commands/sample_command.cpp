// `nullspace-studio sample`: uniform poses from a skill's bounded nullspace, as POSES.csv.
#include "cli_common.h"

#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/skill_file.h"

#include <iostream>
#include <memory>

namespace nss::cli {

std::string formatPoseRow(const Pose& p)
{
    Quat q = p.quat();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return formatNumber(p.t.x()) + ',' + formatNumber(p.t.y()) + ',' + formatNumber(p.t.z()) + ',' + formatNumber(q.x()) +
           ',' + formatNumber(q.y()) + ',' + formatNumber(q.z()) + ',' + formatNumber(q.w()) + '\n';
}

namespace {

struct SampleArgs
{
    std::string skill, output;
    bool fromConstraints = false;
    long count = 0;
    unsigned long long seed = 1;
};

int runSample(const SampleArgs& a)
{
    if (a.count <= 0) throw std::invalid_argument("--count must be positive");
    Skill s = readSkillFile(a.skill);
    const std::unique_ptr<NullspaceModel> rebuilt = a.fromConstraints ? s.nullspaceFromConstraints() : nullptr;
    const NullspaceModel& nullspace = rebuilt ? *rebuilt : *s.nullspace;
    Rng rng(a.seed);
    std::string out = "x,y,z,qx,qy,qz,qw\n";
    out.reserve(out.size() + size_t(a.count) * 120);
    for (long i = 0; i < a.count; ++i) out += formatPoseRow(nullspace.sample(rng));
    emit(a.output, out);
    return Done;
}

} // namespace

Action addSampleCommand(CLI::App& app)
{
    auto a = std::make_shared<SampleArgs>();
    auto* c = app.add_subcommand("sample", "Draw poses uniformly from a skill's nullspace");
    c->add_option("skill", a->skill, "SKILL.json")->required()->check(CLI::ExistingFile);
    c->add_option("--count", a->count, "Number of poses")->required();
    c->add_option("--seed", a->seed, "Random seed (the same seed gives the same poses)");
    c->add_flag("--from-constraints", a->fromConstraints,
                "Use the nullspace the skill's (edited) constraints allow instead of the fitted one");
    c->add_option("-o,--output", a->output, "Write POSES.csv here (default: stdout)");
    return [a] { return runSample(*a); };
}

} // namespace nss::cli
