// `nullspace-studio fit`: takes -> relative poses -> segments -> model selection -> SKILL.json.
#include "cli_common.h"

#include "nss/atomic_file.h"
#include "nss/constraints.h"
#include "nss/error.h"
#include "nss/model_selection.h"
#include "nss/motive_csv.h"
#include "nss/objects.h"
#include "nss/relative_poses.h"
#include "nss/segments.h"
#include "nss/skill_file.h"
#include "nss/symmetry.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace nss::cli {
namespace {

struct FitArgs
{
    std::vector<std::string> takes;
    std::string fixed, constrained, frames, objects, point, maxError, output;
    std::vector<std::string> models;
    double minInliers = 0.8;
    bool zUp = false, symmetric = false;
};

// BODY[/GEOMETRY] resolved to a body name and a frame on that body.
struct FrameSpec
{
    std::string body, geometry;
    Pose offset;
};

FrameSpec resolve(const std::string& spec, const ObjectLibrary* lib, const char* option)
{
    FrameSpec f;
    auto slash = spec.rfind('/');
    f.body = spec.substr(0, slash);
    if (slash == std::string::npos) return f;
    f.geometry = spec.substr(slash + 1);
    if (!lib) throw std::invalid_argument(std::string(option) + " " + spec + ": a /GEOMETRY needs --objects OBJECTS.json");
    const ObjectDef* obj = lib->objectForBody(f.body);
    if (!obj) throw InputError(lib->file, 0, "no object is bound to body '" + f.body + "'");
    const Geometry* g = obj->geometry(f.geometry);
    if (!g) throw InputError(lib->file, 0, "object '" + obj->name + "' has no geometry '" + f.geometry + "'");
    f.offset = g->frame();
    return f;
}

std::string fmt(double v, int decimals)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

int runFit(const FitArgs& a)
{
    SelectionOptions sel;
    if (!a.maxError.empty()) {
        auto v = parseNumbers(a.maxError, 2, "--max-error");
        if (v[0] <= 0 || v[1] <= 0) throw std::invalid_argument("--max-error: both limits must be positive");
        sel.maxTranslation = v[0] / 1000.0;
        sel.maxRotation = v[1] * M_PI / 180.0;
    }
    if (!(a.minInliers > 0 && a.minInliers <= 1)) throw std::invalid_argument("--min-inliers must lie in (0, 1]");
    sel.minInlierFraction = a.minInliers;
    for (const auto& m : a.models) {
        if (!makeModel(m)) throw std::invalid_argument("--models: unknown model '" + m + "'");
        sel.models.push_back(m);
    }
    std::optional<Vec3> point;
    if (!a.point.empty()) {
        auto v = parseNumbers(a.point, 3, "--point");
        point = Vec3(v[0], v[1], v[2]);
    }
    std::unique_ptr<ObjectLibrary> lib;
    if (!a.objects.empty()) lib = std::make_unique<ObjectLibrary>(readObjectLibrary(a.objects));
    FrameSpec fixed = resolve(a.fixed, lib.get(), "--fixed");
    FrameSpec constrained = resolve(a.constrained, lib.get(), "--constrained");
    if (point && !constrained.geometry.empty())
        throw std::invalid_argument("--point and --constrained BODY/GEOMETRY both set the constrained frame: give one");
    if (point) constrained.offset = Pose{Mat3::Identity(), *point};
    std::vector<FrameRange> ranges;
    if (!a.frames.empty()) ranges = parseFrameRanges(a.frames);
    for (const auto& r : ranges)
        if (r.take >= int(a.takes.size()))
            throw std::invalid_argument("--frames names take " + std::to_string(r.take + 1) + " but only " +
                                        std::to_string(a.takes.size()) + " were given");

    MotiveReadOptions readOpt;
    readOpt.zUpToYUp = a.zUp;
    RelativePoses rel;
    double rate = 0;
    for (size_t t = 0; t < a.takes.size(); ++t) {
        Recording rec = readMotiveCsv(a.takes[t], readOpt);
        rate = std::max(rate, rec.frameRate);
        std::vector<FrameRange> mine;
        for (const auto& r : ranges)
            if (r.take == int(t)) mine.push_back(r);
        if (!ranges.empty() && mine.empty()) continue;  // ranges name other takes only
        RelativePoses part = relativePoses(rec, int(t), fixed.body, constrained.body, mine, fixed.offset,
                                           constrained.offset);
        if (part.size() == 0)
            std::cerr << a.takes[t] << ": warning: '" << fixed.body << "' and '" << constrained.body
                      << "' are never tracked together in the chosen frames\n";
        rel.append(part);
    }
    if (rate <= 0) rate = 120;

    std::string segmentMode = "given";
    std::vector<FrameRange> used = ranges;
    if (ranges.empty()) {
        Segmentation seg = detectSegments(rel, rate, sel);
        segmentMode = seg.mode;
        used = seg.ranges;
        std::vector<char> keep(rel.size(), 0);
        for (size_t i = 0; i < rel.size(); ++i)
            for (const auto& r : used)
                if (r.take == rel.take[i] && rel.frame[i] >= r.first && rel.frame[i] <= r.last) keep[i] = 1;
        rel = rel.subset(keep);
    }
    Selection result = selectModel(rel.poses, sel);

    Json candidates = Json::array();
    for (const auto& c : result.candidates) candidates.push_back(candidateToJson(c));
    const CandidateFit* best = result.best();
    if (!best) {
        std::cerr << "nullspace-studio fit: no model explains " << fmt(100 * sel.minInlierFraction, 0)
                  << "% of the " << rel.size() << " poses within " << fmt(sel.maxTranslation * 1000, 1) << " mm and "
                  << fmt(sel.maxRotation * 180 / M_PI, 1) << " deg; closest: ";
        const CandidateFit* top = &result.candidates.front();
        for (const auto& c : result.candidates)
            if (c.inlierFraction > top->inlierFraction) top = &c;
        std::cerr << top->model->name() << " explains " << fmt(100 * top->inlierFraction, 1)
                  << "% (raise --max-error or lower --min-inliers)\n";
        return JobFailed;
    }
    InferenceContext ictx{fixed.body, constrained.body, fixed.offset, constrained.offset, lib.get()};
    Json generalised = Json::array();
    if (a.symmetric) {
        if (!lib) throw std::invalid_argument("--symmetric needs --objects: the symmetry is the fixed object's");
        for (const auto& g : generaliseSymmetricTurns(*best->model, ictx))
            generalised.push_back({{"coordinate", g.coordinate}, {"about", g.about},
                                   {"demonstrated", {g.demonstratedMin, g.demonstratedMax}}});
    }
    InferredConstraints inferred = inferConstraints(*best->model, ictx);
    Json constraintsJson = Json::array();
    for (const auto& c : inferred.constraints) constraintsJson.push_back(toJson(c));
    Json framesJson = Json::array(), takesJson = Json::array();
    for (const auto& r : used) framesJson.push_back({r.first, r.last});
    for (size_t t = 0; t < a.takes.size(); ++t) {
        Json fr = Json::array();
        for (const auto& r : used)
            if (r.take == int(t)) fr.push_back({r.first, r.last});
        takesJson.push_back({{"path", a.takes[t]}, {"frames", fr}});
    }
    Json skill = {
        {"format", kSkillFormat},
        {"version", kSkillVersion},
        {"fixed", fixed.body},
        {"constrained", constrained.body},
        {"nullspace", best->model->toJson()},
        {"constraints", constraintsJson},
        {"fit",
         {{"samples", rel.size()},
          {"frames", framesJson},
          {"segments", segmentMode},
          {"distinct_poses", result.distinctPoses},
          {"inlier_fraction", best->inlierFraction},
          {"rms_translation_m", best->rmsTranslation},
          {"rms_rotation_rad", best->rmsRotation},
          {"p95_translation_m", best->p95Translation},
          {"p95_rotation_rad", best->p95Rotation},
          {"thresholds", {{"translation_m", sel.maxTranslation}, {"rotation_rad", sel.maxRotation},
                          {"min_inlier_fraction", sel.minInlierFraction}}},
          {"constraint_notes", inferred.notes},
          {"generalised", generalised},
          {"candidates", candidates}}},
        {"provenance",
         {{"takes", takesJson},
          {"fixed_frame", {{"body", fixed.body}, {"geometry", fixed.geometry}, {"offset", {{"position", vectorJson(fixed.offset.t)}, {"rotation", quaternionJson(fixed.offset.R)}}}}},
          {"constrained_frame", {{"body", constrained.body}, {"geometry", constrained.geometry},
                                 {"offset", {{"position", vectorJson(constrained.offset.t)}, {"rotation", quaternionJson(constrained.offset.R)}}}}},
          {"tool", std::string("nullspace-studio ") + NSS_VERSION}}}};
    skill["nullspace"]["length_scale_m"] = sel.metric.lengthScale;
    const std::string text = skill.dump(2) + "\n";
    emit(a.output, text);

    std::cerr << "fit: " << rel.size() << " poses in " << used.size() << " segment(s) (" << segmentMode << "); "
              << best->model->name() << " (" << best->model->dof() << " DoF"
              << (best->model->subgroup().empty() ? "" : ", " + best->model->subgroup()) << "): rms "
              << fmt(best->rmsTranslation * 1000, 2) << " mm, " << fmt(best->rmsRotation * 180 / M_PI, 2) << " deg, "
              << fmt(100 * best->inlierFraction, 1) << "% of poses explained\n";
    for (const auto& g : generalised)
        std::cerr << "  " << g["coordinate"].get<std::string>() << " generalised to the full circle about "
                  << g["about"].get<std::string>() << "\n";
    for (const auto& c : inferred.constraints) {
        std::cerr << "  " << constraintTypeName(c.type) << "(" << c.constrained.body << "/" << c.constrained.name << ", "
                  << c.fixed.body << "/" << c.fixed.name << ")";
        const bool angle = c.type == ConstraintType::Angle;
        const double k = angle ? 180 / M_PI : 1000;
        if (c.hasValue && c.min == c.max) std::cerr << " = " << fmt(c.min * k, 1) << (angle ? " deg" : " mm");
        else if (c.hasValue) std::cerr << " in [" << fmt(c.min * k, 1) << ", " << fmt(c.max * k, 1) << "]" << (angle ? " deg" : " mm");
        if (!c.about.empty()) std::cerr << " (" << c.about << ")";
        std::cerr << "\n";
    }
    return Done;
}

} // namespace

Action addFitCommand(CLI::App& app)
{
    auto a = std::make_shared<FitArgs>();
    auto* c = app.add_subcommand("fit", "Fit a skill nullspace to the relative poses of two tracked bodies");
    c->add_option("takes", a->takes, "Motive CSV takes (several pool their demonstrations)")->required()->check(CLI::ExistingFile);
    c->add_option("--fixed", a->fixed, "Fixed BODY[/GEOMETRY]")->required();
    c->add_option("--constrained", a->constrained, "Constrained BODY[/GEOMETRY]")->required();
    c->add_option("--frames", a->frames, "Frame ranges A-B[,C-D...], 2:A-B for the second take; default: detected");
    c->add_option("--objects", a->objects, "Object library OBJECTS.json (for BODY/GEOMETRY)")->check(CLI::ExistingFile);
    c->add_option("--point", a->point, "X,Y,Z: a point on the constrained body (its frame, metres) as its frame origin");
    c->add_option("--max-error", a->maxError, "MM,DEG: a pose this close is explained by a model (default 8,5)");
    c->add_option("--min-inliers", a->minInliers, "Share of poses a model must explain (default 0.8)");
    c->add_option("--models", a->models, "Candidate models to try (default: all)")->delimiter(',');
    c->add_flag("--z-up", a->zUp, "The take was exported Z-up: remap it to Motive's Y-up");
    c->add_flag("--symmetric", a->symmetric,
                "Generalise turns about the fixed object's symmetry axis (its cylinder or circle) to the full circle");
    c->add_option("-o,--output", a->output, "Write SKILL.json here (default: stdout)");
    return [a] { return runFit(*a); };
}

} // namespace nss::cli
