// `nullspace-studio sequence`: a task as skills in order (the paper's tea making), each step solved for
// the robot starting from the previous step's joints, choosing the feasible pose nearest to them.
#include "cli_common.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/skills/task_sequence.h"

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct SequenceArgs
{
    std::string sequence, output;
    unsigned long long seed = 1;
};

int runSequence(const SequenceArgs& a)
{
    const TaskSequence task = readTaskSequence(a.sequence);
    UrdfOptions uo;
    uo.packagePaths = task.packagePaths;
    const RobotModel robot = loadUrdf(task.robotFile, uo);
    const KinematicChain chain = makeChain(robot, task.base, task.tip, task.tcp);
    TaskSolveOptions options;
    options.seed = a.seed;
    const std::vector<TaskStepResult> plan = solveTaskSequence(task, robot, options);
    std::string out = "step,name,";
    for (const auto& n : chain.variableNames()) out += n + ",";
    out += "x,y,z,qx,qy,qz,qw\n";
    for (size_t i = 0; i < plan.size(); ++i) {
        const TaskStepResult& r = plan[i];
        const std::string& name = task.steps[i].name;
        if (!r.solved) {
            std::string why;
            for (const auto& [reason, n] : r.rejected) why += (why.empty() ? "" : "; ") + reason + " (" + std::to_string(n) + ")";
            throw JobError("step " + std::to_string(i + 1) + " (" + name + ") has no solution: " + why);
        }
        std::cerr << "step " << i + 1 << " (" << name << "): joints moved " << formatNumber(r.motion) << " rad\n";
        out += std::to_string(i + 1) + "," + name + "," + formatSolutionRow(r.q, r.reached);
    }
    emit(a.output, out);
    std::cerr << "solved " << plan.size() << " of " << task.steps.size() << " steps\n";
    return Done;
}

} // namespace

Action addSequenceCommand(CLI::App& app)
{
    auto a = std::make_shared<SequenceArgs>();
    auto* c = app.add_subcommand("sequence", "Solve a skill sequence for a robot, each step from the previous one");
    c->add_option("sequence", a->sequence, "SEQUENCE.json: robot, base, tip, [tcp], [scene], steps [{name, skill, fixed_pose, [tcp: a held object in the hand frame]}]")
        ->required()->check(CLI::ExistingFile);
    c->add_option("--seed", a->seed, "Random seed");
    c->add_option("-o,--output", a->output, "Write the plan (CSV, one row per step) here (default: stdout)");
    return [a] { return runSequence(*a); };
}

} // namespace nss::cli
