// nullspace_studio.Skill: load/save, sample, distance, project, constraints (read and edited as dicts),
// the nullspace the constraints allow, and the URDF export, with the commands' meanings and units.
#include "skill_bindings.h"

#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

namespace nss::python {
namespace {

// The document as the skill now stands: its nullspace and (possibly edited) constraints.
Json currentDocument(const Skill& s)
{
    Json doc = s.document;
    doc["nullspace"] = s.nullspace->toJson();
    Json cs = Json::array();
    for (const auto& c : s.constraints) cs.push_back(toJson(c));
    doc["constraints"] = cs;
    return doc;
}

Array sample(const Skill& s, long n, unsigned long long seed)
{
    if (n < 0) throw py::value_error("n must not be negative");
    if (n > 100000000) throw py::value_error("n: at most 100000000 poses at once");
    Array out({py::ssize_t(n), py::ssize_t(7)});
    double* d = out.mutable_data();
    bool interrupted = false;
    {
        py::gil_scoped_release free;
        const std::function<bool()> goOn = untilInterrupted();
        Rng rng(seed);  // as `sample --seed`: the same seed gives the same poses
        for (long i = 0; i < n && !interrupted; ++i) {
            writePose(s.nullspace->sample(rng), d + 7 * i);
            if (i % 4096 == 4095) interrupted = !goOn();
        }
    }
    if (interrupted) raisePending();
    return out;
}

Array distance(const Skill& s, const Array& rows)
{
    const std::vector<Pose> poses = posesFromArray(rows);
    Array out({py::ssize_t(poses.size()), py::ssize_t(2)});
    double* d = out.mutable_data();
    {
        py::gil_scoped_release free;
        for (size_t i = 0; i < poses.size(); ++i) {
            const PoseResidual r = s.nullspace->residual(poses[i], true);
            d[2 * i] = r.translation;
            d[2 * i + 1] = r.rotation;
        }
    }
    return out;
}

Array project(const Skill& s, const Array& rows)
{
    std::vector<Pose> poses = posesFromArray(rows);
    {
        py::gil_scoped_release free;
        for (auto& p : poses) p = s.nullspace->project(p, true);
    }
    return posesToArray(poses);
}

void setConstraints(Skill& s, const py::list& list)
{
    std::vector<Constraint> cs;
    for (size_t i = 0; i < list.size(); ++i) {
        try {
            cs.push_back(constraintFromJson(pythonToJson(list[i])));
        } catch (const std::exception& e) {
            throw py::value_error("constraints[" + std::to_string(i) + "]: " + e.what());
        }
    }
    s.constraints = std::move(cs);
}

// The links an export joins: the skill's frame names unless given.
ExportLinks linkNames(const Skill& s, const std::string& fixedLink, const std::string& constrainedLink)
{
    ExportLinks o;
    o.fixedLink = fixedLink.empty() ? s.fixed : fixedLink;
    o.constrainedLink = constrainedLink.empty() ? s.constrained : constrainedLink;
    return o;
}

SkillPtr fromConstraints(const Skill& s)
{
    std::unique_ptr<NullspaceModel> rebuilt;
    {
        py::gil_scoped_release free;
        rebuilt = s.nullspaceFromConstraints();
    }
    Json doc = currentDocument(s);
    doc["nullspace"] = rebuilt->toJson();
    return skillFromDocument(doc, "(rebuilt from constraints)");
}

py::list coordinates(const Skill& s)
{
    py::list out;
    for (const Coordinate& c : s.nullspace->coordinates()) {
        py::dict d;
        d["name"] = c.name;
        d["min"] = c.lo;
        d["max"] = c.hi;
        d["angle"] = c.angle;
        d["full_circle"] = c.fullCircle();
        out.append(d);
    }
    return out;
}

} // namespace

SkillPtr skillFromDocument(const Json& document, const std::string& file)
{
    return std::make_shared<Skill>(skillFromJson(document, file));
}

void bindSkill(py::module_& m)
{
    py::class_<Skill, SkillPtr>(m, "Skill", "A skill: the nullspace of relative poses (the constrained frame in the fixed frame), "
                                            "its bounds and its geometric constraints, as SKILL.json holds them.")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                requireFile(path);
                return std::make_shared<Skill>(readSkillFile(path.string()));
            },
            py::arg("path"), "Reads SKILL.json. Raises FileNotFoundError, or InputError('FILE:LINE: what') for a malformed file.")
        .def_static(
            "from_dict", [](const py::dict& d) { return skillFromDocument(pythonToJson(d), "(dict)"); }, py::arg("document"),
            "A Skill from SKILL.json's document as a dict (what to_dict gives). Raises InputError naming what is wrong.")
        .def("save", [](const Skill& s, const std::filesystem::path& path) { writeFileAtomically(path.string(), jsonText(currentDocument(s))); },
             py::arg("path"), "Writes SKILL.json atomically (its constraints as they now are).")
        .def_property_readonly("model", [](const Skill& s) { return s.nullspace->name(); }, "The nullspace model, e.g. 'cylindrical'.")
        .def_property_readonly("dof", [](const Skill& s) { return s.nullspace->dof(); }, "Degrees of freedom of the nullspace.")
        .def_property_readonly("fixed", [](const Skill& s) { return s.fixed; }, "The fixed frame's name.")
        .def_property_readonly("constrained", [](const Skill& s) { return s.constrained; }, "The constrained frame's name.")
        .def_property_readonly("coordinates", &coordinates,
                               "The nullspace's coordinates: name, min, max (metres or radians), angle, full_circle.")
        .def("sample", &sample, py::arg("n"), py::arg("seed") = 1,
             "n poses drawn uniformly from the bounded nullspace, an array (n, 7) of x, y, z, qx, qy, qz, qw. "
             "The same seed gives the same poses as `nullspace-studio sample --seed`.")
        .def("distance", &distance, py::arg("poses"),
             "How far poses (n, 7) are from the bounded nullspace: an array (n, 2) of metres and radians.")
        .def("project", &project, py::arg("poses"), "The nearest poses of the bounded nullspace, an array (n, 7).")
        .def_property(
            "constraints", [](const Skill& s) { py::list l; for (const auto& c : s.constraints) l.append(jsonToPython(toJson(c))); return l; },
            &setConstraints,
            "The geometric constraints as dicts (SKILL.json's form). A copy: edit it and assign it back; "
            "from_constraints() then rebuilds the nullspace they allow.")
        .def("from_constraints", &fromConstraints,
             "A new Skill whose nullspace is the one the (edited) constraints allow. Raises JobError when they do not "
             "rebuild one.")
        .def("to_dict", [](const Skill& s) { return jsonToPython(currentDocument(s)); }, "The SKILL.json document as a dict.")
        .def("to_json", [](const Skill& s) { return jsonToPython(currentDocument(s)); }, "The SKILL.json document as a dict (as to_dict).")
        // Pickled and copied as its document, so a Skill crosses to multiprocessing's workers as it is.
        .def(py::pickle([](const Skill& s) { return py::make_tuple(1, currentDocument(s).dump()); },
                        [](const py::tuple& t) {
                            if (t.size() != 2 || t[0].cast<int>() != 1) throw py::value_error("not a pickled nullspace_studio.Skill");
                            return skillFromDocument(Json::parse(t[1].cast<std::string>()), "(pickle)");
                        }))
        .def("__copy__", [](const Skill& s) { return skillFromDocument(currentDocument(s), "(copy)"); })
        .def("__deepcopy__", [](const Skill& s, const py::dict&) { return skillFromDocument(currentDocument(s), "(copy)"); }, py::arg("memo"))
        .def(
            "export_urdf",
            [](const Skill& s, const std::string& fixedLink, const std::string& constrainedLink, const py::object& attachArg,
               const std::string& tip, const py::object& tcp, const std::vector<std::string>& packagePaths) {
                const ExportLinks o = linkNames(s, fixedLink, constrainedLink);
                const std::filesystem::path attach = attachArg.is_none() ? std::filesystem::path() : attachArg.cast<std::filesystem::path>();
                if (attach.empty()) {
                    if (!tip.empty() || !tcp.is_none()) throw py::value_error("tip and tcp go with attach");
                    return skillUrdf(*s.nullspace, o).text;
                }
                if (tip.empty()) throw py::value_error("attach needs tip: the robot's link the constrained frame rides on");
                requireFile(attach);
                UrdfOptions uo;
                uo.packagePaths = packagePaths;
                const Pose at = tcp.is_none() ? Pose{} : poseFromSequence(tcp, "tcp");
                return skillUrdfAttached(*s.nullspace, o, attach.string(), tip, at, uo).text;
            },
            py::arg("fixed_frame") = "", py::arg("constrained_frame") = "", py::arg("attach") = py::none(),
            py::arg("tip") = "", py::arg("tcp") = py::none(), py::arg("package_paths") = std::vector<std::string>{},
            "The URDF of the nullspace as virtual joints (as `export --format urdf`); with attach (a robot's URDF) and tip, "
            "that robot whole with the skill's chain appended reversed after tip (through tcp), one serial chain to a link "
            "named after the fixed frame (as `export --attach`). Raises JobError for a model no joint chain holds.")
        .def(
            "export_tsr",
            [](const Skill& s, const std::string& fixedLink, const std::string& constrainedLink) {
                const ExportLinks o = linkNames(s, fixedLink, constrainedLink);
                py::gil_scoped_release free;
                return skillTsr(*s.nullspace, o).text;
            },
            py::arg("fixed_frame") = "", py::arg("constrained_frame") = "",
            "The Task Space Region JSON (as `export --format tsr`): exact, or an outer approximation stating its error.")
        .def(
            "export_moveit",
            [](const Skill& s, const std::string& fixedLink, const std::string& constrainedLink) {
                const ExportLinks o = linkNames(s, fixedLink, constrainedLink);
                py::gil_scoped_release free;
                return skillMoveItConstraints(*s.nullspace, o).text;
            },
            py::arg("fixed_frame") = "", py::arg("constrained_frame") = "",
            "moveit_msgs/Constraints YAML (as `export --format moveit`): an outer approximation stating its error.")
        .def("__repr__", [](const Skill& s) {
            return "<nullspace_studio.Skill " + s.nullspace->name() + " of " + s.constrained + " in " + s.fixed + ", " +
                   std::to_string(s.nullspace->dof()) + " DoF, " + std::to_string(s.constraints.size()) + " constraints>";
        });
}

} // namespace nss::python
