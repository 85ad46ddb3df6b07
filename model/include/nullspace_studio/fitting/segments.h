#pragma once
// Finding where in a take the skill is performed, when the operator gives no frame ranges. Durations are
// in seconds and become frames at each take's own rate (RelativePoses::rates; pooled takes may differ);
// the `frameRate` arguments stand in for takes whose rate the poses do not carry.
#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/model_selection.h"
#include "nullspace_studio/fitting/relative_poses.h"

#include <string>
#include <vector>

namespace nss {

struct SegmentOptions
{
    double minHoldS = 0.25;      // a hold shorter than this is not a demonstration (people hold 0.3-1 s)
    double stillWindowS = 0.15;  // stillness is tested on windows this long; a hold is the union of its still windows
    double stillness = 1.6;      // a window is still while its RMS spread is within this many times the noise's
    double maxGapS = 0.5;        // occlusion gaps up to this long (two bursts, say) do not split a demonstration
    double minStretchS = 0.25;   // shortest continuous stretch kept
    double hypothesisWindowS = 0.5;  // continuous skills: model hypotheses are fitted on windows this long
};

// The tracking noise of a take's relative poses (per axis, one standard deviation), estimated from the
// residuals of a local cubic fit: it holds for still and moving stretches alike.
struct TrackingNoise
{
    double translation = 0, rotation = 0;  // metres, radians: the whole take's (median)
    size_t samples = 0;                    // frames the estimate rests on
    // The same around each frame (over about a quarter second), for the noise of a relative pose grows
    // with the distance from the fixed body (its rotation noise times the lever): 0 where unknown.
    std::vector<float> localTranslation, localRotation;
};
TrackingNoise estimateTrackingNoise(const RelativePoses& rel, double frameRate);

// A stretch where the relative pose stays still within the noise (one still window or more).
struct Hold
{
    size_t first = 0, last = 0;  // indices into the relative poses
    double seconds = 0;          // from its first to its last frame
    Pose mean;
    double spread = 0;           // RMS spread, in units of the still threshold (<= 1)
};
std::vector<Hold> findHolds(const RelativePoses& rel, double frameRate, const TrackingNoise& noise,
                            const SegmentOptions& options);

// A hold that is not a demonstration, and why (the report and the editor's Demonstrations panel say so).
struct LeftOutHold
{
    FrameRange range;
    std::string why;  // "rest", "too short", "not explained by the model"
};

struct Segmentation
{
    std::string mode;                 // "dwell" (discrete skill) or "continuous"
    std::vector<FrameRange> ranges;   // inclusive Frame ranges, per take
    std::vector<double> confidence;   // per range, 0-1: how clearly it is a demonstration
    std::string model;                // continuous: the low-DoF model whose stretch was found; dwell: the
                                      // model whose consensus chose the holds ("" where no consensus did)
    TrackingNoise noise;
    std::string seen;                 // one line: what the detector saw (holds, rests, the best stretch)
    std::vector<LeftOutHold> leftOut; // dwell: the holds not taken as demonstrations
};

// Nothing was found. `seen` says what the take showed; the message ends with what to change in the
// detector's own terms, and each front end adds its way to give the frames.
class NoDemonstrationsError : public JobError
{
public:
    NoDemonstrationsError(std::string seen, const std::string& change)
        : JobError("found no demonstrations: " + seen + "; " + change), mSeen(std::move(seen))
    {
    }
    const std::string& seen() const { return mSeen; }

private:
    std::string mSeen;
};

// Discrete skills: holds (from minHoldS, thresholds from the take's own noise, carried or not) at poses
// that differ between demonstrations, chosen by consensus: the largest set one model of 1-5 DoF explains
// (detail::holdConsensus); a pose held again and again (a rest) is not a demonstration, nor is a hold the
// model leaves out (a rest somewhere on the table, a pause on the way). Otherwise continuous: the model of 1-2 DoF that explains the
// most frames, hypothesised from short windows and grown across demonstrations that differ in a
// coordinate constant within each (a consensus step), and the stretches it explains. Throws
// NoDemonstrationsError when neither is found.
Segmentation detectSegments(const RelativePoses& rel, double frameRate, const SelectionOptions& selection,
                            const SegmentOptions& options = {});

namespace detail {
// The demonstrations among holds (their mean poses): for each model of 1-5 DoF, the largest set of holds
// it explains within the thresholds, found as RANSAC finds one with holds as the units (minimal samples
// fitted in closed form, scored on all holds, the best set refitted); a set counts when it is enough (what
// the model needs to be supported, and two more than define it) at poses that differ. Of those, the one
// that describes all the holds in the fewest bits wins (the members by their coordinates, the others as
// whole poses): a compact set at the object beats rests strewn over the table, and a model that explains
// only some of the demonstrations loses to one that explains them all. `model` is empty when none counts.
struct HoldConsensus
{
    std::string model;
    int dof = 0;
    std::vector<size_t> members;  // indices into the holds given, ascending
    double bits = 0;              // its description length
};
HoldConsensus holdConsensus(const std::vector<Pose>& holds, const SelectionOptions& selection);
// Do some two of the poses differ by more than the thresholds of one pose (demonstrations of a discrete
// skill must; the same pose again and again is no set)?
bool posesDiffer(const std::vector<Pose>& poses, const SelectionOptions& selection);
// The continuous hypothesis and its stretches; mode stays empty when none explains enough frames, and
// `seen` then says how close the best came.
// Frames marked in `ignore` (rests) do not count for or against a hypothesis.
Segmentation detectStretches(const RelativePoses& rel, double frameRate, const SelectionOptions& selection,
                             const SegmentOptions& options, const std::vector<char>& ignore = {});
// Runs of marked poses, consecutive in one take; only untracked gaps up to maxGapS seconds (at the take's
// rate, frameRate where the poses do not know it) are bridged (maxGapAny: any gap, tracked or not, up to
// that many frames).
std::vector<std::pair<size_t, size_t>> markedRuns(const RelativePoses& rel, const std::vector<char>& mark,
                                                  double maxGapS, double frameRate, int64_t maxGapAny = 0);
} // namespace detail

} // namespace nss
