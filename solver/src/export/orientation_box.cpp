// MoveIt goal regions: an oriented box and rotation-vector tolerances per alternative, each holding a
// box of the skill's coordinates, its error bounded; as many alternatives as a skill needs.
#include "export/orientation_box.h"

#include "export/task_space_region.h"

#include <algorithm>
#include <cmath>

namespace nss::detail {
namespace {

// The skill's poses over a grid of its coordinates within [lo, hi], and the grid's shape.
struct Grid
{
    int n = 1, dof = 0;
    std::vector<Pose> poses;
};

Grid gridOver(const NullspaceModel& skill, const double* lo, const double* hi, int points)
{
    Grid g;
    g.dof = skill.dof();
    g.n = g.dof == 0 ? 1 : std::max(3, int(std::floor(std::pow(double(points), 1.0 / g.dof))));
    long total = 1;
    for (int d = 0; d < g.dof; ++d) total *= g.n;
    std::vector<double> xi(static_cast<size_t>(std::max(1, g.dof)));
    for (long i = 0; i < total; ++i) {
        long rest = i;
        for (int d = 0; d < g.dof; ++d, rest /= g.n) xi[size_t(d)] = lo[d] + (hi[d] - lo[d]) * double(rest % g.n) / (g.n - 1);
        g.poses.push_back(skill.fromCoordinates(xi.data()));
    }
    return g;
}

// How far beyond the grid's extent a coordinate of the box can reach between grid points: along each
// grid line a smooth function strays from its chord by at most h^2 f''/8, which is a second difference
// over 8; twice that, to be safe. (Extremes at the grid's own points, as for a linear map, need none.)
Vec3 betweenGridPoints(const Grid& g, const std::vector<Vec3>& values)
{
    Vec3 pad = Vec3::Zero();
    long stride = 1;
    for (int d = 0; d < g.dof; ++d, stride *= g.n)
        for (long i = 0; i < long(values.size()); ++i) {
            const long k = (i / stride) % g.n;
            if (k == 0 || k == g.n - 1) continue;
            const Vec3 second = values[size_t(i + stride)] - 2 * values[size_t(i)] + values[size_t(i - stride)];
            pad = pad.cwiseMax(second.cwiseAbs() / 4);
        }
    return pad;
}

// The box's axes along the directions the coordinates move the origin (the longest first, made
// orthonormal): a rectangle of a plane gets its own sides, where principal axes of a square are any.
Mat3 tangentAxes(const NullspaceModel& skill, const double* lo, const double* hi)
{
    const int dof = skill.dof();
    std::vector<double> mid(static_cast<size_t>(std::max(1, dof)));
    for (int d = 0; d < dof; ++d) mid[size_t(d)] = 0.5 * (lo[d] + hi[d]);
    std::vector<Vec3> along;
    for (int d = 0; d < dof; ++d) {
        std::vector<double> a = mid, z = mid;
        a[size_t(d)] = lo[d], z[size_t(d)] = hi[d];
        along.push_back(skill.fromCoordinates(z.data()).t - skill.fromCoordinates(a.data()).t);
    }
    std::sort(along.begin(), along.end(), [](const Vec3& a, const Vec3& b) { return a.norm() > b.norm(); });
    std::vector<Vec3> axes;
    for (Vec3 v : along) {
        for (const Vec3& e : axes) v -= v.dot(e) * e;
        if (v.norm() > 1e-9 && axes.size() < 2) axes.push_back(v.normalized());
    }
    if (axes.empty()) return Mat3::Identity();
    if (axes.size() == 1) {
        Vec3 e1, e2;
        orthonormalBasis(axes[0], e1, e2);
        axes.push_back(e1);
    }
    Mat3 R;
    R << axes[0], axes[1], axes[0].cross(axes[1]);
    return R;
}

} // namespace

OrientedBox boxHolding(const NullspaceModel& skill, const double* lo, const double* hi)
{
    OrientedBox b;
    for (int d = 0; d < skill.dof(); ++d) b.lo[d] = lo[d], b.hi[d] = hi[d];
    const Grid grid = gridOver(skill, lo, hi, 2000);
    const PrincipalFrame f = principalFrame(grid.poses);
    b.axes = tangentAxes(skill, lo, hi);
    // The target turned so that the rotation vectors' extents are centred on it.
    b.target = f.meanRotation;
    std::vector<Vec3> u, w;
    for (int round = 0; round < 2; ++round) {
        u.clear(), w.clear();
        for (const Pose& p : grid.poses) u.push_back(b.axes.transpose() * (p.t - f.centre)), w.push_back(logSO3(b.target.transpose() * p.R));
        Vec3 wlo = w.front(), whi = w.front();
        for (const Vec3& v : w) wlo = wlo.cwiseMin(v), whi = whi.cwiseMax(v);
        if (round == 0) b.target = b.target * expSO3(0.5 * (wlo + whi));
    }
    Vec3 ulo = u.front(), uhi = u.front(), tol = Vec3::Zero();
    for (const Vec3& v : u) ulo = ulo.cwiseMin(v), uhi = uhi.cwiseMax(v);
    for (const Vec3& v : w) tol = tol.cwiseMax(v.cwiseAbs());
    const Vec3 padU = betweenGridPoints(grid, u), padW = betweenGridPoints(grid, w);
    b.centre = f.centre + b.axes * (0.5 * (ulo + uhi));
    // MoveIt needs a box of some size and tolerances above zero: at least 1 mm and 1 mrad.
    b.dims = (uhi - ulo + 2 * padU).cwiseMax(1e-3);
    b.tolerance = (tol + padW).cwiseMax(1e-3).cwiseMin(M_PI);
    return b;
}

// The box's error bound: within a cell of half-widths h the origin moves |h_u| and the rotation turns at
// most |h_w| (the exponential map is 1-Lipschitz), so the residual at its centre plus those bounds it.
void boundTheError(OrientedBox& b, const NullspaceModel& skill, double goalM, double goalRad, long budget)
{
    double lo[6], hi[6];
    for (int k = 0; k < 3; ++k) lo[k] = -0.5 * b.dims[k], hi[k] = 0.5 * b.dims[k], lo[3 + k] = -b.tolerance[k], hi[3 + k] = b.tolerance[k];
    auto poseAt = [&](const double* x) { return Pose{b.target * expSO3(Vec3(x[3], x[4], x[5])), b.centre + b.axes * Vec3(x[0], x[1], x[2])}; };
    auto moveWithin = [](const double* h) {
        return std::pair<double, double>{Vec3(h[0], h[1], h[2]).norm(), Vec3(h[3], h[4], h[5]).norm()};
    };
    if (!positionAndRotationIndependent(skill)) {
        const ErrorBound e = boundOverBox(lo, hi, poseAt, moveWithin, skill, budget, goalM, goalRad);
        b.errorM = e.m, b.errorRad = e.rad;
        return;
    }
    // A product: the position's bound over the box alone (the rotation held at the target), the
    // rotation's over the tolerances alone; three coordinates each instead of six.
    double pLo[6], pHi[6], rLo[6], rHi[6];
    for (int k = 0; k < 6; ++k) {
        const bool position = k < 3;
        pLo[k] = position ? lo[k] : 0, pHi[k] = position ? hi[k] : 0;
        rLo[k] = position ? 0 : lo[k], rHi[k] = position ? 0 : hi[k];
    }
    if (positionSetConvex(skill)) {
        // The distance from a convex set is convex: over the box it is largest at one of its corners.
        b.errorM = 0;
        for (int corner = 0; corner < 8; ++corner) {
            double x[6] = {};
            for (int k = 0; k < 3; ++k) x[k] = corner >> k & 1 ? hi[k] : lo[k];
            b.errorM = std::max(b.errorM, skill.residual(poseAt(x)).translation);
        }
    } else {
        b.errorM = boundOverBox(pLo, pHi, poseAt, moveWithin, skill, budget, goalM, 0).m;
    }
    b.errorRad = boundOverBox(rLo, rHi, poseAt, moveWithin, skill, budget, 0, goalRad).rad;
}

std::vector<OrientedBox> coverWithBoxes(const NullspaceModel& skill, double errorM, double errorRad, size_t maxBoxes)
{
    const int dof = skill.dof();
    double lo[8] = {}, hi[8] = {};
    for (int d = 0; d < dof; ++d) {
        const Coordinate& c = skill.coordinates()[size_t(d)];
        lo[d] = c.lo, hi[d] = c.fullCircle() ? c.lo + 2 * M_PI : c.hi;
    }
    auto over = [&](const OrientedBox& b) { return std::max(b.errorM / errorM, b.errorRad / errorRad); };
    std::vector<OrientedBox> done, open;
    OrientedBox whole = boxHolding(skill, lo, hi);
    boundTheError(whole, skill, errorM, errorRad, 40000);
    open.push_back(whole);
    while (!open.empty()) {
        // The worst box first: split it along the coordinate that moves the pose most over its width.
        auto worst = std::max_element(open.begin(), open.end(), [&](const OrientedBox& a, const OrientedBox& b) { return over(a) < over(b); });
        OrientedBox b = *worst;
        open.erase(worst);
        if (over(b) <= 1 || dof == 0 || done.size() + open.size() + 2 > maxBoxes) {
            done.push_back(b);
            continue;
        }
        // Split where it helps most with what is off most (the position or the orientation): of the
        // halvings of each coordinate, the one whose worse half is best in that; where none helps yet (a
        // full circle halved is still as wide), the coordinate that moves that most.
        const bool position = b.errorM / errorM >= b.errorRad / errorRad;
        std::vector<double> mid(static_cast<size_t>(dof));
        for (int d = 0; d < dof; ++d) mid[size_t(d)] = 0.5 * (b.lo[d] + b.hi[d]);
        const Pose at = skill.fromCoordinates(mid.data());
        std::vector<OrientedBox> halves;
        double best = HUGE_VAL, bestMove = -1;
        for (int d = 0; d < dof; ++d) {
            std::vector<OrientedBox> pair;
            for (int half = 0; half < 2; ++half) {
                double l[8], h[8];
                std::copy(b.lo, b.lo + 8, l), std::copy(b.hi, b.hi + 8, h);
                (half ? l : h)[d] = mid[size_t(d)];
                pair.push_back(boxHolding(skill, l, h));
                boundTheError(pair.back(), skill, errorM, errorRad, 6000);
            }
            auto off = [&](const OrientedBox& x) { return position ? x.errorM : x.errorRad; };
            const double worse = std::max(off(pair[0]), off(pair[1]));
            std::vector<double> end = mid;
            end[size_t(d)] = b.hi[d];
            const Pose there = skill.fromCoordinates(end.data());
            const double move = position ? (there.t - at.t).norm() : rotationAngle(there.R, at.R);
            if (worse < 0.99 * best || (worse <= 1.01 * best && move > bestMove)) best = std::min(best, worse), bestMove = move, halves = pair;
        }
        open.insert(open.end(), halves.begin(), halves.end());
    }
    return done;
}

} // namespace nss::detail
