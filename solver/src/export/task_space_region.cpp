// Task Space Regions: read off a joint chain, grown to hold a skill, and their error bounded.
#include "export/task_space_region.h"

#include "nullspace_studio/export/skill_export.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>

namespace nss::detail {
namespace {

constexpr double kSnapRad = 0.05;  // axes this close to a frame's axis count as along it

// The value of an angle nearest `centre` (unwrapped).
double near(double angle, double centre) { return angle - 2 * kPi * std::round((angle - centre) / (2 * kPi)); }

} // namespace

Mat3 rpyMatrix(double roll, double pitch, double yaw)
{
    return rotAxis(Vec3::UnitZ(), yaw) * rotAxis(Vec3::UnitY(), pitch) * rotAxis(Vec3::UnitX(), roll);
}

Pose regionPose(const Region& g, const double* b)
{
    return g.T0w * Pose{rpyMatrix(b[3], b[4], b[5]), Vec3(b[0], b[1], b[2])} * g.Twe;
}

void regionCoordinates(const Region& g, const Pose& x, double* b)
{
    const Pose w = g.T0w.inverse() * x * g.Twe.inverse();
    const Vec3 rpy = urdfRpy(w.R);
    for (int k = 0; k < 3; ++k) b[k] = w.t[k], b[3 + k] = near(rpy[k], 0.5 * (g.B[3 + k][0] + g.B[3 + k][1]));
}

// The skill's joint chain read as a TSR: slides (and constant shifts) first, then up to three turns about
// the z, y and x axes of one frame, in that order (a slide along a turn's axis commutes past it).
std::optional<Region> structuredRegion(const JointChain& chain)
{
    if (chain.hasMimics()) return std::nullopt;
    std::vector<const ChainJoint*> slides, turns;
    Pose pre, pending;
    Vec3 offset = Vec3::Zero();
    bool first = true;
    for (const ChainJoint& j : chain.joints) {
        pending = pending * j.origin;
        if (j.type == ChainJoint::Type::Fixed) continue;
        if (first) {
            pre = pending;
            first = false;
        } else {
            if ((pending.R - Mat3::Identity()).norm() > 1e-12) return std::nullopt;
            if (pending.t.norm() > 1e-12) {
                if (!turns.empty()) return std::nullopt;
                offset += pending.t;
            }
        }
        pending = Pose();
        if (j.type == ChainJoint::Type::Prismatic) {
            for (const ChainJoint* t : turns)
                if (t->axis.cross(j.axis).norm() > 1e-9) return std::nullopt;
            slides.push_back(&j);
        } else {
            turns.push_back(&j);
        }
    }
    if (turns.size() > 3) return std::nullopt;
    const Pose post = first ? Pose() : pending;
    if (first) pre = pending;  // no moving joint: a single pose
    // The frame: turns take z, y, x in order; slides take what is left.
    std::optional<Vec3> axes[3];
    for (size_t i = 0; i < turns.size(); ++i) axes[2 - i] = turns[i]->axis;
    for (const ChainJoint* s : slides) {
        bool along = false;
        for (const auto& a : axes) along = along || (a && std::abs(a->dot(s->axis)) > std::cos(kSnapRad));
        if (along) continue;
        for (const auto& a : axes)
            if (a && std::abs(a->dot(s->axis)) > std::sin(kSnapRad)) return std::nullopt;  // oblique
        for (int k = 0; k < 3; ++k)
            if (!axes[k]) {
                axes[k] = s->axis;
                break;
            }
    }
    // Complete and orthonormalise, z first, keeping the assigned directions' senses.
    Vec3 z = axes[2] ? *axes[2] : Vec3::UnitZ(), x, y;
    if (!axes[2] && axes[0] && axes[1]) z = axes[0]->cross(*axes[1]);
    else if (!axes[2] && axes[0]) { Vec3 e1, e2; orthonormalBasis(*axes[0], e1, e2); z = e2; }
    else if (!axes[2] && axes[1]) { Vec3 e1, e2; orthonormalBasis(*axes[1], e1, e2); z = e1; }
    z.normalize();
    Vec3 yWant = axes[1] ? *axes[1] : axes[0] ? z.cross(*axes[0]) : Vec3::Zero();
    if (yWant.norm() < 1e-9) { Vec3 e1, e2; orthonormalBasis(z, e1, e2); yWant = e2; }
    y = (yWant - yWant.dot(z) * z).normalized();
    x = y.cross(z);
    if (axes[0] && x.dot(*axes[0]) < 0 && !axes[1]) y = -y, x = -x;  // x along the slide that chose it
    Mat3 Q;
    Q << x, y, z;
    Region g;
    g.T0w = pre * Pose{Q, Vec3::Zero()};
    g.Twe = Pose{Q.transpose(), Vec3::Zero()} * post;
    for (int k = 0; k < 3; ++k) g.B[k][0] = g.B[k][1] = offset.dot(Q.col(k));
    auto roleOf = [&](const Vec3& a, double& sign) {
        for (int k = 0; k < 3; ++k) {
            const double d = a.dot(Q.col(k));
            if (std::abs(d) > std::cos(kSnapRad)) { sign = d > 0 ? 1 : -1; return k; }
        }
        return -1;
    };
    for (const ChainJoint* s : slides) {
        double sign = 1;
        const int k = roleOf(s->axis, sign);
        if (k < 0) return std::nullopt;
        g.B[k][0] += std::min(sign * s->lo, sign * s->hi);
        g.B[k][1] += std::max(sign * s->lo, sign * s->hi);
    }
    for (size_t i = 0; i < turns.size(); ++i) {
        double sign = 1;
        const int k = roleOf(turns[i]->axis, sign);
        if (k != int(2 - i)) return std::nullopt;
        double* row = g.B[3 + k];  // roll about x, pitch about y, yaw about z
        if (turns[i]->continuous) row[0] = -kPi, row[1] = kPi;
        else row[0] = std::min(sign * turns[i]->lo, sign * turns[i]->hi), row[1] = std::max(sign * turns[i]->lo, sign * turns[i]->hi);
    }
    return g;
}

PrincipalFrame principalFrame(const std::vector<Pose>& poses)
{
    PrincipalFrame f;
    for (const auto& p : poses) f.centre += p.t;
    f.centre /= double(poses.size());
    Mat3 C = Mat3::Zero();
    std::vector<Mat3> Rs;
    for (const auto& p : poses) {
        C += (p.t - f.centre) * (p.t - f.centre).transpose();
        Rs.push_back(p.R);
    }
    Eigen::SelfAdjointEigenSolver<Mat3> eig(C);
    f.axes = eig.eigenvectors().rowwise().reverse();
    if (f.axes.determinant() < 0) f.axes.col(2) = -f.axes.col(2);
    f.meanRotation = meanRotation(Rs.data(), Rs.size());
    return f;
}

Region principalRegion(const std::vector<Pose>& samples)
{
    const PrincipalFrame f = principalFrame(samples);
    Region g;
    g.T0w = Pose{f.axes, f.centre};
    g.Twe = Pose{Mat3(f.axes.transpose() * f.meanRotation), Vec3::Zero()};
    return g;
}

// Grows the bounds to hold every sample (angles unwrapped about each row's centre); `margin` widens each
// row by that share of its span (a region from samples alone would miss the set's last sliver).
void growToHold(Region& g, const std::vector<Pose>& samples, double margin, bool seeded)
{
    bool firstSample = !seeded;
    for (const auto& s : samples) {
        double b[6];
        regionCoordinates(g, s, b);
        for (int k = 0; k < 6; ++k) {
            if (firstSample) g.B[k][0] = g.B[k][1] = b[k];
            g.B[k][0] = std::min(g.B[k][0], b[k]);
            g.B[k][1] = std::max(g.B[k][1], b[k]);
        }
        firstSample = false;
    }
    for (int k = 0; k < 6; ++k) {
        const double span = g.B[k][1] - g.B[k][0];
        g.B[k][0] -= margin * span;
        g.B[k][1] += margin * span;
    }
    for (int k = 3; k < 6; ++k)
        if (g.B[k][1] - g.B[k][0] >= 2 * kPi - 1e-9) g.B[k][0] = -kPi, g.B[k][1] = kPi;
    g.B[4][0] = std::max(g.B[4][0], -kPi / 2);  // pitch
    g.B[4][1] = std::min(g.B[4][1], kPi / 2);
}

Pose chainPose(const std::vector<Region>& chain, const std::vector<std::array<double, 6>>& b)
{
    Pose x = chain.front().T0w;
    for (size_t i = 0; i < chain.size(); ++i)
        x = x * Pose{rpyMatrix(b[i][3], b[i][4], b[i][5]), Vec3(b[i][0], b[i][1], b[i][2])} * chain[i].Twe;
    return x;
}

std::optional<std::vector<Region>> regionChain(const JointChain& chain)
{
    if (chain.hasMimics()) return std::nullopt;
    // Joint i moves as Q_i X_i Q_i^T, with Q_i turning the region's x axis (a slide) or z axis (a turn)
    // onto the joint's axis; so O_1 M_1 O_2 M_2 ... O_post = (O_1 Q_1) X_1 (Q_1^T O_2 Q_2) X_2 ... (Q_n^T O_post).
    std::vector<Region> out;
    Pose pending;
    Mat3 previous = Mat3::Identity();
    for (const ChainJoint& j : chain.joints) {
        pending = pending * j.origin;
        if (j.type == ChainJoint::Type::Fixed) continue;
        Vec3 e1, e2;
        orthonormalBasis(j.axis, e1, e2);
        Mat3 Q;
        if (j.type == ChainJoint::Type::Prismatic) Q << j.axis, e1, e2;  // x along the slide
        else Q << e1, e2, j.axis;                                         // z along the turn
        if (Q.determinant() < 0) Q.col(1) = -Q.col(1);
        Region g;
        if (out.empty()) g.T0w = pending * Pose{Q, Vec3::Zero()};
        else out.back().Twe = Pose{previous.transpose(), Vec3::Zero()} * pending * Pose{Q, Vec3::Zero()};
        double* row = j.type == ChainJoint::Type::Prismatic ? g.B[0] : g.B[5];
        if (j.continuous) row[0] = -kPi, row[1] = kPi;
        else row[0] = j.lo, row[1] = j.hi;
        out.push_back(g);
        previous = Q;
        pending = Pose();
    }
    if (out.empty()) {
        Region g;
        g.T0w = pending;  // no moving joint: one pose
        out.push_back(g);
    } else {
        out.back().Twe = Pose{previous.transpose(), Vec3::Zero()} * pending;
    }
    return out;
}

void holdTheSkill(Region& g, const NullspaceModel& skill)
{
    const int dof = skill.dof();
    if (dof == 0) return growToHold(g, {skill.fromCoordinates(nullptr)}, 0, true);
    const int n = std::max(3, int(std::floor(std::pow(60000.0, 1.0 / dof))));
    std::vector<double> lo(static_cast<size_t>(dof)), step(static_cast<size_t>(dof));
    for (int d = 0; d < dof; ++d) {
        const Coordinate& c = skill.coordinates()[size_t(d)];
        const double span = c.fullCircle() ? 2 * kPi : c.hi - c.lo;
        lo[size_t(d)] = c.lo;
        step[size_t(d)] = span / (c.fullCircle() ? n : n - 1);
    }
    long total = 1;
    for (int d = 0; d < dof; ++d) total *= n;
    // The region's coordinates at every grid point, angles unwrapped about the rows' middles as seeded.
    std::vector<std::array<double, 6>> at(static_cast<size_t>(total));
    std::vector<Pose> poses(static_cast<size_t>(total));
    std::vector<double> xi(static_cast<size_t>(dof));
    for (long i = 0; i < total; ++i) {
        long rest = i;
        for (int d = 0; d < dof; ++d, rest /= n) xi[size_t(d)] = lo[size_t(d)] + step[size_t(d)] * double(rest % n);
        poses[size_t(i)] = skill.fromCoordinates(xi.data());
    }
    growToHold(g, poses, 0, true);
    for (long i = 0; i < total; ++i) regionCoordinates(g, poses[size_t(i)], at[size_t(i)].data());
    // Between neighbours a row changes by at most its largest change along one grid step: widen by that.
    double pad[6] = {};
    long stride = 1;
    for (int d = 0; d < dof; ++d, stride *= n) {
        const bool wraps = skill.coordinates()[size_t(d)].fullCircle();
        for (long i = 0; i < total; ++i) {
            const long k = (i / stride) % n;
            if (k == n - 1 && !wraps) continue;
            const long j = k == n - 1 ? i - (n - 1) * stride : i + stride;
            for (int r = 0; r < 6; ++r) {
                double delta = at[size_t(j)][size_t(r)] - at[size_t(i)][size_t(r)];
                if (r >= 3) delta = near(delta, 0);
                pad[r] = std::max(pad[r], std::abs(delta));
            }
        }
    }
    for (int r = 0; r < 6; ++r) g.B[r][0] -= pad[r], g.B[r][1] += pad[r];
    for (int r = 3; r < 6; ++r)
        if (g.B[r][1] - g.B[r][0] >= 2 * kPi - 1e-9) g.B[r][0] = -kPi, g.B[r][1] = kPi;
    g.B[4][0] = std::max(g.B[4][0], -kPi / 2);
    g.B[4][1] = std::min(g.B[4][1], kPi / 2);
}

ErrorBound boundOverBox(const double* lo, const double* hi, const std::function<Pose(const double*)>& poseAt,
                        const std::function<std::pair<double, double>(const double*)>& moveWithin, const NullspaceModel& skill,
                        long budget, double goalM, double goalRad)
{
    struct Cell
    {
        double lo[6], hi[6];
        double boundM, boundRad;
    };
    ErrorBound out;
    auto evaluate = [&](Cell& c) {
        double mid[6], half[6];
        for (int k = 0; k < 6; ++k) mid[k] = 0.5 * (c.lo[k] + c.hi[k]), half[k] = 0.5 * (c.hi[k] - c.lo[k]);
        const PoseResidual r = skill.residual(poseAt(mid));
        const auto [moveM, turn] = moveWithin(half);
        ++out.evaluations;
        out.seenM = std::max(out.seenM, r.translation), out.seenRad = std::max(out.seenRad, r.rotation);
        c.boundM = r.translation + moveM;
        c.boundRad = r.rotation + turn;
    };
    // A first grid over the free rows (at most 512 cells); then, for the translation bound and then for the
    // rotation bound, the worst cell split in halves along the row that moves it most, until the bound is
    // within 2% of what the cells' centres have shown (or below the goal), or the budget is spent.
    std::vector<int> free;
    for (int k = 0; k < 6; ++k)
        if (hi[k] > lo[k]) free.push_back(k);
    const int parts = free.empty() ? 1 : std::max(1, int(std::floor(std::pow(512.0, 1.0 / double(free.size())))));
    std::vector<Cell> cells;
    long total = 1;
    for (size_t f = 0; f < free.size(); ++f) total *= parts;
    for (long i = 0; i < total; ++i) {
        Cell c;
        for (int k = 0; k < 6; ++k) c.lo[k] = lo[k], c.hi[k] = hi[k];
        long rest = i;
        for (int k : free) {
            const double w = (hi[k] - lo[k]) / parts;
            const long part = rest % parts;
            rest /= parts;
            c.lo[k] = lo[k] + w * double(part), c.hi[k] = part == parts - 1 ? hi[k] : c.lo[k] + w;
        }
        evaluate(c);
        cells.push_back(c);
    }
    for (const bool translation : {true, false}) {
        auto bound = [&](const Cell& c) { return translation ? c.boundM : c.boundRad; };
        auto less = [&](const Cell& a, const Cell& b) { return bound(a) < bound(b); };
        std::make_heap(cells.begin(), cells.end(), less);
        const long stop = out.evaluations + budget;
        while (out.evaluations + 2 <= stop) {
            const double seen = translation ? out.seenM : out.seenRad, goal = translation ? goalM : goalRad;
            if (bound(cells.front()) <= std::max(1.02 * seen + 1e-9, goal)) break;
            std::pop_heap(cells.begin(), cells.end(), less);
            const Cell worst = cells.back();
            cells.pop_back();
            int split = free.empty() ? 0 : free.front();
            double widest = -1;
            for (int k : free) {
                double half[6] = {};
                half[k] = 0.5 * (worst.hi[k] - worst.lo[k]);
                const auto [m, rad] = moveWithin(half);
                if (const double w = translation ? m : rad; w > widest) widest = w, split = k;
            }
            Cell a = worst, b = worst;
            a.hi[split] = b.lo[split] = 0.5 * (worst.lo[split] + worst.hi[split]);
            evaluate(a), evaluate(b);
            for (const Cell& c : {a, b}) {
                cells.push_back(c);
                std::push_heap(cells.begin(), cells.end(), less);
            }
        }
    }
    for (const Cell& c : cells) out.m = std::max(out.m, c.boundM), out.rad = std::max(out.rad, c.boundRad);
    return out;
}

ErrorBound errorBound(const Region& g, const NullspaceModel& skill)
{
    // Within a cell a pose moves at most 1 m per metre of x, y, z; per radian of roll, pitch or yaw it
    // turns at most 1 rad (each is a turn about a unit axis) and its origin moves the lever of Tw_e.
    const double lever = g.Twe.t.norm();
    double lo[6], hi[6];
    for (int k = 0; k < 6; ++k) lo[k] = g.B[k][0], hi[k] = g.B[k][1];
    return boundOverBox(
        lo, hi, [&](const double* b) { return regionPose(g, b); },
        [&](const double* half) {
            const double turn = half[3] + half[4] + half[5];
            return std::pair<double, double>{half[0] + half[1] + half[2] + lever * turn, turn};
        },
        skill, 80000, 0, 0);
}

} // namespace nss::detail
