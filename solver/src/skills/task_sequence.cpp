// Task sequences: reading SEQUENCE.json and solving its steps in order.
#include "nullspace_studio/skills/task_sequence.h"

#include "nullspace_studio/skills/priority_solver.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <cmath>
#include <filesystem>

namespace nss {
namespace {

namespace fs = std::filesystem;

class SequenceReader
{
public:
    explicit SequenceReader(const std::string& path) : mPath(path), mDir(fs::path(path).parent_path()) {}

    TaskSequence read()
    {
        const Json seq = readJsonFile(mPath);
        TaskSequence t;
        t.file = mPath;
        if (!seq.is_object()) fail({}, "a sequence must be a JSON object");
        if (!seq.contains("steps") || !seq["steps"].is_array() || seq["steps"].empty())
            fail({}, "a sequence needs a non-empty 'steps' array");
        t.robotFile = pathOf(seq, "robot", {});
        t.base = text(seq, "base", {});
        t.tip = text(seq, "tip", {});
        if (seq.contains("package_paths")) {
            if (!seq["package_paths"].is_array()) fail({"package_paths"}, "'package_paths' must be an array of folders");
            for (const auto& p : seq["package_paths"]) {
                if (!p.is_string()) fail({"package_paths"}, "'package_paths' must be an array of folders");
                t.packagePaths.push_back((mDir / p.get<std::string>()).string());
            }
        }
        if (seq.contains("tcp")) t.tcp = pose(seq, "tcp", {});
        if (seq.contains("scene")) t.scene = readScene(pathOf(seq, "scene", {}));
        if (seq.contains("objects")) t.objects = std::make_shared<const ObjectLibrary>(readObjectLibrary(pathOf(seq, "objects", {})));
        if (seq.contains("hand")) t.handBody = text(seq, "hand", {});
        for (size_t i = 0; i < seq["steps"].size(); ++i) {
            const Json& s = seq["steps"][i];
            const std::vector<JsonStep> at = {"steps", i};
            if (!s.is_object()) fail(at, "a step must be an object");
            TaskStep step;
            step.name = s.contains("name") && s["name"].is_string() ? s["name"].get<std::string>() : "step " + std::to_string(i + 1);
            step.skillFile = pathOf(s, "skill", at);
            Skill skill = readSkillFile(step.skillFile);
            step.skill = std::shared_ptr<const NullspaceModel>(skill.nullspace.release());
            step.fixedBody = skill.fixed;
            step.constrainedBody = skill.constrained;
            step.fixedOffset = skill.fixedOffset;
            step.constrainedOffset = skill.constrainedOffset;
            step.fixedPose = pose(s, "fixed_pose", at);
            if (s.contains("tcp")) step.held = pose(s, "tcp", at);
            t.steps.push_back(std::move(step));
        }
        return t;
    }

private:
    [[noreturn]] void fail(std::vector<JsonStep> at, const std::string& what) const
    {
        throw InputError(mPath, at.empty() ? 0 : jsonFileLine(mPath, at), what);
    }
    std::string text(const Json& j, const char* key, std::vector<JsonStep> at) const
    {
        at.emplace_back(key);
        if (!j.contains(key) || !j[key].is_string()) fail(at, std::string("missing string field '") + key + "'");
        return j[key].get<std::string>();
    }
    std::string pathOf(const Json& j, const char* key, const std::vector<JsonStep>& at) const
    {
        const fs::path p(text(j, key, at));
        return (p.is_absolute() ? p : mDir / p).string();
    }
    Pose pose(const Json& j, const char* key, std::vector<JsonStep> at) const
    {
        at.emplace_back(key);
        if (!j.contains(key)) fail(at, std::string("missing field '") + key + "' ([x, y, z, qx, qy, qz, qw])");
        try {
            return poseValue(j[key], key);
        } catch (const JsonFieldError& e) {
            fail(at, e.what());
        }
    }

    std::string mPath;
    fs::path mDir;
};

} // namespace

TaskSequence readTaskSequence(const std::string& path) { return SequenceReader(path).read(); }

KinematicChain stepChain(const TaskSequence& task, const RobotModel& robot, const TaskStep& step)
{
    return makeChain(robot, task.base, task.tip, task.tcp * step.held);
}

std::vector<TaskStepResult> solveTaskSequence(const TaskSequence& task, const RobotModel& robot, const TaskSolveOptions& options)
{
    std::vector<TaskStepResult> out;
    Rng rng(options.seed);
    Eigen::VectorXd q = makeChain(robot, task.base, task.tip, task.tcp).midpoint();
    SkillSolveOptions so;
    so.candidates = options.candidates;
    so.attempts = options.attempts;
    so.searches = 0;  // the prioritised fallback below is this sequence's search, from the last joints
    for (const auto& step : task.steps) {
        if (options.cancel && options.cancel->load()) break;
        const KinematicChain chain = stepChain(task, robot, step);
        const CollisionWorld world(chain, task.scene);
        SkillSolution s = solveSkillPose(chain, world, *step.skill, step.fixedPose, q, rng, so);
        if (!s.solved) {
            // Where little of the nullspace is reachable, random poses rarely land in it: the prioritised
            // solve goes from the last joints to the nearest feasible pose of the set instead.
            PrioritySolveOptions po;
            po.sampledStarts = options.fallbackStarts;
            po.timeoutMs = options.fallbackMs;
            const PrioritySolution p = solvePrioritised(chain, world, *step.skill, step.fixedPose, q, rng, po);
            if (p.solved) {
                s.solved = true;
                s.q = p.q;
                s.reached = p.reached;
            }
        }
        TaskStepResult r;
        r.solved = s.solved;
        r.q = s.solved ? s.q : q;
        r.reached = s.reached;
        r.motion = (r.q - q).norm();
        r.reason = s.solved ? std::string() : mostFrequentRejection(s);
        r.rejected = s.rejected;
        q = r.q;
        out.push_back(std::move(r));
        if (options.progress) options.progress(out.size());
        if (!s.solved && options.stopAtFailure) break;
    }
    return out;
}

} // namespace nss
