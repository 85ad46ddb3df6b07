// The TSR and MoveIt exports: regions of poses (a box of translations and rotations in a frame) that hold
// the skill. Each region is built to contain every sampled pose of the skill (an outer approximation),
// and its error is measured, not assumed: the largest distance from the skill of poses sampled over the
// region. A TSR is exact (error 0) where the skill's joint chain is a box of slides then turns about the
// axes of one frame; otherwise the tighter of that structure (axes snapped) and a principal-axes box wins.
#include "nullspace_studio/export/skill_export.h"

#include "nullspace_studio/error.h"

#include "export/export_number.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace nss {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRegionSamples = 20000;  // poses drawn over a region to measure its error
constexpr int kSkillSamples = 20000;   // poses of the skill a region is grown to contain
constexpr double kSnapRad = 0.05;      // axes this close to a frame's axis count as along it

using detail::exportNumber;

Mat3 rpyMatrix(double roll, double pitch, double yaw)
{
    return rotAxis(Vec3::UnitZ(), yaw) * rotAxis(Vec3::UnitY(), pitch) * rotAxis(Vec3::UnitX(), roll);
}

// The value of an angle nearest `centre` (unwrapped).
double near(double angle, double centre) { return angle - 2 * kPi * std::round((angle - centre) / (2 * kPi)); }

// Berenson's TSR: poses T0_w * (R(rpy), xyz) * Tw_e for (x, y, z, roll, pitch, yaw) within B.
struct Region
{
    Pose T0w, Twe;
    double B[6][2] = {};
};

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

// Where poses lie: their centroid, the principal axes of their positions (right-handed, largest spread
// first) and their mean rotation.
struct PrincipalFrame
{
    Vec3 centre = Vec3::Zero();
    Mat3 axes = Mat3::Identity(), meanRotation = Mat3::Identity();
};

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

// How far the region's poses reach beyond the skill, and the share of fresh skill samples it holds.
void measure(const Region& g, const NullspaceModel& skill, const std::vector<Pose>& fresh, Rng& rng, ExportSummary& s)
{
    s.errorM = s.errorRad = 0;
    for (int i = 0; i < kRegionSamples; ++i) {
        double b[6];
        for (int k = 0; k < 6; ++k) b[k] = std::uniform_real_distribution<double>(g.B[k][0], std::nextafter(g.B[k][1], HUGE_VAL))(rng);
        const PoseResidual r = skill.residual(regionPose(g, b));
        s.errorM = std::max(s.errorM, r.translation);
        s.errorRad = std::max(s.errorRad, r.rotation);
    }
    long inside = 0;
    for (const auto& p : fresh) {
        double b[6];
        regionCoordinates(g, p, b);
        bool in = true;
        for (int k = 0; k < 6; ++k) in = in && b[k] >= g.B[k][0] - 1e-9 && b[k] <= g.B[k][1] + 1e-9;
        inside += in;
    }
    s.coverage = fresh.empty() ? 1 : double(inside) / double(fresh.size());
    s.exact = s.errorM < 1e-9 && s.errorRad < 1e-9 && s.coverage == 1;
}

std::vector<Pose> skillSamples(const NullspaceModel& skill, Rng& rng, int n)
{
    std::vector<Pose> v;
    for (int i = 0; i < n; ++i) v.push_back(skill.sample(rng));
    return v;
}

std::string matrixJson(const Pose& p)
{
    std::string out = "[";
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const double v = r < 3 ? (c < 3 ? p.R(r, c) : p.t[r]) : (c == 3 ? 1 : 0);
            out += exportNumber(v) + (r == 3 && c == 3 ? "]" : ", ");
        }
    return out;
}

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string describe(const ExportSummary& s)
{
    return s.exact ? "exact" : "outer approximation: its poses lie within " + exportNumber(s.errorM) + " m and " + exportNumber(s.errorRad) +
                                   " rad of the skill";
}

} // namespace

ExportSummary skillTsr(const NullspaceModel& nullspace, const ExportLinks& o, unsigned long long seed)
{
    Rng rng(seed);
    const std::vector<Pose> samples = skillSamples(nullspace, rng, kSkillSamples), fresh = skillSamples(nullspace, rng, 5000);
    std::vector<std::pair<Region, ExportSummary>> candidates;
    if (const auto chain = nullspace.jointChain())
        if (auto g = structuredRegion(*chain)) {
            growToHold(*g, samples, 0, true);
            candidates.push_back({*g, {}});
        }
    Region p = principalRegion(samples);
    growToHold(p, samples, 0.02, false);
    candidates.push_back({p, {}});
    for (auto& [g, s] : candidates) {
        measure(g, nullspace, fresh, rng, s);
        if (!s.exact && s.coverage < 1) {  // axes snapped: the samples' extent is not quite the set's
            growToHold(g, fresh, 0.001, true);
            measure(g, nullspace, skillSamples(nullspace, rng, 5000), rng, s);
        }
    }
    const auto best = std::min_element(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
        const PoseMetric m;
        return a.second.errorM + m.lengthScale * a.second.errorRad < b.second.errorM + m.lengthScale * b.second.errorRad;
    });
    const Region& g = best->first;
    ExportSummary s = best->second;
    std::string t = "{\n  \"format\": \"nullspace-studio.tsr\",\n  \"version\": 1,\n";
    t += "  \"comment\": " + quoted("Berenson's Task Space Region of the " + nullspace.name() + " skill: poses of " + o.constrainedLink +
                                     " in " + o.fixedLink + " are T0_w * [R(roll, pitch, yaw), (x, y, z)] * Tw_e for Bw's rows x, y, z, "
                                     "roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)); 4x4 matrices row-major, metres and radians") + ",\n";
    t += "  \"fixed_frame\": " + quoted(o.fixedLink) + ",\n  \"constrained_frame\": " + quoted(o.constrainedLink) + ",\n";
    t += "  \"model\": " + quoted(nullspace.name()) + ",\n";
    t += "  \"T0_w\": " + matrixJson(g.T0w) + ",\n  \"Tw_e\": " + matrixJson(g.Twe) + ",\n  \"Bw\": [";
    for (int k = 0; k < 6; ++k) t += "[" + exportNumber(g.B[k][0]) + ", " + exportNumber(g.B[k][1]) + "]" + (k < 5 ? ", " : "]");
    t += ",\n  \"approximation\": " + quoted(s.exact ? "exact" : "outer") + ",\n";
    t += "  \"max_error_m\": " + exportNumber(s.errorM) + ",\n  \"max_error_rad\": " + exportNumber(s.errorRad) + ",\n";
    t += "  \"skill_samples_inside\": " + exportNumber(s.coverage) + ",\n";
    t += "  \"note\": " + quoted(describe(s)) + "\n}\n";
    s.text = t;
    return s;
}

ExportSummary skillMoveItConstraints(const NullspaceModel& nullspace, const ExportLinks& o, unsigned long long seed)
{
    Rng rng(seed);
    const std::vector<Pose> samples = skillSamples(nullspace, rng, kSkillSamples), fresh = skillSamples(nullspace, rng, 5000);
    const PrincipalFrame f = principalFrame(samples);
    const Vec3& c = f.centre;
    const Mat3& axes = f.axes;
    const Mat3& Rm = f.meanRotation;
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = -lo, tol = Vec3::Zero();
    for (const auto& p : samples) {
        const Vec3 u = axes.transpose() * (p.t - c), w = logSO3(Rm.transpose() * p.R);
        lo = lo.cwiseMin(u);
        hi = hi.cwiseMax(u);
        tol = tol.cwiseMax(w.cwiseAbs());
    }
    // MoveIt needs a box of some size and tolerances above zero: at least 1 mm and 1 mrad.
    const Vec3 centre = c + axes * (0.5 * (lo + hi));
    const Vec3 dims = ((hi - lo) * 1.02).cwiseMax(1e-3), tolerance = (tol * 1.02).cwiseMax(1e-3).cwiseMin(kPi);
    ExportSummary s;
    s.errorM = s.errorRad = 0;
    for (int i = 0; i < kRegionSamples; ++i) {
        Vec3 u, w;
        for (int k = 0; k < 3; ++k) {
            u[k] = std::uniform_real_distribution<double>(-0.5, 0.5)(rng) * dims[k];
            w[k] = std::uniform_real_distribution<double>(-1, 1)(rng) * tolerance[k];
        }
        const PoseResidual r = nullspace.residual({Rm * expSO3(w), centre + axes * u});
        s.errorM = std::max(s.errorM, r.translation);
        s.errorRad = std::max(s.errorRad, r.rotation);
    }
    long inside = 0;
    for (const auto& p : fresh) {
        const Vec3 u = axes.transpose() * (p.t - centre), w = logSO3(Rm.transpose() * p.R);
        inside += (u.cwiseAbs().array() <= 0.5 * dims.array() + 1e-9).all() && (w.cwiseAbs().array() <= tolerance.array() + 1e-9).all();
    }
    s.coverage = double(inside) / double(fresh.size());
    s.exact = s.errorM < 1e-9 && s.errorRad < 1e-9 && s.coverage == 1;
    const Quat qb(axes), qo(Rm);
    auto quat = [](const Quat& q) {
        return "{x: " + exportNumber(q.x()) + ", y: " + exportNumber(q.y()) + ", z: " + exportNumber(q.z()) + ", w: " + exportNumber(q.w()) + "}";
    };
    std::string t;
    t += "# moveit_msgs/Constraints for the " + nullspace.name() + " skill of " + o.constrainedLink + " in " + o.fixedLink + ".\n";
    t += "# " + describe(s) + "; it holds " + exportNumber(100 * s.coverage) + "% of fresh samples of the skill.\n";
    t += "# Position: the link's origin in an oriented box; orientation: rotation-vector tolerances about the skill's mean.\n";
    t += "name: " + quoted(o.fixedLink + "_" + o.constrainedLink + "_skill") + "\n";
    t += "joint_constraints: []\n";
    t += "position_constraints:\n";
    t += "  - header: {frame_id: " + quoted(o.fixedLink) + "}\n";
    t += "    link_name: " + quoted(o.constrainedLink) + "\n";
    t += "    target_point_offset: {x: 0, y: 0, z: 0}\n";
    t += "    constraint_region:\n";
    t += "      primitives:\n";
    t += "        - type: 1  # BOX\n";
    t += "          dimensions: [" + exportNumber(dims.x()) + ", " + exportNumber(dims.y()) + ", " + exportNumber(dims.z()) + "]\n";
    t += "      primitive_poses:\n";
    t += "        - position: {x: " + exportNumber(centre.x()) + ", y: " + exportNumber(centre.y()) + ", z: " + exportNumber(centre.z()) + "}\n";
    t += "          orientation: " + quat(qb) + "\n";
    t += "      meshes: []\n      mesh_poses: []\n";
    t += "    weight: 1.0\n";
    t += "orientation_constraints:\n";
    t += "  - header: {frame_id: " + quoted(o.fixedLink) + "}\n";
    t += "    orientation: " + quat(qo) + "\n";
    t += "    link_name: " + quoted(o.constrainedLink) + "\n";
    t += "    absolute_x_axis_tolerance: " + exportNumber(tolerance.x()) + "\n";
    t += "    absolute_y_axis_tolerance: " + exportNumber(tolerance.y()) + "\n";
    t += "    absolute_z_axis_tolerance: " + exportNumber(tolerance.z()) + "\n";
    t += "    parameterization: 1  # ROTATION_VECTOR\n";
    t += "    weight: 1.0\n";
    t += "visibility_constraints: []\n";
    s.text = t;
    return s;
}

} // namespace nss
