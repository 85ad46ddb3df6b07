#include "viewport/reach_colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nss::gui {

osg::Vec4 reachColour(Reach verdict)
{
    switch (verdict) {
    case Reach::Reached: return {0.15f, 0.78f, 0.42f, 0.75f};
    case Reach::OutOfReach: return {0.55f, 0.57f, 0.62f, 0.55f};
    case Reach::JointLimits: return {1.0f, 0.66f, 0.12f, 0.75f};
    case Reach::Collision: return {0.92f, 0.22f, 0.25f, 0.75f};
    }
    return {1, 1, 1, 1};
}

namespace {

// Where a value lies in a coordinate's range, 0..1.
double unit(const Coordinate& c, double v) { return c.hi > c.lo ? std::clamp((v - c.lo) / (c.hi - c.lo), 0.0, 1.0) : 0.5; }

} // namespace

std::vector<osg::Vec4> reachVertexColours(const ManifoldMesh& mesh, const NullspaceModel& ns, const ReachMap& map)
{
    if (map.judged == 0 || mesh.points.empty()) return {};
    const auto& coords = ns.coordinates();
    const size_t axes = mesh.moving.size();
    // Bins over the moving coordinates, about four judged poses each (at least 1 x 1, at most 40 a side).
    const int side = axes == 0 ? 1 : std::clamp(int(std::pow(double(map.judged) / 4, 1.0 / double(axes))), 1, 40);
    const int bins = axes == 2 ? side * side : side;
    std::vector<std::array<int, 4>> counts(size_t(bins), {0, 0, 0, 0});
    std::vector<double> xi(size_t(std::max(1, ns.dof())));
    auto binOf = [&](const double* u) {
        int b = 0;
        for (size_t a = 0; a < axes; ++a) b = b * side + std::min(side - 1, int(u[a] * side));
        return b;
    };
    for (size_t i = 0; i < map.judged; ++i) {
        ns.toCoordinates(map.points[i].pose, xi.data());
        double u[2] = {0, 0};
        for (size_t a = 0; a < axes; ++a) u[a] = unit(coords[size_t(mesh.moving[a])], xi[size_t(mesh.moving[a])]);
        ++counts[size_t(binOf(u))][size_t(map.points[i].verdict)];
    }
    // Each bin's verdict: its most frequent, or (an empty bin) the nearest bin's that has poses.
    std::vector<int> verdict(size_t(bins), -1);
    for (int b = 0; b < bins; ++b) {
        const auto& c = counts[size_t(b)];
        const auto most = std::max_element(c.begin(), c.end());
        if (*most > 0) verdict[size_t(b)] = int(most - c.begin());
    }
    std::vector<int> filled = verdict;
    for (int b = 0; b < bins; ++b) {
        if (verdict[size_t(b)] >= 0) continue;
        const int bi = axes == 2 ? b / side : b, bj = axes == 2 ? b % side : 0;
        double nearest = HUGE_VAL;
        for (int o = 0; o < bins; ++o) {
            if (verdict[size_t(o)] < 0) continue;
            const int oi = axes == 2 ? o / side : o, oj = axes == 2 ? o % side : 0;
            const double d = std::hypot(oi - bi, oj - bj);
            if (d < nearest) {
                nearest = d;
                filled[size_t(b)] = verdict[size_t(o)];
            }
        }
    }
    std::vector<osg::Vec4> out(mesh.points.size());
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        double u[2] = {0, 0};
        if (axes == 1) u[0] = unit(coords[size_t(mesh.moving[0])], mesh.colValues[v]);
        if (axes == 2) {
            u[0] = unit(coords[size_t(mesh.moving[0])], mesh.rowValues[v / size_t(mesh.cols)]);
            u[1] = unit(coords[size_t(mesh.moving[1])], mesh.colValues[v % size_t(mesh.cols)]);
        }
        const int f = filled[size_t(binOf(u))];
        out[v] = reachColour(f < 0 ? Reach::OutOfReach : Reach(f));
    }
    return out;
}

} // namespace nss::gui
