#include "nullspace_studio/constraints/proposed_geometries.h"

namespace nss {

Json revolvedGeometries(const RevolvedFit& f)
{
    const Vec3 centre = f.bottomCenter + 0.5 * f.height * f.axis;
    Json g = Json::array();
    g.push_back({{"name", "axis"}, {"type", "line"}, {"point", vectorJson(centre)}, {"direction", vectorJson(f.axis)}});
    g.push_back({{"name", "bottom"}, {"type", "plane"}, {"point", vectorJson(f.bottomCenter)}, {"normal", vectorJson(f.axis)}});
    g.push_back({{"name", "top"}, {"type", "plane"}, {"point", vectorJson(f.topCenter())}, {"normal", vectorJson(f.axis)}});
    g.push_back({{"name", "wall"}, {"type", "cylinder"}, {"point", vectorJson(centre)}, {"axis", vectorJson(f.axis)},
                 {"radius", f.radius}, {"height", f.height}});
    g.push_back({{"name", "rim"}, {"type", "circle"}, {"point", vectorJson(f.topCenter())}, {"normal", vectorJson(f.axis)},
                 {"radius", f.innerRadius > 0 ? f.innerRadius : f.radius}});
    return g;
}

Json boxGeometries(const BoxFit& f)
{
    Json g = Json::array();
    g.push_back({{"name", "top"}, {"type", "plane"}, {"point", vectorJson(f.topCenter)}, {"normal", vectorJson(f.up)}});
    g.push_back({{"name", "long_axis"}, {"type", "line"}, {"point", vectorJson(f.topCenter)}, {"direction", vectorJson(f.length)}});
    return g;
}

} // namespace nss
