#pragma once
// Synthetic demonstrations of the paper's skills with known truth, for demo takes and accuracy tests.
#include "nullspace_studio/io/recording.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nss {

struct SynthOptions
{
    uint64_t seed = 1;
    int demonstrations = 0;  // 0: more for skills with more DoF (8 + 3 * DoF)
    double frameRate = 120;
    int64_t firstFrame = 1000;
    double demoScatterM = 0.002, demoScatterRad = 1.5 * 3.14159265358979 / 180;   // per demonstration
    double trackingNoiseM = 0.0003, trackingNoiseRad = 0.15 * 3.14159265358979 / 180;  // per frame, per body
    double occlusionFraction = 0.03;  // share of frames lost in gaps of the constrained body
    double occlusionMinS = 5.0 / 120, occlusionMaxS = 30.0 / 120;  // how long each gap lasts
    // How people vary, beyond our defaults (the variation study of the segment detector):
    double holdMinS = 1.0, holdMaxS = 1.5;  // discrete skills: how long each pose is held
    double restS = 0;                       // > 0: the constrained body rests this long at one pose between demonstrations
    bool carry = false;                     // discrete skills: the pair is lifted and set down together during each hold
    bool spinPerDemonstration = false;      // pull, mix: the spin is constant in each demonstration, differing between them
};

// A generated take with its ground truth.
struct SynthTake
{
    std::string skill;
    Recording recording;
    std::string fixedBody, constrainedBody;
    std::optional<Vec3> constrainedPoint;               // fit with --point X,Y,Z when set
    std::unique_ptr<NullspaceModel> truth;              // bounded true nullspace (of the point frame if set)
    std::vector<std::pair<int64_t, int64_t>> segments;  // Frame ranges where the skill is performed
    std::vector<std::pair<int64_t, int64_t>> approaches;  // Frame ranges of approach/retreat motion
};

// One step of a skill sequence: which pair performs which skill over which frames.
struct SequenceStep
{
    std::string skill, fixedBody, constrainedBody;
    std::optional<Vec3> constrainedPoint;
    int64_t first = 0, last = 0;
};

// A take of a whole task performed once (the paper's tea making, Sec. IV-C), with its steps.
struct SynthSequence
{
    std::string task;
    Recording recording;
    std::vector<SequenceStep> steps;
};

const std::vector<std::string>& synthSkillNames();  // grasp, place, move, pull, mix, pour
// The true model of a skill (bounded), in its fixed body's frame.
std::unique_ptr<NullspaceModel> skillTruth(const std::string& skill);
// Throws std::invalid_argument for an unknown skill.
SynthTake synthesizeSkill(const std::string& skill, const SynthOptions& options = {});
// Tea making: pull the cup near; grasp, pour, place the tea; the same with the milk; mix; move the cup.
SynthSequence synthesizeTeaMaking(const SynthOptions& options = {});

} // namespace nss
