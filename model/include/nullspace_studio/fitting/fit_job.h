#pragma once
// The whole fit of one skill, shared by `fit` and the editor: takes -> relative poses -> segments ->
// model selection -> constraints -> SKILL.json.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/fitting/model_selection.h"
#include "nullspace_studio/fitting/relative_poses.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/fitting/symmetry.h"
#include "nullspace_studio/io/recording.h"

#include <string>
#include <vector>

namespace nss {

// A frame on a tracked body: the body itself, or one of its object's named geometries.
struct FrameSpec
{
    std::string body, geometry;  // geometry "" = the body's tracked frame
    Pose offset;                 // the frame on the body
    std::string text() const { return geometry.empty() ? body : body + "/" + geometry; }
};

// Resolves "BODY[/GEOMETRY]"; a geometry needs a library (std::invalid_argument without one), and a
// body without an object or an object without the geometry is an InputError naming the library.
FrameSpec resolveFrame(const std::string& spec, const ObjectLibrary* objects, const std::string& option);

// A frame as SKILL.json's provenance writes it: body, geometry and offset.
Json frameSpecJson(const FrameSpec& f);

struct FitRequest
{
    FrameSpec fixed, constrained;
    std::vector<FrameRange> ranges;  // the demonstrations; empty = detect them
    SegmentOptions detection;        // how they are detected
    SelectionOptions selection;
    const ObjectLibrary* objects = nullptr;  // for constraint inference (may be null)
    bool symmetric = false;                  // DESIGN 2d: needs objects
};

struct FitOutcome
{
    RelativePoses all;                 // every frame where both bodies are tracked
    RelativePoses used;                // the poses inside the demonstrations
    std::string segmentMode;           // "given", "dwell" or "continuous"
    std::vector<FrameRange> segments;  // the demonstrations fitted
    Segmentation detection;            // when they were detected: confidences, noise, what was seen
    Selection selection;
    InferredConstraints inferred;      // empty when no model was accepted
    std::vector<Generalisation> generalised;
    std::vector<std::string> warnings; // e.g. a take where the bodies are never tracked together
    const CandidateFit* best() const { return selection.best(); }
};

// The takes a fit reads, as `fit` reads them: only the request's two bodies (every track when the object
// library builds bodies from markers, which are then added). Throws InputError naming the file.
std::vector<Recording> readTakesForFit(const std::vector<std::string>& paths, const FitRequest& request, bool zUpToYUp);

// Runs the fit. Throws InputError (missing body, range outside a take), JobError (too few poses, no
// demonstration found) or Cancelled (from the selection's progress callback). No accepted model is
// not an error: best() is null and the candidates say how close each came.
FitOutcome runFit(const std::vector<const Recording*>& takes, const FitRequest& request);

// Only the detection runFit does without ranges: the demonstrations of the request's pair in the takes.
// Throws InputError (missing body) or NoDemonstrationsError (nothing found: what was seen).
Segmentation detectDemonstrations(const std::vector<const Recording*>& takes, const FitRequest& request);

// The fit report of an outcome with an accepted model (the SKILL.json's "fit" section): samples,
// demonstrations, residuals, thresholds, every candidate. Throws JobError when none was accepted.
Json fitReportJson(const FitOutcome& outcome, const FitRequest& request);
// The SKILL.json document of an outcome with an accepted model (INTERFACES.md), with its provenance.
Json skillJson(const FitOutcome& outcome, const FitRequest& request, const std::vector<std::string>& takePaths,
               const std::string& tool);

// One line saying why nothing was accepted: the closest candidate and what to relax.
std::string noModelMessage(const FitOutcome& outcome, const SelectionOptions& selection);

} // namespace nss
