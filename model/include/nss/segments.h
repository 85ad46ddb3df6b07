#pragma once
// Finding where in a take the skill is performed, when the operator gives no frame ranges.
#include "nss/model_selection.h"
#include "nss/relative_poses.h"

#include <string>
#include <vector>

namespace nss {

struct SegmentOptions
{
    double dwellWindowS = 0.3;      // a dwell: the relative pose stays within the limits below for this long
    double dwellTranslation = 0.003;
    double dwellRotation = 2.0 * 3.14159265358979 / 180;
    double minDwellS = 0.5;         // shorter stillness (the ends of a stroke) is not a demonstration
    double minStretchS = 0.25;      // shortest continuous stretch kept
    double hypothesisWindowS = 0.5; // continuous skills: model hypotheses are fitted on windows this long
};

struct Segmentation
{
    std::string mode;                 // "dwell" (discrete skill) or "continuous"
    std::vector<FrameRange> ranges;   // inclusive Frame ranges, per take
    std::string model;                // continuous: the low-DoF model whose stretch was found
};

// Discrete skills: dwell periods whose poses differ between demonstrations. Otherwise continuous: the
// low-DoF model (<= 2 DoF) that explains the most frames, hypothesised from short windows (a consensus
// step), and the stretches of frames it explains. Throws JobError when neither is found.
Segmentation detectSegments(const RelativePoses& rel, double frameRate, const SelectionOptions& selection,
                            const SegmentOptions& options = {});

} // namespace nss
