// `nullspace-studio reach`: poses drawn over a skill's nullspace, each reached by the robot or not and why;
// with --place, the placement of the fixed object where it reaches the most.
#include "cli_common.h"
#include "robot_args.h"

#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/skills/reach_map.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct ReachArgs
{
    RobotArgs robot;
    std::string skill, output, place;
    long count = 2000;
    unsigned long long seed = 1;
    int threads = 0;
    bool json = false, fromConstraints = false, noCollisions = false;
};

// A CSV field as RFC 4180 has it: quoted when it holds a comma, a quote or a line end.
std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string reachCsv(const ReachMap& map, const std::vector<std::string>& joints)
{
    std::string out = "x,y,z,qx,qy,qz,qw,reachable,why";
    for (const auto& n : joints) out += "," + n;
    out += "\n";
    for (const ReachPoint& p : map.points) {
        std::string row = formatPoseRow(p.pose);
        row.pop_back();  // its line end
        row += p.verdict == Reach::Reached ? ",1," : ",0,";
        row += csvField(p.why);
        for (size_t k = 0; k < joints.size(); ++k) row += "," + (p.q.size() ? formatNumber(p.q[Eigen::Index(k)]) : std::string());
        out += row + "\n";
    }
    return out;
}

// The share as `reach` prints it: sharePercent's tenth of a percent.
std::string percent(double share)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", sharePercent(share));
    return text;
}

std::string poseText(const Pose& p)
{
    std::string row = formatPoseRow(p);
    row.pop_back();
    return row;
}

int runReach(const ReachArgs& a)
{
    if (a.count <= 0) throw std::invalid_argument("--count must be positive");
    if (a.threads < 0) throw std::invalid_argument("--threads must not be negative");
    PlacementOptions where;
    if (!a.place.empty()) {
        const std::vector<double> r = parseNumbers(a.place, 4, "--place");
        where.x0 = r[0];
        where.y0 = r[1];
        where.x1 = r[2];
        where.y1 = r[3];
        if (where.x1 < where.x0 || where.y1 < where.y0) throw std::invalid_argument("--place must be X0,Y0,X1,Y1 with X0 <= X1 and Y0 <= Y1");
    }
    Skill skill = readSkillFile(a.skill);
    const std::unique_ptr<NullspaceModel> rebuilt = a.fromConstraints ? skill.nullspaceFromConstraints() : nullptr;
    const NullspaceModel& nullspace = rebuilt ? *rebuilt : *skill.nullspace;
    const Pose fixedPose = fixedPoseOf(a.robot);
    const std::unique_ptr<RobotSetup> robot = loadRobot(a.robot);
    ReachOptions o;
    o.count = a.count;
    o.seed = a.seed;
    o.threads = a.threads;
    o.collisions = !a.noCollisions;
    const ReachMap map = reachMap(robot->chain(), robot->world(), nullspace, fixedPose, o);
    if (!a.output.empty()) emit(a.output, reachCsv(map, robot->chain().variableNames()));
    std::optional<Placement> best;
    if (!a.place.empty()) best = bestPlacement(robot->chain(), robot->world(), nullspace, fixedPose, where, o);
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", map.seconds);
    if (a.json) {
        Json j = {{"reachable", map.reached()}, {"count", long(map.points.size())}, {"share", sharePercent(map.share())},
                  {"seconds", std::stod(seconds)}, {"why", map.why()}, {"verdicts", map.verdicts()}};
        if (best)
            j["best_placement"] = {{"pose", poseText(best->fixedPose)}, {"share", sharePercent(best->share)},
                                   {"placements_tried", best->placementsTried}, {"seconds", best->seconds}};
        std::cout << j.dump() << "\n";
    } else {
        for (const auto& [why, n] : map.why()) std::cerr << n << (n == 1 ? " pose: " : " poses: ") << why << "\n";
        std::cout << "reachable " << map.reached() << " of " << map.points.size() << " (" << percent(map.share()) << "%) in " << seconds
                  << " s\n";
        if (best)
            std::cout << "best placement " << poseText(best->fixedPose) << ": " << percent(best->share) << "%\n";
    }
    return Done;
}

} // namespace

Action addReachCommand(CLI::App& app)
{
    auto a = std::make_shared<ReachArgs>();
    auto* c = app.add_subcommand("reach", "Which poses of a skill a robot reaches where the object stands, and why not; --place: where it reaches most");
    c->add_option("skill", a->skill, "SKILL.json")->required()->check(CLI::ExistingFile);
    addRobotOptions(c, a->robot);
    c->add_option("--count", a->count, "Poses drawn over the nullspace (default 2000)");
    c->add_option("--seed", a->seed, "Random seed (the same draw as sample's)");
    c->add_option("--place", a->place,
                  "X0,Y0,X1,Y1: also search the fixed object's position over this rectangle of the base frame's x-y plane (and its "
                  "turn about z) for where the robot reaches the largest share");
    c->add_option("--threads", a->threads, "Threads (default 0: one per core)");
    c->add_flag("--no-collisions", a->noCollisions, "IK within the joint limits alone, no collision checks");
    c->add_flag("--from-constraints", a->fromConstraints, "Use the nullspace of the skill's (edited) constraints");
    c->add_option("-o,--output", a->output, "Write REACH.csv here: each pose, reachable (1/0), why not, the joints where reached");
    c->add_flag("--json", a->json, "Print {\"reachable\", \"count\", \"share\" (percent), \"seconds\", \"why\"} as JSON");
    return [a] { return runReach(*a); };
}

} // namespace nss::cli
