#include "nullspace_studio/constraints/objects.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/io/skill_file.h"

#include <filesystem>
#include <stdexcept>

namespace nss {

Pose Geometry::frame() const
{
    return {rotationBetween(Vec3::UnitZ(), direction), point};
}

const Geometry* ObjectDef::geometry(const std::string& n) const
{
    for (const auto& g : geometries)
        if (g.name == n) return &g;
    return nullptr;
}

const ObjectDef* ObjectLibrary::objectForBody(const std::string& body) const
{
    for (const auto& o : objects)
        if (o.body == body) return &o;
    return nullptr;
}

std::string meshPath(const ObjectLibrary& lib, const ObjectDef& object)
{
    if (object.mesh.empty()) return "";
    std::filesystem::path p(object.mesh);
    return p.is_absolute() ? p.string() : (std::filesystem::path(lib.file).parent_path() / p).string();
}

namespace {
ObjectLibrary objectLibraryFrom(const Json& j, const std::string& path);
}

ObjectLibrary readObjectLibrary(const std::string& path)
{
    const Json j = readJsonFile(path);
    // A value of the wrong JSON type anywhere is a bad file, not an escaped exception (found by fuzzing).
    try {
        return objectLibraryFrom(j, path);
    } catch (const Json::exception& e) {
        throw InputError(path, 0, std::string("malformed object library: ") + e.what());
    }
}

namespace {
ObjectLibrary objectLibraryFrom(const Json& j, const std::string& path)
{
    ObjectLibrary lib;
    lib.file = path;
    // Errors name the line of the value at fault (the object, its geometry, the field).
    auto bad = [&](const std::string& what, std::vector<JsonStep> at = {}) {
        return InputError(path, jsonFileLine(path, at), what);
    };
    if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array())
        throw bad("an object library needs an 'objects' array", {"objects"});
    for (size_t i = 0; i < j["objects"].size(); ++i) {
        const Json& o = j["objects"][i];
        const std::string where = "objects[" + std::to_string(i) + "]";
        if (!o.is_object() || !o.contains("name") || !o["name"].is_string())
            throw bad(where + ": missing string field 'name'", {"objects", i});
        ObjectDef def;
        def.name = o["name"].get<std::string>();
        def.body = o.contains("body") && o["body"].is_string() ? o["body"].get<std::string>() : def.name;
        def.mesh = o.contains("mesh") && o["mesh"].is_string() ? o["mesh"].get<std::string>() : "";
        if (o.contains("mesh_units")) {
            if (!o["mesh_units"].is_string()) throw bad(where + ": 'mesh_units' must be a string", {"objects", i, "mesh_units"});
            def.meshUnits = o["mesh_units"].get<std::string>();
            try {
                meshUnitScale(def.meshUnits);
            } catch (const std::invalid_argument& e) {
                throw bad(where + ": " + e.what(), {"objects", i, "mesh_units"});
            }
        }
        if (o.contains("mesh_up")) {
            const std::string upAxis = o["mesh_up"].is_string() ? o["mesh_up"].get<std::string>() : "";
            if (upAxis != "y" && upAxis != "z") throw bad(where + ": 'mesh_up' must be \"y\" or \"z\"", {"objects", i, "mesh_up"});
            def.meshZUp = upAxis == "z";
        }
        if (lib.objectForBody(def.body)) throw bad(where + ": body '" + def.body + "' is bound to two objects", {"objects", i, "body"});
        if (o.contains("markers")) {
            const Json& m = o["markers"];
            if (!m.is_array() || m.size() < 3)
                throw bad(where + ": 'markers' must name three or more markers of the take", {"objects", i, "markers"});
            for (size_t k = 0; k < m.size(); ++k) {
                if (!m[k].is_string()) throw bad(where + ".markers[" + std::to_string(k) + "] must be a marker's name", {"objects", i, "markers", k});
                def.markers.push_back(m[k].get<std::string>());
            }
            if (o.contains("marker_positions")) {
                const Json& p = o["marker_positions"];
                if (!p.is_array() || p.size() != m.size())
                    throw bad(where + ": 'marker_positions' must give one [x, y, z] per marker", {"objects", i, "marker_positions"});
                for (size_t k = 0; k < p.size(); ++k) {
                    try {
                        def.markerPositions.push_back(vec3Field(Json{{"p", p[k]}}, "p"));
                    } catch (const JsonFieldError& e) {
                        throw bad(where + ".marker_positions[" + std::to_string(k) + "]: not three numbers", {"objects", i, "marker_positions", k});
                    }
                }
            }
        }
        const Json geoms = o.value("geometries", Json::array());
        if (!geoms.is_array()) throw bad(where + ": 'geometries' must be an array", {"objects", i, "geometries"});
        for (size_t k = 0; k < geoms.size(); ++k) {
            const Json& g = geoms[k];
            const std::string gw = where + ".geometries[" + std::to_string(k) + "]";
            try {
                Geometry geo;
                if (!g.is_object() || !g.contains("name") || !g["name"].is_string() || !g.contains("type") ||
                    !g["type"].is_string())
                    throw JsonFieldError("needs string fields 'name' and 'type'");
                geo.name = g["name"].get<std::string>();
                geo.type = g["type"].get<std::string>();
                geo.point = vec3Field(g, "point");
                if (geo.type == "line") geo.direction = unitField(g, "direction");
                else if (geo.type == "plane") geo.direction = unitField(g, "normal");
                else if (geo.type == "circle") {
                    geo.direction = unitField(g, "normal");
                    geo.radius = numberField(g, "radius");
                } else if (geo.type == "cylinder") {
                    geo.direction = unitField(g, "axis");
                    geo.radius = numberField(g, "radius");
                    geo.height = numberField(g, "height");
                } else if (geo.type == "sphere") {
                    geo.radius = numberField(g, "radius");
                } else if (geo.type != "point") {
                    throw JsonFieldError("unknown geometry type '" + geo.type +
                                         "' (point, line, plane, circle, cylinder, sphere)");
                }
                if (geo.radius < 0) throw JsonFieldError("the radius must not be negative", "radius");
                if (geo.height < 0) throw JsonFieldError("the height must not be negative", "height");
                if (def.geometry(geo.name)) throw JsonFieldError("duplicate geometry name '" + geo.name + "'");
                def.geometries.push_back(geo);
            } catch (const JsonFieldError& e) {
                std::vector<JsonStep> at{"objects", i, "geometries", k};
                if (!e.field().empty()) at.emplace_back(e.field());
                throw bad(gw + ": " + e.what(), at);
            }
        }
        lib.objects.push_back(std::move(def));
    }
    return lib;
}
} // namespace

} // namespace nss
