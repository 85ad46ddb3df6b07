// `nullspace-studio mesh-fit`: propose an object's geometries (OBJECTS.json form) from its mesh.
#include "cli_common.h"

#include "nullspace_studio/constraints/mesh_primitives.h"
#include "nullspace_studio/constraints/proposed_geometries.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/mesh.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct MeshFitArgs
{
    std::string mesh, units = "m", shape = "auto", output, name;
    bool zUp = false;
};

int runMeshFit(const MeshFitArgs& a)
{
    const Mesh mesh = loadMesh(a.mesh, {meshUnitScale(a.units), a.zUp});
    Json out = {{"mesh", a.mesh}, {"mesh_units", a.units}, {"triangles", mesh.triangles.size()}};
    if (a.zUp) out["mesh_up"] = "z";
    RevolvedFit rev;
    bool revolved = false;
    if (a.shape != "box") {
        try {
            rev = fitRevolved(mesh);
            // A solid of revolution has radial wall normals; a box's are 20 degrees and more off.
            revolved = a.shape == "revolved" || (rev.normalDeviation < 5 * M_PI / 180 && rev.wallShare > 0.3);
        } catch (const JobError&) {
            if (a.shape == "revolved") throw;
        }
    }
    if (revolved) {
        out["shape"] = "revolved";
        out["fit"] = {{"radius_m", rev.radius}, {"inner_radius_m", rev.innerRadius}, {"height_m", rev.height},
                      {"rms_radial_m", rev.rmsRadial}, {"normal_deviation_rad", rev.normalDeviation},
                      {"wall_share", rev.wallShare}};
        out["geometries"] = revolvedGeometries(rev);
        char inside[64] = "", line[256];
        if (rev.innerRadius > 0) std::snprintf(inside, sizeof inside, " (inside %.1f mm)", rev.innerRadius * 1000);
        std::snprintf(line, sizeof line, "mesh-fit: solid of revolution, radius %.1f mm%s, height %.1f mm, wall within %.2f mm\n",
                      rev.radius * 1000, inside, rev.height * 1000, rev.rmsRadial * 1000);
        std::cerr << line;
    } else {
        BoxFit box = fitBox(mesh);
        out["shape"] = "box";
        out["fit"] = {{"length_m", box.lengthExtent}, {"width_m", box.widthExtent}, {"thickness_m", box.thickness}};
        out["geometries"] = boxGeometries(box);
        char line[160];
        std::snprintf(line, sizeof line, "mesh-fit: flat box %.1f x %.1f x %.1f mm\n", box.lengthExtent * 1000,
                      box.widthExtent * 1000, box.thickness * 1000);
        std::cerr << line;
    }
    if (!a.name.empty()) out["name"] = a.name;
    const std::string text = jsonText(out);
    emit(a.output, text);
    return Done;
}

} // namespace

Action addMeshFitCommand(CLI::App& app)
{
    auto a = std::make_shared<MeshFitArgs>();
    auto* c = app.add_subcommand("mesh-fit", "Propose an object's axis, planes, radius and height from its mesh");
    c->add_option("mesh", a->mesh, "Mesh file (STL, OBJ, PLY, Collada, glTF, ...)")->required()->check(CLI::ExistingFile);
    c->add_option("--units", a->units, "Length unit of the mesh file: m, cm, mm or in (default m)");
    c->add_flag("--z-up", a->zUp, "The mesh is Z-up (turned to Y-up)");
    c->add_option("--shape", a->shape, "auto, revolved (cup, bottle) or box (tray, table)")
        ->check(CLI::IsMember({"auto", "revolved", "box"}));
    c->add_option("--name", a->name, "Object name to put in the output");
    c->add_option("-o,--output", a->output, "Write the proposal (JSON) here (default: stdout)");
    return [a] { return runMeshFit(*a); };
}

} // namespace nss::cli
