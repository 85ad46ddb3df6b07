#include "nullspace_studio/synth/object_meshes.h"

#include <cmath>
#include <stdexcept>

namespace nss {

Mesh latheMesh(const std::vector<std::pair<double, double>>& profile, int segments)
{
    Mesh m;
    const size_t n = profile.size();
    // Ring k of profile point i; points on the axis get a single vertex.
    std::vector<std::vector<uint32_t>> ring(n);
    for (size_t i = 0; i < n; ++i) {
        auto [r, y] = profile[i];
        int count = r > 0 ? segments : 1;
        for (int k = 0; k < count; ++k) {
            double phi = 2 * M_PI * k / segments;
            ring[i].push_back(uint32_t(m.vertices.size()));
            m.vertices.emplace_back(r * std::cos(phi), y, -r * std::sin(phi));
        }
    }
    auto at = [&](size_t i, int k) { return ring[i].size() == 1 ? ring[i][0] : ring[i][size_t(k % segments)]; };
    for (size_t i = 0; i + 1 < n; ++i)
        for (int k = 0; k < segments; ++k) {
            uint32_t a = at(i, k), b = at(i, k + 1), c = at(i + 1, k + 1), d = at(i + 1, k);
            if (a != b) m.triangles.push_back({a, b, c});
            if (c != d) m.triangles.push_back({a, c, d});
        }
    // Orient outward: the enclosed volume (divergence theorem) must be positive.
    double volume = 0;
    for (const auto& t : m.triangles) volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
    if (volume < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
    return m;
}

Mesh boxMesh(const Vec3& c, const Vec3& h)
{
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices.push_back(c + Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
    // Two outward triangles per face.
    const uint32_t f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : f) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

const std::vector<std::string>& objectMeshNames()
{
    static const std::vector<std::string> names = {"table", "cup", "bottle", "tray", "spoon", "hand"};
    return names;
}

Mesh objectMesh(const std::string& name)
{
    if (name == "cup")  // 8 cm wide, 10 cm tall, 4 mm wall, 6 mm bottom; origin at its centre
        return latheMesh({{0, -0.05}, {0.04, -0.05}, {0.04, 0.05}, {0.036, 0.05}, {0.036, -0.044}, {0, -0.044}});
    if (name == "bottle")  // 7 cm wide, 27 cm tall; origin 16 cm below the lip
        return latheMesh({{0, -0.11}, {0.035, -0.11}, {0.035, 0.06}, {0.015, 0.10}, {0.012, 0.12}, {0.012, 0.16}, {0, 0.16}});
    if (name == "spoon")  // the tip 13 cm below the origin, the handle along y
        return latheMesh({{0, -0.13}, {0.012, -0.125}, {0.014, -0.11}, {0.008, -0.095}, {0.004, -0.09}, {0.004, 0.07}, {0, 0.07}}, 24);
    if (name == "table") {  // 1.2 x 0.8 m top, its surface at y = 0, on four legs
        Mesh m = boxMesh(Vec3(0, -0.015, 0), Vec3(0.6, 0.015, 0.4));
        for (int i = 0; i < 4; ++i)
            m.append(boxMesh(Vec3(i & 1 ? 0.55 : -0.55, -0.385, i & 2 ? 0.35 : -0.35), Vec3(0.02, 0.355, 0.02)));
        return m;
    }
    if (name == "tray") {  // 40 x 30 cm, 1 cm floor, 3 cm rim; origin on the floor's top
        Mesh m = boxMesh(Vec3(0, -0.005, 0), Vec3(0.2, 0.005, 0.15));
        m.append(boxMesh(Vec3(0, 0.015, 0.145), Vec3(0.2, 0.015, 0.005)));
        m.append(boxMesh(Vec3(0, 0.015, -0.145), Vec3(0.2, 0.015, 0.005)));
        m.append(boxMesh(Vec3(0.195, 0.015, 0), Vec3(0.005, 0.015, 0.14)));
        m.append(boxMesh(Vec3(-0.195, 0.015, 0), Vec3(0.005, 0.015, 0.14)));
        return m;
    }
    if (name == "hand") {  // a two-finger gripper: palm across z, fingers reaching along +z
        Mesh m = boxMesh(Vec3(0, 0, -0.01), Vec3(0.045, 0.05, 0.015));
        m.append(boxMesh(Vec3(0.035, 0, 0.045), Vec3(0.008, 0.02, 0.04)));
        m.append(boxMesh(Vec3(-0.035, 0, 0.045), Vec3(0.008, 0.02, 0.04)));
        return m;
    }
    throw std::invalid_argument("unknown object '" + name + "' (table, cup, bottle, tray, spoon, hand)");
}

} // namespace nss
