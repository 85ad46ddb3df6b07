// `nullspace-studio sequence`: a task as skills in order (the paper's tea making), each step solved for
// the robot starting from the previous step's joints, choosing the feasible pose nearest to them.
#include "cli_common.h"

#include "nss/collision.h"
#include "nss/error.h"
#include "nss/skill_file.h"
#include "nss/skill_solver.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

namespace fs = std::filesystem;

struct SequenceArgs
{
    std::string sequence, output;
    unsigned long long seed = 1;
};

Pose poseField(const Json& j, const char* key, const std::string& file, const std::string& where)
{
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 7)
        throw InputError(file, 0, where + ": '" + key + "' must be [x, y, z, qx, qy, qz, qw]");
    std::string text;
    for (const auto& v : j[key]) {
        if (!v.is_number()) throw InputError(file, 0, where + ": '" + key + "' must hold numbers");
        text += (text.empty() ? "" : ",") + formatNumber(v.get<double>());
    }
    try {
        return parsePose(text, where + "." + key);
    } catch (const std::invalid_argument& e) {
        throw InputError(file, 0, e.what());
    }
}

int runSequence(const SequenceArgs& a)
{
    const Json seq = readJsonFile(a.sequence);
    const fs::path dir = fs::path(a.sequence).parent_path();
    auto pathOf = [&](const Json& j, const char* key) {
        if (!j.contains(key) || !j[key].is_string()) throw InputError(a.sequence, 0, std::string("missing string field '") + key + "'");
        fs::path p(j[key].get<std::string>());
        return (p.is_absolute() ? p : dir / p).string();
    };
    if (!seq.is_object() || !seq.contains("steps") || !seq["steps"].is_array() || seq["steps"].empty())
        throw InputError(a.sequence, 0, "a sequence needs a non-empty 'steps' array");
    UrdfOptions uo;
    for (const auto& p : seq.value("package_paths", Json::array()))
        if (p.is_string()) uo.packagePaths.push_back((dir / p.get<std::string>()).string());
    const RobotModel robot = loadUrdf(pathOf(seq, "robot"), uo);
    const Pose tcp = seq.contains("tcp") ? poseField(seq, "tcp", a.sequence, "sequence") : Pose{};
    std::string base, tip;
    for (auto [key, dst] : {std::pair{"base", &base}, std::pair{"tip", &tip}}) {
        if (!seq.contains(key) || !seq[key].is_string()) throw InputError(a.sequence, 0, std::string("missing string field '") + key + "'");
        *dst = seq[key].get<std::string>();
    }
    const KinematicChain chain = makeChain(robot, base, tip, tcp);
    const std::vector<SceneObject> scene = seq.contains("scene") ? readScene(pathOf(seq, "scene")) : std::vector<SceneObject>{};
    const CollisionWorld world(chain, scene);

    Rng rng(a.seed);
    Eigen::VectorXd q = chain.midpoint();
    std::string out = "step,name,";
    for (const auto& n : chain.variableNames()) out += n + ",";
    out += "x,y,z,qx,qy,qz,qw\n";
    SkillSolveOptions so;
    so.candidates = 5;  // least motion: the nearest of five feasible poses
    for (size_t i = 0; i < seq["steps"].size(); ++i) {
        const Json& step = seq["steps"][i];
        const std::string where = "steps[" + std::to_string(i) + "]";
        const std::string name = step.value("name", where);
        Skill skill = readSkillFile(pathOf(step, "skill"));
        const Pose fixedPose = poseField(step, "fixed_pose", a.sequence, where);
        // A step may hold an object: its constrained frame (the bottle, the spoon's tip) in the tip link.
        std::unique_ptr<KinematicChain> held;
        std::unique_ptr<CollisionWorld> heldWorld;
        if (step.contains("tcp")) {
            held = std::make_unique<KinematicChain>(makeChain(robot, base, tip, tcp * poseField(step, "tcp", a.sequence, where)));
            heldWorld = std::make_unique<CollisionWorld>(*held, scene);
        }
        const KinematicChain& stepChain = held ? *held : chain;
        SkillSolution s = solveSkillPose(stepChain, heldWorld ? *heldWorld : world, *skill.nullspace, fixedPose, q, rng, so);
        if (!s.solved) {
            std::string why;
            for (const auto& [reason, n] : s.rejected) why += (why.empty() ? "" : "; ") + reason + " (" + std::to_string(n) + ")";
            throw JobError("step " + std::to_string(i + 1) + " (" + name + ") has no solution: " + why);
        }
        std::cerr << "step " << i + 1 << " (" << name << "): joints moved " << formatNumber((s.q - q).norm()) << " rad\n";
        q = s.q;
        out += std::to_string(i + 1) + "," + name + "," + formatSolutionRow(s.q, s.reached);
    }
    emit(a.output, out);
    std::cerr << "solved " << seq["steps"].size() << " of " << seq["steps"].size() << " steps\n";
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
