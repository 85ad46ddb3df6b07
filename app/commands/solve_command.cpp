// `nullspace-studio solve`: poses from a skill's nullspace, placed in the scene, solved for a robot;
// only solutions within joint limits, collision-free and in the nullspace are written.
#include "cli_common.h"
#include "robot_args.h"

#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/skills/robot_setup.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <iostream>
#include <map>
#include <memory>

namespace nss::cli {

std::string formatSolutionRow(const Eigen::VectorXd& q, const Pose& reached)
{
    std::string row;
    for (int k = 0; k < q.size(); ++k) row += formatNumber(q[k]) + ",";
    Quat r = reached.quat();
    if (r.w() < 0) r.coeffs() = -r.coeffs();
    return row + formatNumber(reached.t.x()) + "," + formatNumber(reached.t.y()) + "," + formatNumber(reached.t.z()) + "," +
           formatNumber(r.x()) + "," + formatNumber(r.y()) + "," + formatNumber(r.z()) + "," + formatNumber(r.w()) + "\n";
}

namespace {

struct SolveArgs
{
    RobotArgs robot;
    std::string skill, output;
    long count = 10;
    unsigned long long seed = 1;
    int attempts = 30, searches = 1;
    bool fromConstraints = false;
};

int runSolve(const SolveArgs& a)
{
    if (a.count <= 0) throw std::invalid_argument("--count must be positive");
    Skill skill = readSkillFile(a.skill);
    const std::unique_ptr<NullspaceModel> rebuilt = a.fromConstraints ? skill.nullspaceFromConstraints() : nullptr;
    const NullspaceModel& nullspace = rebuilt ? *rebuilt : *skill.nullspace;
    const Pose fixedPose = fixedPoseOf(a.robot);
    const std::unique_ptr<RobotSetup> robot = loadRobot(a.robot);

    SkillSolveOptions so;
    so.attempts = a.attempts;
    so.searches = a.searches;
    const SkillSolveRun run = solveSkillPoses(robot->chain(), robot->world(), nullspace, fixedPose, a.count, a.seed, so);
    std::string out;
    for (const auto& n : robot->chain().variableNames()) out += n + ",";
    out += "x,y,z,qx,qy,qz,qw\n";
    for (const auto& s : run.solutions) out += formatSolutionRow(s.q, s.reached);
    const long solved = long(run.solutions.size()), bySearch = run.bySearch;
    const auto& reasons = run.rejected;
    if (solved > 0) emit(a.output, out);
    // Sampled poses, steps of the walk ("walk: ...") and searches ("search: ..."), by reason.
    for (const auto& [why, n] : reasons) std::cerr << "rejected " << n << (n == 1 ? " try: " : " tries: ") << why << "\n";
    std::cerr << solved - bySearch << " solved from sampled poses, " << bySearch << " by the nullspace search\n";
    std::cerr << "solved " << solved << " of " << a.count << "\n";
    return solved > 0 ? Done : JobFailed;
}

} // namespace

Action addSolveCommand(CLI::App& app)
{
    auto a = std::make_shared<SolveArgs>();
    auto* c = app.add_subcommand("solve", "Solve a skill's poses for a robot (joint limits, collisions, nullspace)");
    c->add_option("skill", a->skill, "SKILL.json")->required()->check(CLI::ExistingFile);
    addRobotOptions(c, a->robot);
    c->add_option("--count", a->count, "Number of solutions wanted (default 10)");
    c->add_option("--seed", a->seed, "Random seed");
    c->add_option("--attempts", a->attempts, "Sampled poses tried per solution before the search (default 30)");
    c->add_option("--search", a->searches, "Prioritised nullspace searches per solution where the walk over the set and IK onto it fail (default 1; 0: sampling only, no search)");
    c->add_flag("--from-constraints", a->fromConstraints, "Use the nullspace of the skill's (edited) constraints");
    c->add_option("-o,--output", a->output, "Write SOLUTIONS.csv here (default: stdout)");
    return [a] { return runSolve(*a); };
}

} // namespace nss::cli
