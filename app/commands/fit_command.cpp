// `nullspace-studio fit`: takes -> relative poses -> segments -> model selection -> SKILL.json.
#include "cli_common.h"

#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/fitting/marker_bodies.h"
#include "nullspace_studio/fitting/model_selection.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/project_format.h"
#include "nullspace_studio/io/take_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace nss::cli {
namespace {

struct FitArgs
{
    std::vector<std::string> takes;
    std::string fixed, constrained, frames, objects, point, maxError, output, project;
    std::vector<std::string> models;
    double minInliers = 0.8;
    double minHold = SegmentOptions{}.minHoldS;
    bool zUp = false, symmetric = false;
};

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
    FitRequest req;
    req.selection = sel;
    req.objects = lib.get();
    req.symmetric = a.symmetric;
    if (a.symmetric && !lib) throw std::invalid_argument("--symmetric needs --objects: the symmetry is the fixed object's");
    req.fixed = resolveFrame(a.fixed, lib.get(), "--fixed");
    req.constrained = resolveFrame(a.constrained, lib.get(), "--constrained");
    if (point && !req.constrained.geometry.empty())
        throw std::invalid_argument("--point and --constrained BODY/GEOMETRY both set the constrained frame: give one");
    if (point) req.constrained.offset = Pose{Mat3::Identity(), *point};
    if (!a.frames.empty()) req.ranges = parseFrameRanges(a.frames);
    req.detection.minHoldS = a.minHold;
    for (const auto& r : req.ranges)
        if (r.take >= int(a.takes.size()))
            throw std::invalid_argument("--frames names take " + std::to_string(r.take + 1) + " but only " +
                                        std::to_string(a.takes.size()) + " were given");

    const std::vector<Recording> recordings = readTakesForFit(a.takes, req, a.zUp);
    std::vector<const Recording*> takes;
    for (const auto& r : recordings) takes.push_back(&r);
    FitOutcome out;
    try {
        out = runFit(takes, req);
    } catch (const NoDemonstrationsError& e) {
        throw JobError(std::string(e.what()) + " (on the command line: --frames A-B[,C-D...], --min-hold SECONDS)");
    }
    for (const auto& w : out.warnings) std::cerr << w << "\n";
    for (const auto& t : a.takes)
        if (!validUtf8(t)) std::cerr << t << ": warning: the name is not valid UTF-8; the skill's provenance shows it with U+FFFD\n";
    const CandidateFit* best = out.best();
    if (!best) {
        std::cerr << "nullspace-studio fit: " << noModelMessage(out, sel) << "\n";
        return JobFailed;
    }
    const Json skill = skillJson(out, req, a.takes, std::string("nullspace-studio ") + NSS_VERSION);
    if (!a.project.empty()) {
        // A project the editor opens with this fit ready: paths relative to the project's folder.
        namespace fs = std::filesystem;
        const fs::path dir = fs::absolute(a.project).parent_path();
        auto rel = [&](const std::string& f) { return fs::relative(fs::absolute(f), dir).generic_string(); };
        ProjectData p;
        for (const auto& t : a.takes) p.takes.push_back(rel(t));
        if (!a.objects.empty()) p.objects = rel(a.objects);
        p.fixed = a.fixed;
        p.constrained = a.constrained;
        p.segments = out.segments;
        p.leftOut = out.detection.leftOut;  // what the detection did not take, for the editor's panel
        p.translationMm = sel.maxTranslation * 1000;
        p.rotationDeg = sel.maxRotation * 180 / M_PI;
        p.minInliers = sel.minInlierFraction;
        p.skill = skill;
        // Open at the middle of the first demonstration of the first take.
        for (const auto& r : out.segments)
            if (r.take == 0) {
                if (auto row = recordings.front().indexOfFrame((r.first + r.last) / 2)) p.row = *row;
                break;
            }
        writeFileAtomically(a.project, jsonText(projectToJson(p)));
    }
    if (a.project.empty() || !a.output.empty()) emit(a.output, jsonText(skill));
    const auto& rel = out.used;
    const auto& used = out.segments;
    const std::string& segmentMode = out.segmentMode;
    const Json& generalised = skill["fit"]["generalised"];
    const auto& inferred = out.inferred;

    std::cerr << "fit: " << rel.size() << " poses in " << used.size() << " segment(s) (" << segmentMode << "); "
              << best->model->name() << " (" << best->model->dof() << " DoF"
              << (best->model->subgroup().empty() ? "" : ", " + best->model->subgroup()) << "): rms "
              << fmt(best->rmsTranslation * 1000, 2) << " mm, " << fmt(best->rmsRotation * 180 / M_PI, 2) << " deg, "
              << fmt(100 * best->inlierFraction, 1) << "% of poses explained\n";
    if (segmentMode != "given") {
        const auto& d = out.detection;
        double lo = 1, hi = 0;
        for (double c : d.confidence) lo = std::min(lo, c), hi = std::max(hi, c);
        std::cerr << "  detected: " << d.seen << "\n  confidence " << fmt(lo, 2) << "-" << fmt(hi, 2)
                  << "; tracking noise " << fmt(d.noise.translation * 1000, 2) << " mm, "
                  << fmt(d.noise.rotation * 180 / M_PI, 2) << " deg\n";
    }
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
    c->alias("infer");  // `infer --objects ...`: the same job, named for the constraints it writes
    c->add_option("takes", a->takes, "Motive CSV takes (several pool their demonstrations)")->required()->check(CLI::ExistingFile);
    c->add_option("--fixed", a->fixed, "Fixed BODY[/GEOMETRY]")->required();
    c->add_option("--constrained", a->constrained, "Constrained BODY[/GEOMETRY]")->required();
    c->add_option("--frames", a->frames, "Frame ranges A-B[,C-D...], 2:A-B for the second take; default: detected");
    c->add_option("--objects", a->objects, "Object library OBJECTS.json (for BODY/GEOMETRY)")->check(CLI::ExistingFile);
    c->add_option("--min-hold", a->minHold, "Without --frames: the shortest hold that is a demonstration, in seconds (default 0.25)")
        ->check(CLI::Range(0.02, 60.0));
    c->add_option("--point", a->point, "X,Y,Z: a point on the constrained body (its frame, metres) as its frame origin");
    c->add_option("--max-error", a->maxError, "MM,DEG: a pose this close is explained by a model (default 8,5)");
    c->add_option("--min-inliers", a->minInliers, "Share of poses a model must explain (default 0.8)");
    c->add_option("--models", a->models, "Candidate models to try (default: all)")->delimiter(',');
    c->add_flag("--z-up", a->zUp, "The take was exported Z-up: remap it to Motive's Y-up");
    c->add_flag("--symmetric", a->symmetric,
                "Generalise turns about the fixed object's symmetry axis (its cylinder or circle) to the full circle");
    c->add_option("-o,--output", a->output, "Write SKILL.json here (default: stdout, unless --project is given)");
    c->add_option("--project", a->project, "Also write an editor project (.nssproj) with the takes, objects and this fit");
    return [a] { return runFit(*a); };
}

} // namespace nss::cli
