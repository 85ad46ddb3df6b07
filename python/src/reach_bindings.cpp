#include "reach_bindings.h"

#include "skill_bindings.h"

#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/skills/reach_map.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <optional>

namespace nss::python {

RobotSetupOptions robotSetupOptions(const std::filesystem::path& robot, const std::string& base, const std::string& tip,
                                    const py::object& tcp, const std::vector<std::string>& packagePaths, const std::string& srdf,
                                    const std::string& scene)
{
    requireFile(robot);
    if (!srdf.empty()) requireFile(srdf);
    if (!scene.empty()) requireFile(scene);
    RobotSetupOptions o;
    o.urdf = robot.string();
    o.srdf = srdf;
    o.base = base;
    o.tip = tip;
    o.packagePaths = packagePaths;
    if (!tcp.is_none()) o.tcp = poseFromSequence(tcp, "tcp");
    if (!scene.empty()) o.scene = readScene(scene);
    return o;
}

namespace {

// What Skill.reach found: each pose drawn, whether the robot reaches it and why not, its joints.
struct ReachResult
{
    std::vector<std::string> jointNames;
    ReachMap map;
    std::optional<Placement> best;
};

ReachResult reach(const Skill& skill, const std::filesystem::path& robot, const std::string& base, const std::string& tip,
                  const py::object& fixedPose, long count, unsigned long long seed, const py::object& tcp,
                  const std::vector<std::string>& packagePaths, const std::string& srdf, const std::string& scene, const py::object& place,
                  int threads, bool collisions, bool useConstraints)
{
    if (count <= 0) throw py::value_error("count must be positive");
    if (threads < 0) throw py::value_error("threads must not be negative");
    std::optional<PlacementOptions> where;
    if (!place.is_none()) {
        const auto r = place.cast<std::vector<double>>();
        if (r.size() != 4 || !(r[2] >= r[0]) || !(r[3] >= r[1]))
            throw py::value_error("place must be (x0, y0, x1, y1) with x0 <= x1 and y0 <= y1");
        where.emplace();
        where->x0 = r[0];
        where->y0 = r[1];
        where->x1 = r[2];
        where->y1 = r[3];
    }
    const RobotSetupOptions ro = robotSetupOptions(robot, base, tip, tcp, packagePaths, srdf, scene);
    const Pose fixed = poseFromSequence(fixedPose, "fixed_pose");
    ReachResult out;
    try {
        py::gil_scoped_release free;
        const std::unique_ptr<NullspaceModel> rebuilt = useConstraints ? skill.nullspaceFromConstraints() : nullptr;
        const NullspaceModel& nullspace = rebuilt ? *rebuilt : *skill.nullspace;
        const RobotSetup setup(ro);
        ReachOptions o;
        o.count = count;
        o.seed = seed;
        o.threads = threads;
        o.collisions = collisions;
        o.keepGoing = untilInterrupted();  // Ctrl+C stops it within a few milliseconds
        out.map = reachMap(setup.chain(), setup.world(), nullspace, fixed, o);
        if (where) out.best = bestPlacement(setup.chain(), setup.world(), nullspace, fixed, *where, o);
        out.jointNames = setup.chain().variableNames();
    } catch (const Cancelled&) {
        raisePending();
    }
    return out;
}

} // namespace

void bindReach(py::module_& m)
{
    py::class_<ReachResult>(m, "Reach", "What Skill.reach found: each pose drawn over the nullspace, reached by the robot or why not.")
        .def_property_readonly("poses", [](const ReachResult& r) {
            std::vector<Pose> poses;
            for (const auto& p : r.map.points) poses.push_back(p.pose);
            return posesToArray(poses);
        }, "The poses drawn (the constrained frame in the fixed frame), an array (n, 7): `sample`'s draw of the seed.")
        .def_property_readonly("reachable", [](const ReachResult& r) {
            Array out(py::ssize_t(r.map.points.size()));
            for (size_t i = 0; i < r.map.points.size(); ++i) out.mutable_at(py::ssize_t(i)) = r.map.points[i].verdict == Reach::Reached;
            return out.attr("astype")("bool");
        }, "An array (n,) of bool: joint values within the limits, collision-free, reach the pose.")
        .def_property_readonly("verdict", [](const ReachResult& r) {
            std::vector<std::string> out;
            for (const auto& p : r.map.points) out.push_back(reachName(p.verdict));
            return out;
        }, "Each pose's verdict: 'reached', 'out of reach', 'joint limits' or 'collision'.")
        .def_property_readonly("why", [](const ReachResult& r) {
            std::vector<std::string> out;
            for (const auto& p : r.map.points) out.push_back(p.why);
            return out;
        }, "Why each pose is not reached ('' where it is), as REACH.csv's why column.")
        .def_property_readonly("joints", [](const ReachResult& r) {
            const size_t n = r.map.points.size(), dof = r.jointNames.size();
            Array out({py::ssize_t(n), py::ssize_t(dof)});
            double* d = out.mutable_data();
            for (size_t i = 0; i < n; ++i)
                for (size_t k = 0; k < dof; ++k) {
                    const auto& q = r.map.points[i].q;
                    d[i * dof + k] = q.size() ? q[Eigen::Index(k)] : NAN;
                }
            return out;
        }, "An array (n, joints) of joint values (radians, metres) where reached, NaN elsewhere.")
        .def_readonly("joint_names", &ReachResult::jointNames)
        .def_property_readonly("reached", [](const ReachResult& r) { return r.map.reached(); }, "How many poses are reached.")
        .def_property_readonly("count", [](const ReachResult& r) { return r.map.points.size(); }, "How many poses were drawn.")
        .def_property_readonly("share", [](const ReachResult& r) { return sharePercent(r.map.share()); },
                               "The share of the poses reached, in percent (as `reach --json`).")
        .def_property_readonly("seconds", [](const ReachResult& r) { return r.map.seconds; })
        .def_property_readonly("reasons", [](const ReachResult& r) { return r.map.why(); }, "Why poses are not reached, counted.")
        .def_property_readonly("verdicts", [](const ReachResult& r) { return r.map.verdicts(); }, "The verdicts, counted.")
        .def_property_readonly("best_placement", [](const ReachResult& r) -> py::object {
            if (!r.best) return py::none();
            return posesToArray({r.best->fixedPose})[py::int_(0)];
        }, "With place: the fixed frame's pose (7,) in the base frame where the robot reaches the most; else None.")
        .def_property_readonly("best_share", [](const ReachResult& r) -> py::object {
            if (!r.best) return py::none();
            return py::float_(sharePercent(r.best->share));
        }, "With place: the share reached there, in percent; else None.")
        .def("__len__", [](const ReachResult& r) { return r.map.points.size(); })
        .def("__repr__", [](const ReachResult& r) {
            char text[120];
            std::snprintf(text, sizeof text, "<nullspace_studio.Reach %ld of %zu poses reached (%.1f%%)>", r.map.reached(), r.map.points.size(),
                          sharePercent(r.map.share()));
            return std::string(text);
        });
    auto skill = py::reinterpret_borrow<py::class_<Skill, SkillPtr>>(m.attr("Skill"));
    skill.def("reach", &reach, py::arg("robot"), py::arg("base"), py::arg("tip"), py::arg("fixed_pose"), py::arg("count") = 2000,
              py::arg("seed") = 1, py::arg("tcp") = py::none(), py::arg("package_paths") = std::vector<std::string>{}, py::arg("srdf") = "",
              py::arg("scene") = "", py::arg("place") = py::none(), py::arg("threads") = 0, py::arg("collisions") = true,
              py::arg("from_constraints") = false,
              "Which of `count` poses drawn over the nullspace the robot reaches where the fixed frame stands, and why not, as "
              "`nullspace-studio reach`: robot a URDF, base and tip links, fixed_pose (x, y, z, qx, qy, qz, qw: the fixed frame in the "
              "base link), tcp, package_paths, srdf, scene as for solve; place (x0, y0, x1, y1): also search the fixed frame's "
              "position over that rectangle of the base's x-y plane and its turn about z for the largest share; threads (0: every "
              "core). The same seed gives the same verdicts as the command. Returns a Reach.");
}

} // namespace nss::python
