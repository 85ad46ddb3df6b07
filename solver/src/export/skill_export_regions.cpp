// The TSR and MoveIt exports: regions of poses (a box of translations and rotations in a frame) that hold
// the skill. A TSR is exact where the skill's joint chain is one box of slides then turns about the axes
// of one frame, or, for any chain without couplings, a chain of regions (Berenson's TSR chains) one per
// joint; otherwise it is an outer region, grown to hold every pose of the skill, whose largest error is a
// computed bound (task_space_region.h). The file is the layout the tsr library (personalrobotics) reads:
// TSR.from_dict's T0_w and Tw_e as nested 4x4 lists and Bw as 6x2, or TSRChain.from_dict's {"tsrs": [...]}.
#include "nullspace_studio/export/skill_export.h"

#include "nullspace_studio/error.h"

#include "export/export_number.h"
#include "export/task_space_region.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace nss {
namespace {

constexpr int kRegionSamples = 20000;  // poses drawn over a region to check it
constexpr int kSkillSamples = 20000;   // poses of the skill a region is first grown to contain

using detail::exportNumber;
using detail::kPi;
using detail::PrincipalFrame;
using detail::principalFrame;
using detail::Region;
using detail::regionCoordinates;
using detail::regionPose;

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

// A number for a region: zero where rounding left a trace of it (1e-18 for a bound that is zero would
// read, in the tsr library, as a lower bound above the upper one, or an angle wrapped by a full turn).
double tidy(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }

// A 4x4 transform as the tsr library's to_dict writes it: nested row lists.
std::string matrixJson(const Pose& p)
{
    std::string out = "[";
    for (int r = 0; r < 4; ++r) {
        out += "[";
        for (int c = 0; c < 4; ++c) {
            const double v = r < 3 ? (c < 3 ? p.R(r, c) : p.t[r]) : (c == 3 ? 1 : 0);
            out += exportNumber(tidy(v)) + (c == 3 ? "]" : ", ");
        }
        out += r == 3 ? "]" : ", ";
    }
    return out;
}

// One region as TSR.to_dict writes it (T0_w, Tw_e, Bw), its keys at `indent`.
std::string regionJson(const Region& g, const std::string& indent)
{
    std::string t = indent + "\"T0_w\": " + matrixJson(g.T0w) + ",\n" + indent + "\"Tw_e\": " + matrixJson(g.Twe) + ",\n" + indent + "\"Bw\": [";
    for (int k = 0; k < 6; ++k) t += "[" + exportNumber(tidy(g.B[k][0])) + ", " + exportNumber(tidy(g.B[k][1])) + "]" + (k < 5 ? ", " : "]");
    return t;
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

// `bounded`: the errors are a computed upper bound, not the largest of samples.
std::string describe(const ExportSummary& s, bool bounded)
{
    return s.exact ? "exact"
                   : "outer approximation: its poses lie within " + exportNumber(s.errorM) + " m and " + exportNumber(s.errorRad) +
                         " rad of the skill" + (bounded ? " (a computed bound)" : "");
}

} // namespace

ExportSummary skillTsr(const NullspaceModel& nullspace, const ExportLinks& o, unsigned long long seed)
{
    Rng rng(seed);
    const std::vector<Pose> samples = skillSamples(nullspace, rng, kSkillSamples), fresh = skillSamples(nullspace, rng, 5000);
    const std::optional<JointChain> chain = nullspace.jointChain();
    ExportSummary s;
    std::vector<Region> regions;  // one region, or a chain of them
    // Exact as one region where the chain is a box of slides then turns in one frame.
    if (chain)
        if (std::optional<Region> g = detail::structuredRegion(*chain)) {
            detail::growToHold(*g, samples, 0, true);
            measure(*g, nullspace, fresh, rng, s);
            if (s.exact) regions = {*g}, s.errorM = s.errorRad = 0;  // rounding aside
        }
    // Exact as a chain of regions, one per joint, where no joint follows another.
    if (regions.empty() && chain)
        if (std::optional<std::vector<Region>> c = detail::regionChain(*chain)) {
            s = ExportSummary();
            for (int i = 0; i < kRegionSamples; ++i) {
                std::vector<std::array<double, 6>> b(c->size());
                for (size_t r = 0; r < c->size(); ++r)
                    for (int k = 0; k < 6; ++k) b[r][size_t(k)] = std::uniform_real_distribution<double>((*c)[r].B[k][0], std::nextafter((*c)[r].B[k][1], HUGE_VAL))(rng);
                const PoseResidual e = nullspace.residual(detail::chainPose(*c, b));
                s.errorM = std::max(s.errorM, e.translation), s.errorRad = std::max(s.errorRad, e.rotation);
            }
            if (s.errorM < 1e-9 && s.errorRad < 1e-9) s.errorM = s.errorRad = 0, regions = *c;
        }
    // Otherwise an outer region: the tighter (by its computed bound) of the chain's structure with axes
    // snapped and the principal axes of the skill's poses, each grown to hold every pose of the skill.
    if (regions.empty()) {
        std::vector<Region> candidates;
        if (chain)
            if (std::optional<Region> g = detail::structuredRegion(*chain)) candidates.push_back(*g);
        candidates.push_back(detail::principalRegion(samples));
        detail::growToHold(candidates.back(), samples, 0, false);
        const PoseMetric metric;
        double best = HUGE_VAL;
        for (Region& g : candidates) {
            detail::holdTheSkill(g, nullspace);
            const detail::ErrorBound e = detail::errorBound(g, nullspace);
            if (e.m + metric.lengthScale * e.rad >= best) continue;
            best = e.m + metric.lengthScale * e.rad;
            regions = {g};
            ExportSummary m;
            measure(g, nullspace, fresh, rng, m);
            s = m;
            s.exact = false;
            s.errorM = e.m, s.errorRad = e.rad;
        }
    }
    s.exact = s.errorM == 0 && s.errorRad == 0;
    const bool single = regions.size() == 1;
    std::string t = "{\n  \"format\": \"nullspace-studio.tsr\",\n  \"version\": 2,\n";
    t += "  \"comment\": " +
         quoted("Berenson's Task Space Region" + std::string(single ? "" : " chain") + " of the " + nullspace.name() + " skill: poses of " +
                o.constrainedLink + " in " + o.fixedLink +
                (single ? " are T0_w * [R(roll, pitch, yaw), (x, y, z)] * Tw_e for Bw's rows x, y, z, roll, pitch, yaw"
                        : " are T0_w(1) * X1 * Tw_e(1) * X2 * Tw_e(2) ... for Xi = [R(roll, pitch, yaw), (x, y, z)] within each "
                          "region's Bw (each region starts where the one before ends; later T0_w are identity)") +
                " (R = Rz(yaw) Ry(pitch) Rx(roll)); the layout of the tsr library's TSR" + (single ? "" : "Chain") +
                ".from_json; metres and radians") + ",\n";
    t += "  \"fixed_frame\": " + quoted(o.fixedLink) + ",\n  \"constrained_frame\": " + quoted(o.constrainedLink) + ",\n";
    t += "  \"model\": " + quoted(nullspace.name()) + ",\n";
    if (single) {
        t += regionJson(regions.front(), "  ") + ",\n";
    } else {
        // TSRChain.from_dict's keys, the older library's included: a goal region, no mimic body.
        t += "  \"sample_start\": false,\n  \"sample_goal\": true,\n  \"constrain\": false,\n";
        t += "  \"mimicbodyname\": \"NULL\",\n  \"mimicbodyjoints\": [],\n  \"tsrs\": [\n";
        for (size_t i = 0; i < regions.size(); ++i) t += "    {\n" + regionJson(regions[i], "      ") + "\n    }" + (i + 1 < regions.size() ? ",\n" : "\n");
        t += "  ],\n";
    }
    t += "  \"approximation\": " + quoted(s.exact ? "exact" : "outer") + ",\n";
    t += "  \"max_error_m\": " + exportNumber(s.errorM) + ",\n  \"max_error_rad\": " + exportNumber(s.errorRad) + ",\n";
    t += "  \"skill_samples_inside\": " + exportNumber(s.coverage) + ",\n";
    t += "  \"note\": " + quoted(describe(s, true)) + "\n}\n";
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
    t += "# " + describe(s, false) + "; it holds " + exportNumber(100 * s.coverage) + "% of fresh samples of the skill.\n";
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
