#include "nullspace_studio/constraints/mesh_primitives.h"

#include "manifolds/least_squares.h"
#include "nullspace_studio/error.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace nss {
namespace {

// Area-weighted normal tensor of the faces selected by keep(normal).
template <class Keep>
Mat3 normalTensor(const Mesh& m, Keep keep, double* area = nullptr)
{
    Mat3 M = Mat3::Zero();
    double total = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        Vec3 n = m.normal(t);
        if (n.isZero() || !keep(n)) continue;
        double a = m.area(t);
        M += a * n * n.transpose();
        total += a;
    }
    if (area) *area = total;
    return M;
}

} // namespace

RevolvedFit fitRevolved(const Mesh& m)
{
    if (m.triangles.size() < 8) throw JobError("too few triangles for a solid of revolution");
    RevolvedFit fit;
    // The axis is the normal tensor's odd eigenvector out (the wall's normals fill the plane across it).
    double total = 0;
    Eigen::SelfAdjointEigenSolver<Mat3> all(normalTensor(m, [](const Vec3&) { return true; }, &total));
    Vec3 l = all.eigenvalues();  // increasing
    Vec3 a = (l[1] - l[0]) > (l[2] - l[1]) ? Vec3(all.eigenvectors().col(0)) : Vec3(all.eigenvectors().col(2));
    // Refine on the wall alone: its normals are perpendicular to the axis.
    for (int round = 0; round < 3; ++round) {
        double wall = 0;
        Eigen::SelfAdjointEigenSolver<Mat3> es(normalTensor(m, [&](const Vec3& n) { return std::abs(n.dot(a)) < 0.3; }, &wall));
        a = es.eigenvectors().col(0);
        fit.wallShare = total > 0 ? wall / total : 0;
    }
    if (fit.wallShare < 0.2) throw JobError("the mesh has too little wall around any axis to be a solid of revolution");
    Vec3 e1, e2;
    orthonormalBasis(a, e1, e2);
    // Wall vertices: those of faces whose normal is across the axis.
    std::vector<char> onWall(m.vertices.size(), 0);
    for (size_t t = 0; t < m.triangles.size(); ++t)
        if (std::abs(m.normal(t).dot(a)) < 0.3)
            for (uint32_t v : m.triangles[t]) onWall[v] = 1;
    // Axis position: algebraic circle through the wall vertices across the axis (concentric walls agree).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (size_t v = 0; v < m.vertices.size(); ++v) {
        if (!onWall[v]) continue;
        Eigen::Vector3d row(m.vertices[v].dot(e1), m.vertices[v].dot(e2), 1.0);
        A += row * row.transpose();
        b -= row * (row.x() * row.x() + row.y() * row.y());
    }
    Eigen::Vector3d s = A.ldlt().solve(b);
    if (!s.allFinite()) throw JobError("no circular wall found");
    const Vec3 c0 = -s[0] / 2 * e1 - s[1] / 2 * e2;  // a point on the axis
    // Radii of the wall vertices, grouped at gaps over 1 mm, apart for walls facing out and walls facing
    // the axis: the outermost outward group is the wall, the outermost inward one the inside of a cup.
    std::vector<double> rOut, rIn;
    double devSum = 0, devArea = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const Vec3 n = m.normal(t);
        if (std::abs(n.dot(a)) >= 0.3) continue;
        const auto& f = m.triangles[t];
        Vec3 d = (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3 - c0;
        Vec3 radial = d - d.dot(a) * a, across = n - n.dot(a) * n;
        if (radial.norm() < 1e-9) continue;
        const bool outward = across.dot(radial) > 0;
        for (uint32_t v : f) {
            Vec3 dv = m.vertices[v] - c0;
            (outward ? rOut : rIn).push_back((dv - dv.dot(a) * a).norm());
        }
        if (outward) {
            double ang = std::atan2(across.cross(radial).norm(), across.dot(radial));
            devSum += m.area(t) * ang * ang;
            devArea += m.area(t);
        }
    }
    if (rOut.empty()) throw JobError("no outward-facing wall found");
    fit.normalDeviation = devArea > 0 ? std::sqrt(devSum / devArea) : 0;
    auto outermost = [](std::vector<double>& r, double& rms) {
        std::sort(r.begin(), r.end());
        size_t first = r.size() - 1;
        while (first > 0 && r[first] - r[first - 1] <= 0.001) --first;
        double sum = 0, ss = 0;
        for (size_t i = first; i < r.size(); ++i) sum += r[i];
        const double mean = sum / double(r.size() - first);
        for (size_t i = first; i < r.size(); ++i) ss += (r[i] - mean) * (r[i] - mean);
        rms = std::sqrt(ss / double(r.size() - first));
        return mean;
    };
    fit.radius = outermost(rOut, fit.rmsRadial);
    double rmsIn = 0;
    if (rIn.size() >= 8) fit.innerRadius = outermost(rIn, rmsIn);
    // Extent along the axis; the bottom is the end with more flat, outward-facing area.
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& v : m.vertices) {
        lo = std::min(lo, (v - c0).dot(a));
        hi = std::max(hi, (v - c0).dot(a));
    }
    const double band = 0.02 * (hi - lo) + 1e-4;
    double flatLo = 0, flatHi = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        Vec3 n = m.normal(t);
        const auto& f = m.triangles[t];
        double h = ((m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3 - c0).dot(a);
        if (n.dot(a) < -0.9 && h < lo + band) flatLo += m.area(t);
        if (n.dot(a) > 0.9 && h > hi - band) flatHi += m.area(t);
    }
    if (flatHi > flatLo) {
        a = -a;
        std::swap(lo, hi);
        lo = -lo;
        hi = -hi;
    }
    fit.axis = a;
    fit.bottomCenter = c0 + lo * a;
    fit.height = hi - lo;
    return fit;
}

BoxFit fitBox(const Mesh& m)
{
    if (m.triangles.empty()) throw JobError("empty mesh");
    // The box's axes are the eigenvectors of its area-weighted normal tensor (independent of how the
    // vertices are spread); they are then ordered by extent: length, width, thickness.
    Eigen::SelfAdjointEigenSolver<Mat3> es(normalTensor(m, [](const Vec3&) { return true; }));
    Mat3 axes = es.eigenvectors();
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (const auto& v : m.vertices) {
        Vec3 q = axes.transpose() * v;
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int i, int j) { return hi[i] - lo[i] > hi[j] - lo[j]; });
    {
        Mat3 sorted;
        Vec3 l2, h2;
        for (int k = 0; k < 3; ++k) {
            sorted.col(k) = axes.col(order[k]);
            l2[k] = lo[order[k]];
            h2[k] = hi[order[k]];
        }
        axes = sorted;
        lo = l2;
        hi = h2;
        if (axes.determinant() < 0) {
            axes.col(1) = -axes.col(1);
            std::swap(lo[1], hi[1]);
            lo[1] = -lo[1];
            hi[1] = -hi[1];
        }
    }
    BoxFit fit;
    fit.length = axes.col(0);
    fit.width = axes.col(1);
    fit.up = axes.col(2);
    fit.lengthExtent = hi[0] - lo[0];
    fit.widthExtent = hi[1] - lo[1];
    fit.thickness = hi[2] - lo[2];
    // Up is the side more surface faces (a tray's inside, a table's top over its legs).
    double up = 0;
    for (size_t t = 0; t < m.triangles.size(); ++t) up += m.area(t) * (m.normal(t).dot(fit.up) > 0.9 ? 1 : m.normal(t).dot(fit.up) < -0.9 ? -1 : 0);
    double top = hi[2];
    if (up < 0) {
        fit.up = -fit.up;
        fit.width = -fit.width;  // keep (length, width, up) right-handed
        top = -lo[2];
    }
    Vec3 centre = axes.col(0) * (lo[0] + hi[0]) / 2 + axes.col(1) * (lo[1] + hi[1]) / 2;
    fit.topCenter = centre + top * fit.up;
    return fit;
}

} // namespace nss
