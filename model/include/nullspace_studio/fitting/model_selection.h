#pragma once
// Fitting every candidate nullspace model to relative poses and choosing one (DESIGN.md 2c).
#include "nullspace_studio/error.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace nss {

struct SelectionOptions
{
    double maxTranslation = 0.008;                 // metres: a pose within this ...
    double maxRotation = 5.0 * 3.14159265358979 / 180;  // ... and this is explained by a model
    double minInlierFraction = 0.8;                // a model must explain this share of the poses
    PoseMetric metric;
    std::vector<std::string> models;               // candidates to try; empty = all
    size_t fitSamples = 600;                       // poses used to fit (evenly spread); all are scored
    double boundsTrim = 0.01;                      // share of inliers left out at each end of a bound
    // Called after each candidate with the share done; returning false cancels (selectModel throws
    // Cancelled). Lets the editor show progress and stop a fit of 10^6 poses.
    std::function<bool(double)> progress;
    // Asked now and then before the candidates (while the demonstrations are found); false cancels too.
    std::function<bool()> keepGoing;
};

// Throws Cancelled when the options' keepGoing says stop.
inline void stopIfAsked(const SelectionOptions& o)
{
    if (o.keepGoing && !o.keepGoing()) throw Cancelled();
}

// One candidate's fit, scored on all poses. Statistics are over the poses it explains (inliers).
struct CandidateFit
{
    std::unique_ptr<NullspaceModel> model;
    double inlierFraction = 0;
    double rmsTranslation = 0, rmsRotation = 0;
    double p95Translation = 0, p95Rotation = 0;
    bool accepted = false;
    // Enough distinct poses to pin the model's geometry down (a surface through 9 demonstrations is chance).
    bool supported = true;
    // BIC-like cost for ranking models of equal DoF: truncated squared residuals (sigma = threshold/3)
    // per distinct pose, plus log(distinct poses) per geometric parameter.
    double cost = 0;
    // Poses it was scored on: all of them, or (when it was far from acceptance on the fit set) just those.
    size_t scoredOn = 0;
};

// The number of distinct poses: greedy clusters 2 thresholds wide (a dwell counts once, not per frame).
size_t distinctPoseCount(const std::vector<Pose>& samples, double translation, double rotation);

struct Selection
{
    std::vector<CandidateFit> candidates;  // ordered by DoF, then by cost
    int chosen = -1;                       // index into candidates, -1 if none was accepted
    std::vector<char> inliers;             // per input pose, for the chosen model
    size_t distinctPoses = 0;
    const CandidateFit* best() const { return chosen >= 0 ? &candidates[size_t(chosen)] : nullptr; }
};

// Fits all candidates robustly (trimmed refits shed approach motion and glitches), then keeps the
// lowest-DoF model that explains minInlierFraction of the poses within the thresholds. The chosen
// model's bounds are the extent of its inliers.
Selection selectModel(const std::vector<Pose>& samples, const SelectionOptions& options = {});

// Makes candidate `index` the chosen one: scored on all the samples, its inliers and bounds set from them.
void chooseCandidate(Selection& selection, size_t index, const std::vector<Pose>& samples, const SelectionOptions& options);

Json candidateToJson(const CandidateFit& c);
// How many distinct poses (demonstrations, for a discrete skill) a model needs to be supported.
size_t distinctPosesNeeded(const NullspaceModel& model);
// How many poses determine a model's geometry at all (as many constraints as parameters): the size of
// a minimal sample for a consensus over poses.
size_t posesToDetermine(const NullspaceModel& model);

} // namespace nss
