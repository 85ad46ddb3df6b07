#include "nullspace_studio/fitting/symmetry.h"

#include <cmath>

namespace nss {
namespace {

Vec3 vec3Of(const Json& j) { return vec3Value(j, "parameter"); }


// The axis (point, direction) each periodic coordinate turns about, in the fixed frame.
bool turnAxis(const NullspaceModel& m, const std::string& coordinate, Vec3& point, Vec3& dir)
{
    const Json p = m.parameters();
    const std::string name = m.name();
    if ((name == "cylindrical" || name == "revolute") && coordinate == "theta") {
        point = vec3Of(p["point"]);
        dir = vec3Of(p["axis"]);
        return true;
    }
    if (coordinate != "phi" && coordinate != "azimuth") return false;
    if (!p.contains("translation")) return false;
    const Json& t = p["translation"];
    if (t.contains("center") && t.contains("normal")) { point = vec3Of(t["center"]); dir = vec3Of(t["normal"]); return true; }  // circle
    if (t.contains("axis") && t.contains("point")) { point = vec3Of(t["point"]); dir = vec3Of(t["axis"]); return true; }      // cylinder
    if (t.contains("pole")) { point = vec3Of(t["center"]); dir = vec3Of(t["pole"]); return true; }                           // sphere
    return false;
}

} // namespace

std::vector<Generalisation> generaliseSymmetricTurns(NullspaceModel& model, const InferenceContext& ctx,
                                                     const InferenceOptions& o)
{
    std::vector<Generalisation> out;
    const ObjectDef* obj = ctx.objects ? ctx.objects->objectForBody(ctx.fixedBody) : nullptr;
    if (!obj) return out;
    for (auto& c : model.coordinates()) {
        Vec3 p, d;
        if (!c.angle || c.fullCircle() || !turnAxis(model, c.name, p, d)) continue;
        p = ctx.fixedOffset * p;
        d = (ctx.fixedOffset.R * d).normalized();
        for (const auto& g : obj->geometries) {
            if (g.type != "cylinder" && g.type != "circle") continue;
            const Vec3 ga = g.direction.normalized(), off = g.point - p;
            const double angle = std::acos(std::min(1.0, std::abs(ga.dot(d))));
            if (angle > o.matchAngle || (off - off.dot(d) * d).norm() > o.matchDistance) continue;
            out.push_back({c.name, ctx.fixedBody + "/" + g.name, c.lo, c.hi});
            c.lo = -M_PI;
            c.hi = M_PI;
            break;
        }
    }
    return out;
}

} // namespace nss
