// The TSR and MoveIt exports: regions of poses (a box of translations and rotations in a frame) that hold
// the skill. A TSR is exact where the skill's joint chain is one box of slides then turns about the axes
// of one frame, or, for any chain without couplings, a chain of regions (Berenson's TSR chains) one per
// joint; otherwise it is an outer region, grown to hold every pose of the skill, whose largest error is a
// computed bound (task_space_region.h). The file is the layout the tsr library (personalrobotics) reads:
// TSR.from_dict's T0_w and Tw_e as nested 4x4 lists and Bw as 6x2, or TSRChain.from_dict's {"tsrs": [...]}.
#include "nullspace_studio/export/skill_export.h"

#include "nullspace_studio/error.h"

#include "export/export_number.h"
#include "export/orientation_box.h"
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

// The share of fresh skill samples inside the region.
double coverage(const Region& g, const std::vector<Pose>& fresh)
{
    long inside = 0;
    for (const auto& p : fresh) {
        double b[6];
        regionCoordinates(g, p, b);
        bool in = true;
        for (int k = 0; k < 6; ++k) in = in && b[k] >= g.B[k][0] - 1e-9 && b[k] <= g.B[k][1] + 1e-9;
        inside += in;
    }
    return fresh.empty() ? 1 : double(inside) / double(fresh.size());
}

// How far the region's poses reach beyond the skill (the largest of samples drawn over it), and its coverage.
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
    s.coverage = coverage(g, fresh);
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
            s = ExportSummary();  // its errors are the bound's, not the largest of samples
            s.coverage = coverage(g, fresh);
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
    // MoveIt samples a goal's position uniformly in its box and its orientation within the rotation-vector
    // tolerances: one alternative where one holds the skill within 5 mm and 3 degrees, else as many as
    // that takes (goal_constraints is an OR).
    constexpr double kGoalM = 0.005, kGoalRad = 3 * kPi / 180;
    constexpr size_t kMostAlternatives = 400;
    const std::vector<detail::OrientedBox> boxes = detail::coverWithBoxes(nullspace, kGoalM, kGoalRad, kMostAlternatives);
    Rng rng(seed);
    const std::vector<Pose> fresh = skillSamples(nullspace, rng, 5000);
    ExportSummary s;
    s.errorM = s.errorRad = 0;
    for (const auto& b : boxes) s.errorM = std::max(s.errorM, b.errorM), s.errorRad = std::max(s.errorRad, b.errorRad);
    long inside = 0;
    for (const auto& p : fresh)
        inside += std::any_of(boxes.begin(), boxes.end(), [&](const detail::OrientedBox& b) {
            const Vec3 u = b.axes.transpose() * (p.t - b.centre), w = logSO3(b.target.transpose() * p.R);
            return (u.cwiseAbs().array() <= 0.5 * b.dims.array() + 1e-9).all() && (w.cwiseAbs().array() <= b.tolerance.array() + 1e-9).all();
        });
    s.coverage = double(inside) / double(fresh.size());
    s.exact = false;
    auto quat = [](const Mat3& R) {
        const Quat q(R);
        return "{x: " + exportNumber(q.x()) + ", y: " + exportNumber(q.y()) + ", z: " + exportNumber(q.z()) + ", w: " + exportNumber(q.w()) + "}";
    };
    // One moveit_msgs/Constraints message, its keys at `at`.
    auto constraints = [&](const detail::OrientedBox& b, const std::string& name, const std::string& at) {
        std::string t;
        t += at + "name: " + quoted(name) + "\n";
        t += at + "joint_constraints: []\n";
        t += at + "position_constraints:\n";
        t += at + "  - header: {frame_id: " + quoted(o.fixedLink) + "}\n";
        t += at + "    link_name: " + quoted(o.constrainedLink) + "\n";
        t += at + "    target_point_offset: {x: 0, y: 0, z: 0}\n";
        t += at + "    constraint_region:\n";
        t += at + "      primitives:\n";
        t += at + "        - type: 1  # BOX\n";
        t += at + "          dimensions: [" + exportNumber(b.dims.x()) + ", " + exportNumber(b.dims.y()) + ", " + exportNumber(b.dims.z()) + "]\n";
        t += at + "      primitive_poses:\n";
        t += at + "        - position: {x: " + exportNumber(b.centre.x()) + ", y: " + exportNumber(b.centre.y()) + ", z: " + exportNumber(b.centre.z()) + "}\n";
        t += at + "          orientation: " + quat(b.axes) + "\n";
        t += at + "      meshes: []\n" + at + "      mesh_poses: []\n";
        t += at + "    weight: 1.0\n";
        t += at + "orientation_constraints:\n";
        t += at + "  - header: {frame_id: " + quoted(o.fixedLink) + "}\n";
        t += at + "    orientation: " + quat(b.target) + "\n";
        t += at + "    link_name: " + quoted(o.constrainedLink) + "\n";
        t += at + "    absolute_x_axis_tolerance: " + exportNumber(b.tolerance.x()) + "\n";
        t += at + "    absolute_y_axis_tolerance: " + exportNumber(b.tolerance.y()) + "\n";
        t += at + "    absolute_z_axis_tolerance: " + exportNumber(b.tolerance.z()) + "\n";
        t += at + "    parameterization: 1  # ROTATION_VECTOR\n";
        t += at + "    weight: 1.0\n";
        t += at + "visibility_constraints: []\n";
        return t;
    };
    const std::string name = o.fixedLink + "_" + o.constrainedLink + "_skill";
    std::string t;
    t += "# moveit_msgs/Constraints for the " + nullspace.name() + " skill of " + o.constrainedLink + " in " + o.fixedLink + ".\n";
    if (boxes.size() > 1)
        t += "# " + std::to_string(boxes.size()) + " alternatives under goal_constraints (MoveIt takes any one of them): no single box\n"
             "# and orientation tolerance holds the skill within 5 mm and 3 degrees, these together do.\n";
    t += "# " + describe(s, true) + "; it holds " + exportNumber(100 * s.coverage) + "% of fresh samples of the skill.\n";
    t += "# Position: the link's origin in an oriented box; orientation: rotation-vector tolerances about the target.\n";
    if (boxes.size() == 1) {
        t += constraints(boxes.front(), name, "");
    } else {
        t += "goal_constraints:\n";
        for (size_t i = 0; i < boxes.size(); ++i) {
            t += "  # alternative " + std::to_string(i + 1) + ": within " + exportNumber(boxes[i].errorM) + " m and " +
                 exportNumber(boxes[i].errorRad) + " rad of the skill\n";
            std::string c = constraints(boxes[i], name + "_" + std::to_string(i + 1), "    ");
            c.replace(0, 4, "  - ");
            t += c;
        }
    }
    s.text = t;
    return s;
}

} // namespace nss
