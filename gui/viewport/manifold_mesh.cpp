#include "viewport/manifold_mesh.h"

#include <algorithm>
#include <cmath>

namespace nss::gui {
namespace {

// The length of the path coordinate k draws with the others at `at`, measured over 256 steps.
double pathLength(const NullspaceModel& ns, std::vector<double> at, int k)
{
    const auto& c = ns.coordinates()[size_t(k)];
    double length = 0;
    Vec3 last;
    for (int s = 0; s <= 256; ++s) {
        at[size_t(k)] = c.lo + (c.hi - c.lo) * s / 256;
        const Vec3 p = ns.fromCoordinates(at.data()).t;
        if (s) length += (p - last).norm();
        last = p;
    }
    return length;
}

} // namespace

ManifoldMesh tessellateManifold(const NullspaceModel& ns, const Pose& W, double maxChord, int maxSteps)
{
    ManifoldMesh out;
    const int dof = ns.dof();
    const auto& coords = ns.coordinates();
    std::vector<double> mid(size_t(std::max(dof, 1)), 0.0);
    for (int k = 0; k < dof; ++k) mid[size_t(k)] = 0.5 * (coords[size_t(k)].lo + coords[size_t(k)].hi);
    for (int k = 0; k < dof && out.moving.size() < 2; ++k) {
        std::vector<double> a = mid, b = mid;
        const double span = coords[size_t(k)].hi - coords[size_t(k)].lo;
        a[size_t(k)] = coords[size_t(k)].lo + 0.9 * span;
        b[size_t(k)] = coords[size_t(k)].lo + 0.1 * span;
        if ((ns.fromCoordinates(a.data()).t - ns.fromCoordinates(b.data()).t).norm() > 1e-5) out.moving.push_back(k);
    }
    auto at = [&](const std::vector<double>& xi) { return Vec3(W * ns.fromCoordinates(xi.data()).t); };
    if (out.moving.empty()) {
        out.points = {at(mid)};
        out.rows = out.cols = 1;
        return out;
    }
    // Steps per coordinate from the longest line it draws (at both bounds of the other and between).
    std::vector<int> steps;
    for (size_t m = 0; m < out.moving.size(); ++m) {
        const int k = out.moving[m];
        double longest = 0;
        if (out.moving.size() == 1) {
            longest = pathLength(ns, mid, k);
        } else {
            const int other = out.moving[1 - m];
            const auto& c = coords[size_t(other)];
            for (double f : {0.0, 0.5, 1.0}) {
                std::vector<double> xi = mid;
                xi[size_t(other)] = c.lo + f * (c.hi - c.lo);
                longest = std::max(longest, pathLength(ns, xi, k));
            }
        }
        steps.push_back(std::clamp(int(std::ceil(longest / maxChord)), 16, maxSteps));
    }
    auto value = [&](int k, int s, int n) { return coords[size_t(k)].lo + (coords[size_t(k)].hi - coords[size_t(k)].lo) * s / n; };
    if (out.moving.size() == 1) {
        const int k = out.moving[0], n = steps[0];
        std::vector<double> xi = mid;
        for (int s = 0; s <= n; ++s) {
            xi[size_t(k)] = value(k, s, n);
            out.colValues.push_back(xi[size_t(k)]);
            out.points.push_back(at(xi));
        }
        out.rows = 1;
        out.cols = n + 1;
        return out;
    }
    const int a = out.moving[0], b = out.moving[1], na = steps[0], nb = steps[1];
    std::vector<double> xi = mid;
    for (int i = 0; i <= na; ++i)
        for (int j = 0; j <= nb; ++j) {
            xi[size_t(a)] = value(a, i, na);
            xi[size_t(b)] = value(b, j, nb);
            out.points.push_back(at(xi));
        }
    out.rows = na + 1;
    out.cols = nb + 1;
    for (int i = 0; i <= na; ++i) out.rowValues.push_back(value(a, i, na));
    for (int j = 0; j <= nb; ++j) out.colValues.push_back(value(b, j, nb));
    return out;
}

std::vector<Vec3> manifoldOutline(const ManifoldMesh& m)
{
    if (m.rows <= 1) return m.points;
    std::vector<Vec3> loop;
    auto p = [&](int i, int j) { return m.points[size_t(i * m.cols + j)]; };
    for (int j = 0; j < m.cols; ++j) loop.push_back(p(0, j));
    for (int i = 1; i < m.rows; ++i) loop.push_back(p(i, m.cols - 1));
    for (int j = m.cols - 2; j >= 0; --j) loop.push_back(p(m.rows - 1, j));
    for (int i = m.rows - 2; i > 0; --i) loop.push_back(p(i, 0));
    return loop;
}

} // namespace nss::gui
