#include "nullspace_studio/synth/bundled_objects.h"

#include "nullspace_studio/constraints/proposed_geometries.h"

#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/synth/object_meshes.h"

namespace nss {

namespace {

Json point(const char* name, const Vec3& p) { return {{"name", name}, {"type", "point"}, {"point", vectorJson(p)}}; }
Json line(const char* name, const Vec3& p, const Vec3& d)
{
    return {{"name", name}, {"type", "line"}, {"point", vectorJson(p)}, {"direction", vectorJson(d)}};
}
Json plane(const char* name, const Vec3& p, const Vec3& n)
{
    return {{"name", name}, {"type", "plane"}, {"point", vectorJson(p)}, {"normal", vectorJson(n)}};
}

} // namespace

void writeBundledObjects(const std::string& dir)
{
    const Vec3 up = Vec3::UnitY();
    Json objects = Json::array();
    auto add = [&](const char* name, const char* body, const char* mesh, Json geometries) {
        saveMesh(dir + "/" + mesh, objectMesh(name), "stlb");
        objects.push_back({{"name", name}, {"body", body}, {"mesh", mesh}, {"mesh_units", "m"}, {"geometries", geometries}});
    };
    // Revolved objects: the fitted geometries of their own meshes, plus the points the skills use.
    Json cup = revolvedGeometries(fitRevolved(objectMesh("cup")));
    cup.push_back(point("pour_point", Vec3(0.03, 0.14, 0)));   // where a bottle's lip pours from
    cup.push_back({{"name", "stir_circle"}, {"type", "circle"}, {"point", vectorJson(Vec3(0, -0.02, 0))},
                   {"normal", vectorJson(up)}, {"radius", 0.025}});
    add("cup", "Cup", "cup.stl", cup);
    Json bottle = revolvedGeometries(fitRevolved(objectMesh("bottle")));
    bottle.push_back(point("lip", Vec3(0, 0.16, 0)));
    add("bottle", "Bottle", "bottle.stl", bottle);
    Json spoon = Json::array({line("axis", Vec3::Zero(), up), point("tip", Vec3(0, -0.13, 0))});
    add("spoon", "Spoon", "spoon.stl", spoon);
    // The table's frame sits on its top; a cup is pulled along a line across it, held 5 cm above it.
    add("table", "Table", "table.stl", Json::array({plane("top", Vec3::Zero(), up), line("pull_line", Vec3(0, 0.05, 0.1), Vec3::UnitX())}));
    add("tray", "Tray", "tray.stl", boxGeometries(fitBox(objectMesh("tray"))));
    // The hand: it closes around a line 6.5 cm in front of its palm; its fingertips pinch at a point.
    Json hand = Json::array({plane("palm", Vec3::Zero(), Vec3::UnitZ()), line("grasp_axis", Vec3(0, 0, 0.065), up),
                             point("pinch_point", Vec3(0.03, 0, 0.08))});
    add("hand", "Hand", "hand.stl", hand);
    writeFileAtomically(dir + "/objects.json", jsonText(Json({{"objects", objects}})));
}

} // namespace nss
