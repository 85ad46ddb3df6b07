#include "nullspace_studio/fitting/fit_job.h"

#include "nullspace_studio/fitting/marker_bodies.h"
#include "nullspace_studio/io/take_io.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/skill_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace nss {
namespace {

std::string fmt(double v, int decimals)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

// Which detected demonstrations `model` explains (most of their frames within the thresholds).
std::vector<char> rangesExplained(const NullspaceModel& model, const FitOutcome& out, const SelectionOptions& sel)
{
    std::vector<char> keepRange(out.segments.size(), 1);
    for (size_t k = 0; k < out.segments.size(); ++k) {
        const FrameRange& r = out.segments[k];
        size_t n = 0, in = 0;
        for (size_t i = 0; i < out.used.size(); ++i)
            if (out.used.take[i] == r.take && out.used.frame[i] >= r.first && out.used.frame[i] <= r.last) {
                auto res = model.residual(out.used.poses[i], false);
                ++n, in += res.translation <= sel.maxTranslation && res.rotation <= sel.maxRotation;
            }
        if (2 * in < n) keepRange[k] = 0;
    }
    return keepRange;
}

// Detected holds that the chosen model does not explain (a pause on the way, not a demonstration) are
// left out and the model chosen again from the others. But first, of the accepted models the one that
// explains the most holds is chosen, among those of the chosen one's DoF or, where a consensus chose
// the holds, of up to its model's DoF (it judged them all: a model that fits the frames a little better,
// or a helix through seven of nine grasps, may yet miss whole demonstrations the cylinder explains).
void dropHoldsOffTheSet(FitOutcome& out, const SelectionOptions& sel)
{
    auto offCount = [](const std::vector<char>& keep) { return size_t(std::count(keep.begin(), keep.end(), 0)); };
    std::vector<char> keepRange = rangesExplained(*out.best()->model, out, sel);
    int dof = out.best()->model->dof();
    if (!out.detection.model.empty())
        if (const auto consensus = makeModel(out.detection.model)) dof = std::max(dof, consensus->dof());
    const size_t first = size_t(out.selection.chosen);
    size_t most = first;
    for (size_t c = 0; c < out.selection.candidates.size() && offCount(keepRange) > 0; ++c) {
        const CandidateFit& other = out.selection.candidates[c];
        if (c == first || !other.accepted || other.model->dof() > dof) continue;
        std::vector<char> keep = rangesExplained(*other.model, out, sel);
        if (offCount(keep) < offCount(keepRange)) most = c, keepRange = std::move(keep);
    }
    if (most != first) {
        chooseCandidate(out.selection, most, out.used.poses, sel);
        if (!out.best()->accepted) {  // scored on every pose now, it falls short: the first choice stays
            chooseCandidate(out.selection, first, out.used.poses, sel);
            keepRange = rangesExplained(*out.best()->model, out, sel);
        }
    }
    const NullspaceModel& model = *out.best()->model;
    const size_t dropped = offCount(keepRange);
    if (dropped == 0 || out.segments.size() - dropped < 3) return;
    std::vector<FrameRange> segments;
    std::vector<double> confidence;
    for (size_t k = 0; k < out.segments.size(); ++k)
        if (keepRange[k]) {
            segments.push_back(out.segments[k]);
            if (k < out.detection.confidence.size()) confidence.push_back(out.detection.confidence[k]);
        }
    std::vector<char> keep(out.used.size(), 0);
    for (size_t i = 0; i < out.used.size(); ++i)
        for (const auto& r : segments)
            keep[i] |= r.take == out.used.take[i] && out.used.frame[i] >= r.first && out.used.frame[i] <= r.last;
    RelativePoses used = out.used.subset(keep);
    Selection again = selectModel(used.poses, sel);
    // Leaving them out must not cost the model its support (too few demonstrations left).
    if (!again.best() || again.best()->model->dof() > model.dof()) return;
    for (size_t k = 0; k < out.segments.size(); ++k)
        if (!keepRange[k]) out.detection.leftOut.push_back({out.segments[k], "off the fitted " + model.name() + " set"});
    out.used = std::move(used);
    out.selection = std::move(again);
    out.segments = out.detection.ranges = segments;
    out.detection.confidence = confidence;
    out.detection.seen += "; " + std::to_string(dropped) + " hold" + (dropped == 1 ? "" : "s") +
                          " off the fitted set left out (pauses, not demonstrations)";
}

} // namespace

Json frameSpecJson(const FrameSpec& f)
{
    return {{"body", f.body}, {"geometry", f.geometry},
            {"offset", {{"position", vectorJson(f.offset.t)}, {"rotation", quaternionJson(f.offset.R)}}}};
}

FrameSpec resolveFrame(const std::string& spec, const ObjectLibrary* lib, const std::string& option)
{
    FrameSpec f;
    auto slash = spec.rfind('/');
    f.body = spec.substr(0, slash);
    if (f.body.empty()) throw std::invalid_argument(option + " '" + spec + "': no body named");
    if (slash == std::string::npos) return f;
    f.geometry = spec.substr(slash + 1);
    if (!lib) throw std::invalid_argument(option + " " + spec + ": a /GEOMETRY needs an object library");
    const ObjectDef* obj = lib->objectForBody(f.body);
    if (!obj) throw InputError(lib->file, 0, "no object is bound to body '" + f.body + "'");
    const Geometry* g = obj->geometry(f.geometry);
    if (!g) throw InputError(lib->file, 0, "object '" + obj->name + "' has no geometry '" + f.geometry + "'");
    f.offset = g->frame();
    return f;
}

Segmentation detectDemonstrations(const std::vector<const Recording*>& takes, const FitRequest& req)
{
    RelativePoses all;
    double rate = 0;
    for (size_t t = 0; t < takes.size(); ++t) {
        rate = std::max(rate, takes[t]->frameRate);
        all.append(relativePoses(*takes[t], int(t), req.fixed.body, req.constrained.body, {}, req.fixed.offset,
                                 req.constrained.offset));
    }
    return detectSegments(all, rate > 0 ? rate : 120, req.selection, req.detection);
}

std::vector<Recording> readTakesForFit(const std::vector<std::string>& paths, const FitRequest& request, bool zUpToYUp)
{
    TakeReadOptions o;
    o.zUpToYUp = zUpToYUp;
    o.markers = request.objects && hasMarkerBodies(*request.objects);  // bodies built from markers need them
    if (!o.markers) o.bodies = {request.fixed.body, request.constrained.body};  // only the two bodies in memory
    std::vector<Recording> takes;
    for (const auto& path : paths) {
        takes.push_back(readTake(path, o));
        if (o.markers) addMarkerBodies(takes.back(), *request.objects);
    }
    return takes;
}

FitOutcome runFit(const std::vector<const Recording*>& takes, const FitRequest& req)
{
    FitOutcome out;
    double rate = 0;
    for (size_t t = 0; t < takes.size(); ++t) {
        const Recording& rec = *takes[t];
        rate = std::max(rate, rec.frameRate);
        for (const auto& w : rec.warnings) out.warnings.push_back(w);  // a take cut short, in the report
        std::vector<FrameRange> mine;
        for (const auto& r : req.ranges)
            if (r.take == int(t)) mine.push_back(r);
        RelativePoses all = relativePoses(rec, int(t), req.fixed.body, req.constrained.body, {}, req.fixed.offset,
                                          req.constrained.offset);
        if (all.size() == 0)
            out.warnings.push_back(rec.file + ": warning: '" + req.fixed.body + "' and '" + req.constrained.body +
                                   "' are never tracked together");
        out.all.append(all);
        if (!req.ranges.empty() && mine.empty()) continue;  // the ranges name other takes only
        out.used.append(mine.empty() ? all
                                     : relativePoses(rec, int(t), req.fixed.body, req.constrained.body, mine,
                                                     req.fixed.offset, req.constrained.offset));
    }
    if (rate <= 0) rate = 120;

    out.segmentMode = "given";
    out.segments = req.ranges;
    if (req.ranges.empty()) {
        out.detection = detectSegments(out.used, rate, req.selection, req.detection);
        out.segmentMode = out.detection.mode;
        out.segments = out.detection.ranges;
        std::vector<char> keep(out.used.size(), 0);
        for (size_t i = 0; i < out.used.size(); ++i)
            for (const auto& r : out.segments)
                if (r.take == out.used.take[i] && out.used.frame[i] >= r.first && out.used.frame[i] <= r.last)
                    keep[i] = 1;
        out.used = out.used.subset(keep);
    }
    out.selection = selectModel(out.used.poses, req.selection);
    if (out.segmentMode == "dwell" && out.best()) dropHoldsOffTheSet(out, req.selection);
    CandidateFit* best = out.selection.chosen >= 0 ? &out.selection.candidates[size_t(out.selection.chosen)] : nullptr;
    if (!best) return out;
    InferenceContext ctx{req.fixed.body, req.constrained.body, req.fixed.offset, req.constrained.offset, req.objects};
    if (req.symmetric) {
        if (!req.objects) throw std::invalid_argument("the symmetry is the fixed object's: it needs an object library");
        out.generalised = generaliseSymmetricTurns(*best->model, ctx);
    }
    out.inferred = inferConstraints(*best->model, ctx);
    return out;
}

Json fitReportJson(const FitOutcome& o, const FitRequest& req)
{
    const CandidateFit* best = o.best();
    if (!best) throw JobError("no model was accepted: there is no skill to write");
    const SelectionOptions& sel = req.selection;
    Json candidates = Json::array(), generalised = Json::array(), frames = Json::array();
    for (const auto& c : o.selection.candidates) candidates.push_back(candidateToJson(c));
    for (const auto& g : o.generalised)
        generalised.push_back({{"coordinate", g.coordinate}, {"about", g.about},
                               {"demonstrated", {g.demonstratedMin, g.demonstratedMax}}});
    for (const auto& r : o.segments) frames.push_back({r.first, r.last});
    Json report = {{"samples", o.used.size()},
            {"frames", frames},
            {"segments", o.segmentMode},
            {"distinct_poses", o.selection.distinctPoses},
            {"inlier_fraction", best->inlierFraction},
            {"rms_translation_m", best->rmsTranslation},
            {"rms_rotation_rad", best->rmsRotation},
            {"p95_translation_m", best->p95Translation},
            {"p95_rotation_rad", best->p95Rotation},
            {"thresholds", {{"translation_m", sel.maxTranslation}, {"rotation_rad", sel.maxRotation},
                            {"min_inlier_fraction", sel.minInlierFraction}}},
            {"constraint_notes", o.inferred.notes},
            {"generalised", generalised},
            {"candidates", candidates}};
    Json leftOut = Json::array();
    for (const LeftOutHold& h : o.detection.leftOut)
        leftOut.push_back({{"take", h.range.take}, {"first", h.range.first}, {"last", h.range.last}, {"why", h.why}});
    if (o.segmentMode != "given")
        report["detection"] = {{"seen", o.detection.seen},
                               {"left_out", leftOut},
                               {"confidence", o.detection.confidence},
                               {"noise", {{"translation_m", o.detection.noise.translation},
                                          {"rotation_rad", o.detection.noise.rotation}}},
                               {"min_hold_s", req.detection.minHoldS}};
    return report;
}

Json skillJson(const FitOutcome& o, const FitRequest& req, const std::vector<std::string>& takePaths,
               const std::string& tool)
{
    const Json fit = fitReportJson(o, req);  // throws when no model was accepted
    Json constraints = Json::array(), takesJson = Json::array();
    for (const auto& c : o.inferred.constraints) constraints.push_back(toJson(c));
    for (size_t t = 0; t < takePaths.size(); ++t) {
        Json fr = Json::array();
        for (const auto& r : o.segments)
            if (r.take == int(t)) fr.push_back({r.first, r.last});
        takesJson.push_back({{"path", takePaths[t]}, {"frames", fr}});
    }
    Json skill = {
        {"format", kSkillFormat},
        {"version", kSkillVersion},
        {"fixed", req.fixed.body},
        {"constrained", req.constrained.body},
        {"nullspace", o.best()->model->toJson()},
        {"constraints", constraints},
        {"fit", fit},
        {"provenance",
         {{"takes", takesJson},
          {"fixed_frame", frameSpecJson(req.fixed)},
          {"constrained_frame", frameSpecJson(req.constrained)},
          {"tool", tool}}}};
    skill["nullspace"]["length_scale_m"] = req.selection.metric.lengthScale;
    return skill;
}

std::string noModelMessage(const FitOutcome& o, const SelectionOptions& sel)
{
    std::string m = "no model explains " + fmt(100 * sel.minInlierFraction, 0) + "% of the " +
                    std::to_string(o.used.size()) + " poses within " + fmt(sel.maxTranslation * 1000, 1) + " mm and " +
                    fmt(sel.maxRotation * 180 / M_PI, 1) + " deg";
    const auto& cs = o.selection.candidates;
    if (cs.empty()) return m;
    const CandidateFit* top = &cs.front();
    for (const auto& c : cs)
        if (c.inlierFraction > top->inlierFraction) top = &c;
    return m + "; closest: " + top->model->name() + " explains " + fmt(100 * top->inlierFraction, 1) +
           "% (raise the error limits or lower the inlier share)";
}

} // namespace nss
