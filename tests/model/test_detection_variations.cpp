// The variation study: our generator varied far beyond its defaults (holds 0.3-2 s, 60/120/240 Hz,
// tracking noise 0.1-1 mm / 0.05-0.5 deg, rests between demonstrations, carrying, 4-15 demonstrations,
// takes in millimetres, spins constant per demonstration), each take written as Motive CSV and read
// back, then fitted without frames. Segment precision and recall >= 0.95 over all takes, and the right
// model for all six skills in >= 95% of the variations (the criterion); how many variations have
// every skill's own precision and recall >= 0.95 too is printed. Seeded; NSS_VARIATIONS sets the count
// (48; sanitiser builds run a few).
// The second study has takes of another generator (human_takes.h: a person at a table, in world
// coordinates) that does what ours never does: rests at a different place and turn each time, 0.15-0.6 m
// from the object, 0.2-1 s, half or more of all holds; a hand that creeps 1-3 mm/s while it holds; reaches
// that pause halfway; demonstrations of differing lengths; holds while the pair is carried 1-3 s; two
// takes with different habits pooled. The
// same bar: the right model for all six skills in >= 95% of the variations, precision and recall >= 0.95.
#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/synth/synth.h"
#include "human_takes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace nss;

namespace {

struct Variation
{
    SynthOptions synth;
    bool millimetres = false;
    std::string text() const
    {
        char b[200];
        std::snprintf(b, sizeof b, "%3.0f Hz hold %.2f-%.2f s noise %.2f mm %.2f deg rest %.1f s %-5s %-5s %2d demos %s",
                      synth.frameRate, synth.holdMinS, synth.holdMaxS, synth.trackingNoiseM * 1000,
                      synth.trackingNoiseRad * 180 / M_PI, synth.restS, synth.carry ? "carry" : "",
                      synth.spinPerDemonstration ? "spin" : "", synth.demonstrations, millimetres ? "mm" : "m");
        return b;
    }
};

Variation draw(int i)
{
    Rng rng(uint64_t(7919 * i + 13));
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    Variation v;
    SynthOptions& o = v.synth;
    o.seed = uint64_t(1000 + i);
    const double rates[3] = {60, 120, 240}, holds[6] = {0.3, 0.4, 0.6, 1.0, 1.5, 2.0};
    o.frameRate = rates[i % 3];
    o.holdMinS = holds[(i / 3 + i) % 6];
    o.holdMaxS = std::min(2.0, o.holdMinS * 1.3);
    o.trackingNoiseM = uniform(0.0001, 0.001);
    o.trackingNoiseRad = uniform(0.05, 0.5) * M_PI / 180;
    o.restS = i % 2 ? uniform(0.5, 2.0) : 0;
    o.carry = (i / 2) % 2;
    o.spinPerDemonstration = uniform(0, 1) < 0.5;
    o.demonstrations = int(std::lround(uniform(4, 15)));
    o.firstFrame = int64_t(uniform(0, 5000));
    v.millimetres = uniform(0, 1) < 0.5;
    return v;
}

struct Score
{
    size_t truth = 0, detected = 0, matched = 0;
    bool rightModel = false;
    std::string model, error, seen;
    double precision() const { return detected ? double(matched) / double(detected) : 0; }
    double recall() const { return truth ? double(matched) / double(truth) : 0; }
    bool pass() const { return rightModel && precision() >= 0.95 && recall() >= 0.95; }
};

// Detected ranges against the true segments, one to one: their overlap is at least half of each (a
// hold of 0.3 s whose start is occluded still counts; one that reaches into the next does not).
Score score(const SynthTake& take, const FitOutcome& fit)
{
    Score s;
    s.truth = take.segments.size();
    s.detected = fit.segments.size();
    std::vector<char> used(fit.segments.size(), 0);
    for (auto [a, b] : take.segments)
        for (size_t k = 0; k < fit.segments.size(); ++k) {
            const auto& r = fit.segments[k];
            const double inter = double(std::min(b, r.last) - std::max(a, r.first) + 1);
            if (!used[k] && inter >= 0.5 * double(b - a + 1) && inter >= 0.5 * double(r.last - r.first + 1)) {
                used[k] = 1, ++s.matched;
                break;
            }
        }
    const CandidateFit* best = fit.best();
    if (std::getenv("NSS_VARIATION_ONLY"))
        for (const auto& c : fit.selection.candidates)
            if (c.inlierFraction > 0.5)
                std::printf("     %-22s dof %d inliers %.3f supported %d accepted %d cost %.1f\n", c.model->name().c_str(),
                            c.model->dof(), c.inlierFraction, c.supported, c.accepted, c.cost);
    s.model = best ? best->model->name() : "none";
    s.seen = fit.segmentMode + ": " + fit.detection.seen + "\n     true:";
    for (auto [a, b] : take.segments) s.seen += " " + std::to_string(a) + "-" + std::to_string(b);
    s.seen += "\n     found:";
    for (const auto& r : fit.segments) s.seen += " " + std::to_string(r.first) + "-" + std::to_string(r.last);
    s.rightModel = best && s.model == take.truth->name();
    return s;
}

Score run(const std::string& skill, const Variation& v, const std::string& dir)
{
    // As many demonstrations as drawn, but two more than the skill's model needs to be told from a chance
    // fit (grasp 5 + 2, place 6 + 2): with fewer, a model with less freedom may pass through all but one
    // of them (a circle through five of six places), or the fit rightly keeps one with more.
    SynthOptions o = v.synth;
    o.demonstrations = std::max(o.demonstrations, int(distinctPosesNeeded(*skillTruth(skill))) + 2);
    SynthTake take = synthesizeSkill(skill, o);
    const std::string path = dir + "/" + skill + ".csv";
    MotiveWriteOptions wo;
    wo.lengthUnits = v.millimetres ? "Millimeters" : "Meters";
    writeMotiveCsv(path, take.recording, wo);
    Recording rec;
    try {
        rec = readMotiveCsv(path);
    } catch (const InputError& e) {
        ADD_FAILURE() << e.message();  // our writer's takes must read back
        return {};
    }
    FitRequest req;
    req.fixed.body = take.fixedBody;
    req.constrained.body = take.constrainedBody;
    req.constrained.offset = {Mat3::Identity(), take.constrainedPoint.value_or(Vec3::Zero())};
    try {
        return score(take, runFit({&rec}, req));
    } catch (const std::exception& e) {
        Score s;
        s.truth = take.segments.size();
        s.error = e.what();
        return s;
    }
}

// The second study's habits for variation i: drawn apart from the first study's.
human::Habits habits(int i, int take)
{
    Rng rng(uint64_t(104729 * i + 31 * take + 7));
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    human::Habits h;
    h.seed = uint64_t(5000 + 17 * i + take);
    const double rates[4] = {100, 120, 180, 240};
    h.frameRate = rates[(i + take) % 4];  // pooled takes recorded at different rates (240 Hz with 100 Hz)
    h.demonstrations = int(std::lround(uniform(6, 12)));
    h.restProbability = i % 3 == 2 ? uniform(0.5, 0.9) : 1.0;
    h.restNearM = 0.15, h.restFarM = 0.6;
    h.restMinS = uniform(0.2, 0.5), h.restMaxS = h.restMinS + uniform(0.1, 0.5);
    h.pauseProbability = i % 4 == 1 ? uniform(0.2, 0.5) : 0.0;
    h.driftMps = i % 2 ? uniform(0.001, 0.003) : 0.0;
    h.holdMinS = uniform(0.3, 0.6), h.holdMaxS = h.holdMinS + uniform(0.2, 0.9);
    h.noiseM = uniform(0.0001, 0.0008), h.noiseRad = uniform(0.05, 0.4) * M_PI / 180;
    h.firstFrame = int64_t(uniform(1, 3000));
    h.carryS = i % 6 == 5 ? uniform(1, 3) : 0;  // the pair carried together during each hold
    return h;
}

struct HumanRun
{
    Score score;
    std::string text;
};

// One skill in variation i: one take, or (every fourth) two takes of different habits fitted together.
HumanRun runHuman(const std::string& skill, int i)
{
    const int takes = i % 4 == 3 ? 2 : 1;
    std::vector<human::Take> made;
    for (int t = 0; t < takes; ++t) {
        human::Habits h = habits(i, t);
        h.demonstrations = std::max(h.demonstrations, int(distinctPosesNeeded(*skillTruth(skill))) + 2);
        made.push_back(human::perform(skill, h));
    }
    HumanRun r;
    char b[240];
    const human::Habits h = habits(i, 0);
    std::snprintf(b, sizeof b, "%3.0f Hz hold %.2f-%.2f s rest %.2f-%.2f s p %.2f pause %.2f drift %.1f mm/s carry %.1f s %s",
                  h.frameRate, h.holdMinS, h.holdMaxS, h.restMinS, h.restMaxS, h.restProbability, h.pauseProbability,
                  h.driftMps * 1000, h.carryS, takes > 1 ? ("2 takes, the second at " + std::to_string(int(habits(i, 1).frameRate)) + " Hz").c_str() : "1 take");
    r.text = b;
    std::vector<const Recording*> recs;
    for (const auto& m : made) recs.push_back(&m.recording);
    FitRequest req;
    req.fixed.body = made[0].fixedBody;
    req.constrained.body = made[0].constrainedBody;
    req.constrained.offset = {Mat3::Identity(), made[0].point.value_or(Vec3::Zero())};
    Score& s = r.score;
    for (const auto& m : made) s.truth += m.segments.size();
    FitOutcome fit;
    try {
        fit = runFit(recs, req);
    } catch (const std::exception& e) {
        s.error = e.what();
        return r;
    }
    s.detected = fit.segments.size();
    std::vector<char> used(fit.segments.size(), 0);
    for (int t = 0; t < takes; ++t)
        for (auto [a, z] : made[size_t(t)].segments)
            for (size_t k = 0; k < fit.segments.size(); ++k) {
                const FrameRange& f = fit.segments[k];
                const double inter = double(std::min(z, f.last) - std::max(a, f.first) + 1);
                if (!used[k] && f.take == t && inter >= 0.5 * double(z - a + 1) && inter >= 0.5 * double(f.last - f.first + 1)) {
                    used[k] = 1, ++s.matched;
                    break;
                }
            }
    s.model = fit.best() ? fit.best()->model->name() : "none";
    if (std::getenv("NSS_VARIATION_ONLY"))
        for (const auto& c : fit.selection.candidates)
            if (c.inlierFraction > 0.5)
                std::printf("     %-6s %-22s dof %d inliers %.3f on %zu supported %d accepted %d cost %.1f\n", skill.c_str(),
                            c.model->name().c_str(), c.model->dof(), c.inlierFraction, c.scoredOn, c.supported, c.accepted, c.cost);
    s.rightModel = s.model == made[0].model;
    s.seen = fit.segmentMode + ": " + fit.detection.seen;
    return r;
}

// What a study adds up over its variations, and the bar both studies are held to: segments precision and
// recall >= 0.95, the right model for all six skills in >= 95% of the variations.
struct StudyTotals
{
    size_t truth = 0, detected = 0, matched = 0;
    int modelsRight = 0, passed = 0;

    void add(const Score& s) { truth += s.truth, detected += s.detected, matched += s.matched; }
    void checkTheBar(const char* study, int count) const
    {
        const double precision = double(matched) / double(std::max<size_t>(1, detected));
        const double recall = double(matched) / double(std::max<size_t>(1, truth));
        std::printf("%sthe right model for all six skills in %d of %d variations; every skill's segments too in %d; "
                    "segments: precision %.3f, recall %.3f (%zu true, %zu found)\n",
                    study, modelsRight, count, passed, precision, recall, truth, detected);
        EXPECT_GE(precision, 0.95);
        EXPECT_GE(recall, 0.95);
        EXPECT_GE(double(modelsRight), 0.95 * count);
    }
};

} // namespace

TEST(DetectionVariations, PeopleWhoRestAnywhereAndPauseAreReadRightToo)
{
    const int count = std::getenv("NSS_VARIATIONS") ? std::max(1, std::atoi(std::getenv("NSS_VARIATIONS"))) : 24;
    StudyTotals totals;
    const char* only = std::getenv("NSS_VARIATION_ONLY");
    for (int i = only ? std::atoi(only) : 0; i < (only ? std::atoi(only) + 1 : count); ++i) {
        int right = 0;
        bool all = true;
        std::string text;
        size_t vt = 0, vd = 0, vm = 0;
        for (const auto& skill : synthSkillNames()) {
            const HumanRun r = runHuman(skill, i);
            const Score& s = r.score;
            text = r.text;
            totals.add(s);
            vt += s.truth, vd += s.detected, vm += s.matched;
            right += s.rightModel;
            all &= s.pass();
            if (!s.pass())
                std::printf("%2d %s %-6s %.2f  %.2f  %s%s%s\n", i, r.text.c_str(), skill.c_str(), s.precision(), s.recall(),
                            s.model.c_str(), s.error.empty() ? "" : ": ", s.error.c_str());
            if (!s.pass() && std::getenv("NSS_VARIATIONS_VERBOSE")) std::printf("     %s\n", s.seen.c_str());
        }
        totals.modelsRight += right == 6;
        totals.passed += all;
        std::printf("%2d %s | models %d/6 | precision %.3f recall %.3f\n", i, text.c_str(), right, vd ? double(vm) / double(vd) : 0.0,
                    vt ? double(vm) / double(vt) : 0.0);
    }
    totals.checkTheBar("people unlike our generator: ", count);
}

TEST(DetectionVariations, SegmentsAndModelsCarryOverToTakesUnlikeOurDefaults)
{
    const int count = std::getenv("NSS_VARIATIONS") ? std::max(1, std::atoi(std::getenv("NSS_VARIATIONS"))) : 48;
    const auto dir = std::filesystem::temp_directory_path() / ("nss-variations-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    StudyTotals totals;
    std::printf("variation                                                                 skill  P     R     model\n");
    const char* only = std::getenv("NSS_VARIATION_ONLY");  // diagnosing one variation
    for (int i = only ? std::atoi(only) : 0; i < (only ? std::atoi(only) + 1 : count); ++i) {
        const Variation v = draw(i);
        bool all = true;
        int right = 0;
        size_t vt = 0, vd = 0, vm = 0;
        for (const auto& skill : synthSkillNames()) {
            const Score s = run(skill, v, dir.string());
            totals.add(s);
            vt += s.truth, vd += s.detected, vm += s.matched;
            right += s.rightModel;
            all &= s.pass();
            if (!s.pass())
                std::printf("%2d %s %-6s %.2f  %.2f  %s%s%s\n", i, v.text().c_str(), skill.c_str(), s.precision(), s.recall(),
                            s.model.c_str(), s.error.empty() ? "" : ": ", s.error.c_str());
            if (!s.pass() && std::getenv("NSS_VARIATIONS_VERBOSE")) std::printf("     %s\n", s.seen.c_str());
        }
        totals.passed += all;
        totals.modelsRight += right == 6;
        std::printf("%2d %s | models %d/6 | precision %.3f recall %.3f\n", i, v.text().c_str(), right,
                    vd ? double(vm) / double(vd) : 0.0, vt ? double(vm) / double(vt) : 0.0);
    }
    std::filesystem::remove_all(dir);
    totals.checkTheBar("", count);
}
