// The module nullspace_studio._core: takes, fitting and robot solving (INTERFACES.md, Python), over the same
// library calls as the commands, so that the same inputs and seed give the same results.
#include "conversions.h"
#include "reach_bindings.h"
#include "skill_bindings.h"

#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/io/take_io.h"
#include "nullspace_studio/skills/robot_setup.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <cmath>
#include <cstring>
#include <memory>

namespace nss::python {
namespace {

using TakePtr = std::shared_ptr<Recording>;

Array bodyPoses(const Recording& r, const std::string& name)
{
    const BodyTrack* b = r.body(name);
    if (!b) throw py::key_error("no rigid body '" + name + "' in " + r.file);
    Array out({py::ssize_t(r.frameCount()), py::ssize_t(7)});
    double* d = out.mutable_data();
    for (size_t i = 0; i < r.frameCount(); ++i) {
        const double* q = &b->data[7 * i];  // qx qy qz qw x y z
        const double row[7] = {q[4], q[5], q[6], q[0], q[1], q[2], q[3]};
        std::copy(row, row + 7, d + 7 * i);
    }
    return out;
}

Array markerPositions(const Recording& r, const std::string& name)
{
    for (const auto& m : r.markers)
        if (m.name == name) {
            Array out({py::ssize_t(r.frameCount()), py::ssize_t(3)});
            std::copy(m.xyz.begin(), m.xyz.end(), out.mutable_data());
            return out;
        }
    throw py::key_error("no marker '" + name + "' in " + r.file);
}

template <class T>
py::bytes rawBytes(const std::vector<T>& v)
{
    return py::bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
std::vector<T> fromBytes(const py::handle& b)
{
    const std::string raw = b.cast<std::string>();
    if (raw.size() % sizeof(T)) throw py::value_error("not a pickled nullspace_studio.Take");
    std::vector<T> v(raw.size() / sizeof(T));
    std::memcpy(v.data(), raw.data(), raw.size());
    return v;
}

py::tuple takeState(const Recording& r)
{
    py::list bodies, markers;
    for (const auto& b : r.bodies) bodies.append(py::make_tuple(b.name, b.id, b.type, rawBytes(b.data)));
    for (const auto& k : r.markers) markers.append(py::make_tuple(k.name, k.id, k.type, rawBytes(k.xyz)));
    return py::make_tuple(1, r.file, r.format, r.header, r.frameRate, rawBytes(r.frames), rawBytes(r.times), rawBytes(r.lines), bodies,
                          markers, r.warnings);
}

TakePtr takeFromState(const py::tuple& t)
{
    if (t.size() != 11 || t[0].cast<int>() != 1) throw py::value_error("not a pickled nullspace_studio.Take");
    auto r = std::make_shared<Recording>();
    r->file = t[1].cast<std::string>();
    r->format = t[2].cast<std::string>();
    r->header = t[3].cast<std::map<std::string, std::string>>();
    r->frameRate = t[4].cast<double>();
    r->frames = fromBytes<int64_t>(t[5]);
    r->times = fromBytes<double>(t[6]);
    r->lines = fromBytes<long>(t[7]);
    for (const auto& b : t[8].cast<py::list>()) {
        const auto v = b.cast<py::tuple>();
        r->bodies.push_back({v[0].cast<std::string>(), v[1].cast<std::string>(), v[2].cast<std::string>(), fromBytes<double>(v[3])});
    }
    for (const auto& k : t[9].cast<py::list>()) {
        const auto v = k.cast<py::tuple>();
        r->markers.push_back({v[0].cast<std::string>(), v[1].cast<std::string>(), v[2].cast<std::string>(), fromBytes<double>(v[3])});
    }
    r->warnings = t[10].cast<std::vector<std::string>>();
    return r;
}

void bindTake(py::module_& m)
{
    py::class_<Recording, TakePtr>(m, "Take", "A motion-capture take (Motive CSV or C3D): rigid bodies and markers over frames.")
        .def_property_readonly("path", [](const Recording& r) { return r.file; })
        .def_property_readonly("format", [](const Recording& r) { return r.format; }, "'motive-csv' or 'c3d'.")
        .def_property_readonly("frame_rate", [](const Recording& r) { return r.frameRate; }, "Frames per second.")
        .def_property_readonly("frame_count", &Recording::frameCount)
        .def_property_readonly("frames", [](const Recording& r) { return py::array_t<int64_t>(py::ssize_t(r.frames.size()), r.frames.data()); },
                               "The take's frame numbers.")
        .def_property_readonly("times", [](const Recording& r) { return py::array_t<double>(py::ssize_t(r.times.size()), r.times.data()); },
                               "Seconds of each frame.")
        .def_property_readonly("bodies", [](const Recording& r) { std::vector<std::string> n; for (const auto& b : r.bodies) n.push_back(b.name); return n; })
        .def_property_readonly("markers", [](const Recording& r) { std::vector<std::string> n; for (const auto& k : r.markers) n.push_back(k.name); return n; })
        .def_property_readonly("warnings", [](const Recording& r) { return r.warnings; })
        .def("body", &bodyPoses, py::arg("name"),
             "The body's poses, an array (frames, 7) of x, y, z, qx, qy, qz, qw in metres; rows of NaN where it is not tracked.")
        .def("marker", &markerPositions, py::arg("name"), "The marker's positions, an array (frames, 3) in metres; NaN where missing.")
        // Pickled and copied whole (the tracks as raw bytes), so a Take crosses to multiprocessing's workers.
        .def(py::pickle(&takeState, &takeFromState))
        .def("__copy__", [](const Recording& r) { return std::make_shared<Recording>(r); })
        .def("__deepcopy__", [](const Recording& r, const py::dict&) { return std::make_shared<Recording>(r); }, py::arg("memo"))
        .def("__repr__", [](const Recording& r) {
            return "<nullspace_studio.Take " + r.file + ": " + std::to_string(r.frameCount()) + " frames, " +
                   std::to_string(r.bodies.size()) + " bodies, " + std::to_string(r.markers.size()) + " markers>";
        });
    m.def(
        "read_take",
        [](const std::filesystem::path& path, bool zUp) {
            requireFile(path);
            TakeReadOptions o;
            o.zUpToYUp = zUp;
            py::gil_scoped_release free;
            return std::make_shared<Recording>(readTake(path.string(), o));
        },
        py::arg("path"), py::arg("z_up") = false,
        "Reads a take (Motive CSV or C3D, told by the content). z_up: remap a Z-up take to Y-up. "
        "Raises InputError('FILE:LINE: what') for a malformed file.");
}

std::vector<FrameRange> frameRanges(const py::object& frames)
{
    std::vector<FrameRange> ranges;
    if (frames.is_none()) return ranges;
    if (py::isinstance<py::str>(frames)) return parseFrameRanges(frames.cast<std::string>());
    for (const auto& item : frames) {
        const auto v = item.cast<std::vector<int64_t>>();
        if (v.size() == 2) ranges.push_back({0, v[0], v[1]});
        else if (v.size() == 3) ranges.push_back({int(v[0]), v[1], v[2]});
        else throw py::value_error("frames: each range is (first, last) or (take, first, last)");
    }
    return ranges;
}

SkillPtr fit(const py::object& takesArg, const std::string& fixed, const std::string& constrained, const std::filesystem::path& objectsPath,
             const py::object& frames, double minHold, const py::object& maxError, double minInliers,
             const std::vector<std::string>& models, bool zUp, bool symmetric)
{
    std::vector<std::string> paths;
    if (py::isinstance<py::str>(takesArg) || py::hasattr(takesArg, "__fspath__"))
        paths.push_back(takesArg.cast<std::filesystem::path>().string());
    else
        for (const auto& p : takesArg.cast<std::vector<std::filesystem::path>>()) paths.push_back(p.string());
    if (paths.empty()) throw py::value_error("takes: give at least one take");
    for (const auto& p : paths) requireFile(p);
    // The command line's ranges: a hold of 0.02-60 s.
    if (!(minHold >= 0.02 && minHold <= 60)) throw py::value_error("min_hold must lie in [0.02, 60] seconds");
    FitRequest req;
    if (!maxError.is_none()) {
        const auto v = maxError.cast<std::vector<double>>();
        if (v.size() != 2 || !(v[0] > 0 && std::isfinite(v[0])) || !(v[1] > 0 && v[1] <= 180))
            throw py::value_error("max_error: (millimetres, degrees), both positive and finite, degrees at most 180");
        req.selection.maxTranslation = v[0] / 1000;
        req.selection.maxRotation = v[1] * M_PI / 180;
    }
    if (!(minInliers > 0 && minInliers <= 1)) throw py::value_error("min_inliers must lie in (0, 1]");
    req.selection.minInlierFraction = minInliers;
    for (const auto& name : models)
        if (!makeModel(name)) throw py::value_error("models: unknown model '" + name + "'");
    req.selection.models = models;
    const std::string objects = objectsPath.string();
    std::unique_ptr<ObjectLibrary> lib;
    if (!objects.empty()) requireFile(objects), lib = std::make_unique<ObjectLibrary>(readObjectLibrary(objects));
    if (symmetric && !lib) throw py::value_error("symmetric needs objects: the symmetry is the fixed object's");
    req.objects = lib.get();
    req.symmetric = symmetric;
    req.fixed = resolveFrame(fixed, lib.get(), "fixed");
    req.constrained = resolveFrame(constrained, lib.get(), "constrained");
    req.ranges = frameRanges(frames);
    for (const auto& r : req.ranges)
        if (r.take >= int(paths.size())) throw py::value_error("frames names take " + std::to_string(r.take) + " of " +
                                                               std::to_string(paths.size()));
    req.detection.minHoldS = minHold;
    FitOutcome out;
    std::vector<std::string> warnings;
    const std::function<bool()> goOn = untilInterrupted();
    req.selection.progress = [&](double) { return goOn(); };  // Ctrl+C stops the fit between candidates,
    req.selection.keepGoing = goOn;                             // and while it finds the demonstrations
    try {
        py::gil_scoped_release free;
        const std::vector<Recording> recordings = readTakesForFit(paths, req, zUp);
        std::vector<const Recording*> takes;
        for (const auto& r : recordings) takes.push_back(&r);
        try {
            out = runFit(takes, req);
        } catch (const NoDemonstrationsError& e) {
            throw JobError(std::string(e.what()) + " (in Python: frames=[(first, last), ...], min_hold=SECONDS)");
        }
    } catch (const Cancelled&) {
        raisePending();
    }
    for (const auto& w : out.warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
    if (!out.best()) throw JobError(noModelMessage(out, req.selection));
    return skillFromDocument(skillJson(out, req, paths, std::string("nullspace_studio ") + NSS_VERSION), "(fit)");
}

// What solve found: the joint values of each solution, the poses they reach, and why the rest failed.
struct Solutions
{
    std::vector<std::string> jointNames;
    Eigen::MatrixXd joints;
    std::vector<Pose> reached;
    std::map<std::string, long> rejected;
    long bySearch = 0;
};

Solutions solve(const Skill& skill, const std::filesystem::path& robot, const std::string& base, const std::string& tip,
                const py::object& fixedPose, long count, unsigned long long seed, const py::object& tcp,
                const std::vector<std::string>& packagePaths, const std::string& srdf, const std::string& scene, int attempts,
                int search, bool useConstraints)
{
    if (count <= 0) throw py::value_error("count must be positive");
    if (attempts <= 0) throw py::value_error("attempts must be positive");
    if (search < 0) throw py::value_error("search must not be negative");
    const RobotSetupOptions o = robotSetupOptions(robot, base, tip, tcp, packagePaths, srdf, scene);
    const Pose fixed = poseFromSequence(fixedPose, "fixed_pose");
    Solutions r;
    std::unique_ptr<RobotSetup> setup;
    SkillSolveRun run;
    try {
        py::gil_scoped_release free;
        const std::unique_ptr<NullspaceModel> rebuilt = useConstraints ? skill.nullspaceFromConstraints() : nullptr;
        setup = std::make_unique<RobotSetup>(o);
        SkillSolveOptions so;
        so.attempts = attempts;
        so.searches = search;
        so.keepGoing = untilInterrupted();  // Ctrl+C stops it within a few milliseconds
        run = solveSkillPoses(setup->chain(), setup->world(), rebuilt ? *rebuilt : *skill.nullspace, fixed, count, seed, so);
    } catch (const Cancelled&) {
        raisePending();
    }
    r.jointNames = setup->chain().variableNames();
    r.joints.resize(Eigen::Index(run.solutions.size()), setup->chain().dof());
    for (size_t i = 0; i < run.solutions.size(); ++i) {
        r.joints.row(Eigen::Index(i)) = run.solutions[i].q.transpose();
        r.reached.push_back(run.solutions[i].reached);
    }
    r.rejected = run.rejected;
    r.bySearch = run.bySearch;
    return r;
}

} // namespace
} // namespace nss::python

PYBIND11_MODULE(_core, m)
{
    using namespace nss::python;
    m.doc() = "Nullspace Studio: robot skills learned from human demonstrations as geometric nullspaces.";
    m.attr("__version__") = NSS_VERSION;
    registerExceptions(m);
    bindTake(m);
    bindSkill(m);
    bindReach(m);
    m.def("fit", &fit, py::arg("takes"), py::arg("fixed"), py::arg("constrained"), py::arg("objects") = "",
          py::arg("frames") = py::none(), py::arg("min_hold") = nss::SegmentOptions{}.minHoldS, py::arg("max_error") = py::none(),
          py::arg("min_inliers") = 0.8, py::arg("models") = std::vector<std::string>{}, py::arg("z_up") = false,
          py::arg("symmetric") = false,
          "Fits a skill to takes, as `nullspace-studio fit`: takes (a path or a list), fixed and constrained "
          "('BODY' or 'BODY/GEOMETRY' with objects, an OBJECTS.json), frames (the demonstrations: 'A-B,C-D' or "
          "[(first, last)] or [(take, first, last)]; None: detected, holds from min_hold seconds), max_error "
          "(millimetres, degrees), min_inliers, models (candidate names; empty: all 34). Returns a Skill. Raises "
          "InputError for a bad file, JobError when no demonstration is found or no model explains them.");
    py::class_<Solutions>(m, "Solutions", "What solve found.")
        .def_readonly("joint_names", &Solutions::jointNames)
        .def_property_readonly(
            "joints",
            [](const Solutions& s) {
                Array out({py::ssize_t(s.joints.rows()), py::ssize_t(s.joints.cols())});
                Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.mutable_data(), s.joints.rows(),
                                                                                                   s.joints.cols()) = s.joints;
                return out;
            },
            "An array (solutions, joints) of joint values (radians, metres): a C-ordered copy of your own.")
        .def_property_readonly("reached", [](const Solutions& s) { return posesToArray(s.reached); },
                               "The constrained frame in the fixed frame at each solution, an array (solutions, 7).")
        .def_readonly("rejected", &Solutions::rejected, "Why sampled poses failed, counted.")
        .def_readonly("by_search", &Solutions::bySearch, "Solutions found by the nullspace search.")
        .def("__len__", [](const Solutions& s) { return s.reached.size(); })
        .def("__repr__", [](const Solutions& s) {
            long failed = 0;
            for (const auto& [why, n] : s.rejected) failed += n;
            return "<nullspace_studio.Solutions " + std::to_string(s.reached.size()) + " solutions of " + std::to_string(s.jointNames.size()) +
                   " joints, " + std::to_string(failed) + " poses rejected>";
        });
    m.def("solve", &solve, py::arg("skill"), py::arg("robot"), py::arg("base"), py::arg("tip"), py::arg("fixed_pose"),
          py::arg("count") = 10, py::arg("seed") = 1, py::arg("tcp") = py::none(),
          py::arg("package_paths") = std::vector<std::string>{}, py::arg("srdf") = "", py::arg("scene") = "",
          py::arg("attempts") = 30, py::arg("search") = 1, py::arg("from_constraints") = false,
          "Solves skill poses for a robot, as `nullspace-studio solve`: robot a URDF, base and tip links, fixed_pose "
          "(x, y, z, qx, qy, qz, qw: the fixed frame in the base link), tcp (the constrained frame in the tip), "
          "package_paths for package:// URIs, srdf (default: the package's own), scene (SCENE.json obstacles). The "
          "same seed gives the same solutions as the command.");
}
