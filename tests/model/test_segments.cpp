// The segment detector on takes unlike our defaults: its noise estimate, holds as short as people make
// them with rests between, carried holds, and what it says when it finds nothing.
#include "nullspace_studio/fitting/fit_job.h"
#include "nullspace_studio/fitting/relative_poses.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/synth/synth.h"
#include "human_takes.h"

#include <gtest/gtest.h>

using namespace nss;

namespace {

constexpr double kDeg = M_PI / 180;

// Relative poses: a path (position, rotation vector per time) sampled at `rate` with Gaussian noise.
template <class Path>
RelativePoses sampled(Path path, double seconds, double rate, double noiseM, double noiseRad, uint64_t seed)
{
    Rng rng(seed);
    std::normal_distribution<double> g(0, 1);
    RelativePoses rel;
    for (int64_t f = 0; f < int64_t(seconds * rate); ++f) {
        auto [t, w] = path(double(f) / rate);
        rel.poses.push_back({expSO3(Vec3(g(rng), g(rng), g(rng)) * noiseRad) * expSO3(w), t + Vec3(g(rng), g(rng), g(rng)) * noiseM});
        rel.take.push_back(0);
        rel.frame.push_back(f);
    }
    return rel;
}

struct Detected
{
    SynthTake take;
    Segmentation seg;
};

Detected detect(const std::string& skill, const SynthOptions& o, const SegmentOptions& so = {})
{
    Detected d{synthesizeSkill(skill, o), {}};
    Pose offset{Mat3::Identity(), d.take.constrainedPoint.value_or(Vec3::Zero())};
    RelativePoses rel = relativePoses(d.take.recording, 0, d.take.fixedBody, d.take.constrainedBody, {}, {}, offset);
    d.seg = detectSegments(rel, o.frameRate, SelectionOptions{}, so);
    return d;
}

// Share of the true segment's frames that the detected ranges cover.
double covered(const std::pair<int64_t, int64_t>& truth, const std::vector<FrameRange>& found)
{
    int64_t in = 0;
    for (int64_t f = truth.first; f <= truth.second; ++f)
        for (const auto& r : found)
            if (f >= r.first && f <= r.last) { ++in; break; }
    return double(in) / double(truth.second - truth.first + 1);
}

} // namespace

TEST(TrackingNoise, EstimatedFromStillAndMovingFramesAlike)
{
    const double sT = 0.0004, sR = 0.3 * kDeg;
    // Half still, half sweeping a 10 cm circle at 0.6 m/s while turning.
    auto half = [](double t) {
        if (t < 10) return std::pair<Vec3, Vec3>{Vec3(0.1, 0.2, 0), Vec3(0, 0.3, 0)};
        return std::pair<Vec3, Vec3>{Vec3(0.1 * std::cos(6 * t), 0.2, 0.1 * std::sin(6 * t)), Vec3(0, 0.3 + 0.5 * std::sin(2 * t), 0)};
    };
    for (double rate : {60.0, 120.0, 360.0}) {
        TrackingNoise n = estimateTrackingNoise(sampled(half, 20, rate, sT, sR, 5), rate);
        EXPECT_NEAR(n.translation, sT, 0.15 * sT) << rate << " Hz";
        EXPECT_NEAR(n.rotation, sR, 0.15 * sR) << rate << " Hz";
        EXPECT_GT(n.samples, size_t(15 * rate));
    }
    // Quieter tracking gives lower thresholds: the estimate follows the take, not a fixed figure.
    TrackingNoise quiet = estimateTrackingNoise(sampled(half, 20, 120, sT / 4, sR / 4, 6), 120);
    EXPECT_NEAR(quiet.translation, sT / 4, 0.15 * sT / 4);
}

TEST(Segments, HoldsOfAThirdOfASecondWithRestsBetweenAreFoundWhole)
{
    for (double rate : {60.0, 240.0, 360.0}) {
        SynthOptions o;
        o.frameRate = rate;
        o.holdMinS = o.holdMaxS = 0.3;
        o.restS = 1.5;
        o.demonstrations = 10;
        o.occlusionFraction = 0;
        Detected d = detect("grasp", o);
        EXPECT_EQ(d.seg.mode, "dwell");
        ASSERT_EQ(d.seg.ranges.size(), d.take.segments.size()) << rate << " Hz: " << d.seg.seen;
        for (const auto& s : d.take.segments) EXPECT_GE(covered(s, d.seg.ranges), 0.95) << rate << " Hz: not shortened";
        // No detected range is a rest: each lies mostly inside a true hold.
        for (const auto& r : d.seg.ranges) {
            int64_t in = 0;
            for (const auto& s : d.take.segments) in += std::max<int64_t>(0, std::min(s.second, r.last) - std::max(s.first, r.first) + 1);
            EXPECT_GE(double(in) / double(r.last - r.first + 1), 0.6) << r.first << "-" << r.last;
        }
        EXPECT_NE(d.seg.seen.find("held again and again (rests)"), std::string::npos) << d.seg.seen;
        ASSERT_EQ(d.seg.confidence.size(), d.seg.ranges.size());
        for (double c : d.seg.confidence) EXPECT_TRUE(c > 0.3 && c <= 1) << c;
    }
}

TEST(Segments, HoldsCarriedWithTheObjectCount)
{
    SynthOptions o;
    o.carry = true;
    o.holdMinS = 0.8, o.holdMaxS = 1.2;
    o.occlusionFraction = 0;
    Detected d = detect("place", o);
    EXPECT_EQ(d.seg.mode, "dwell");
    ASSERT_EQ(d.seg.ranges.size(), d.take.segments.size()) << d.seg.seen;
    for (const auto& s : d.take.segments) EXPECT_GE(covered(s, d.seg.ranges), 0.95);
}

// Frames where both the truth and a detected range lie, over the truth's.
double recallOf(const std::vector<std::pair<int64_t, int64_t>>& truth, const std::vector<FrameRange>& found)
{
    int matched = 0;
    for (const auto& t : truth) matched += covered(t, found) >= 0.5;
    return truth.empty() ? 0 : double(matched) / double(truth.size());
}

TEST(Segments, RestsAtADifferentPlaceEachTimeAreLeftOutByConsensus)
{
    // The case: after each of ten grasps the hand is put down somewhere else on the table,
    // 0.15-0.6 m from the cup, turned differently, for 0.3-0.5 s: twenty holds, half of them rests.
    for (uint64_t seed : {1, 2, 3}) {
        human::Habits h;
        h.seed = seed;
        const human::Take take = human::perform("grasp", h);
        ASSERT_EQ(take.rests, 11);
        Recording rec = take.recording;
        FitRequest req;
        req.fixed.body = take.fixedBody;
        req.constrained.body = take.constrainedBody;
        const FitOutcome fit = runFit({&rec}, req);
        ASSERT_NE(fit.best(), nullptr) << fit.detection.seen;
        EXPECT_EQ(fit.best()->model->name(), "cylindrical") << fit.detection.seen;
        EXPECT_EQ(fit.segments.size(), 10u) << fit.detection.seen;
        EXPECT_GE(recallOf(take.segments, fit.segments), 0.95) << fit.detection.seen;
        EXPECT_NE(fit.detection.seen.find("left out as rests"), std::string::npos) << fit.detection.seen;
        // Each rest is listed with why, for the editor and the report.
        int rests = 0;
        for (const LeftOutHold& h : fit.detection.leftOut) rests += h.why == "not explained by the cylindrical model with the others";
        EXPECT_GE(rests, 9) << fit.detection.seen;
        const Json report = fitReportJson(fit, req);
        EXPECT_EQ(report["detection"]["left_out"].size(), fit.detection.leftOut.size());
    }
}

TEST(Segments, AHoldWhileCarryingIsOneDemonstration)
{
    // Each grasp of the cup is followed by carrying it 3 s to another place on the table (both bodies
    // moving, the relative pose still) and a rest of the hand elsewhere: one demonstration per carry,
    // not a continuous stretch.
    for (uint64_t seed : {4, 5}) {
        human::Habits h;
        h.seed = seed;
        h.carryS = 3;
        h.demonstrations = 8;
        const human::Take take = human::perform("grasp", h);
        Recording rec = take.recording;
        FitRequest req;
        req.fixed.body = take.fixedBody;
        req.constrained.body = take.constrainedBody;
        const FitOutcome fit = runFit({&rec}, req);
        EXPECT_EQ(fit.segmentMode, "dwell") << fit.detection.seen;
        ASSERT_NE(fit.best(), nullptr) << fit.detection.seen;
        EXPECT_EQ(fit.best()->model->name(), "cylindrical") << fit.detection.seen;
        EXPECT_EQ(fit.segments.size(), 8u) << fit.detection.seen;
        for (const auto& s : take.segments) EXPECT_GE(covered(s, fit.segments), 0.9) << fit.detection.seen;
    }
}

TEST(Segments, TwoHandsCarryingABoxHoldOnceEachPerCarry)
{
    // Both hands grip a box's handles, carry it 3 s across the table (box and hands moving, each hand
    // still relative to the box), let go and rest anywhere: each hand gives one demonstration per
    // carry, prismatic along its handle, not a continuous stretch.
    for (uint64_t seed : {6, 7}) {
        human::Habits h;
        h.seed = seed;
        h.carryS = 3;
        h.demonstrations = 7;
        const human::BoxTake take = human::carryBox(h);
        for (const char* hand : {"LeftHand", "RightHand"}) {
            FitRequest req;
            req.fixed.body = "Box";
            req.constrained.body = hand;
            const FitOutcome fit = runFit({&take.recording}, req);
            EXPECT_EQ(fit.segmentMode, "dwell") << hand << ": " << fit.detection.seen;
            ASSERT_NE(fit.best(), nullptr) << hand << ": " << fit.detection.seen;
            EXPECT_EQ(fit.best()->model->name(), "line×fixed") << hand << ": " << fit.detection.seen;
            EXPECT_EQ(fit.detection.model, "line×fixed") << hand << ": " << fit.detection.seen;
            EXPECT_EQ(fit.segments.size(), 7u) << hand << ": " << fit.detection.seen;
            for (const auto& s : take.segments) EXPECT_GE(covered(s, fit.segments), 0.9) << hand << ": " << fit.detection.seen;
        }
    }
}

TEST(Segments, PooledTakesAtDifferentRatesEachKeepTheirHolds)
{
    // Two sessions of grasps, one recorded at 60 Hz and one at 240 Hz, fitted together: every take's
    // windows, gaps and shortest hold are its own seconds at its own rate (at the faster rate's frames
    // the slower take's holds would be four times too short to count).
    std::vector<human::Take> takes;
    for (double rate : {60.0, 240.0}) {
        human::Habits h;
        h.seed = uint64_t(rate);
        h.frameRate = rate;
        h.demonstrations = 6;
        h.holdMinS = 0.35, h.holdMaxS = 0.7;
        takes.push_back(human::perform("grasp", h));
    }
    FitRequest req;
    req.fixed.body = takes[0].fixedBody;
    req.constrained.body = takes[0].constrainedBody;
    const FitOutcome fit = runFit({&takes[0].recording, &takes[1].recording}, req);
    ASSERT_NE(fit.best(), nullptr) << fit.detection.seen;
    EXPECT_EQ(fit.best()->model->name(), "cylindrical") << fit.detection.seen;
    EXPECT_EQ(fit.segments.size(), 12u) << fit.detection.seen;
    for (int t = 0; t < 2; ++t) {
        std::vector<FrameRange> mine;
        for (const auto& r : fit.segments)
            if (r.take == t) mine.push_back(r);
        EXPECT_GE(recallOf(takes[size_t(t)].segments, mine), 0.95) << "take " << t + 1 << ": " << fit.detection.seen;
    }
    // The relative poses carry each take's rate, through pooling and subsets alike.
    EXPECT_DOUBLE_EQ(fit.all.rate(0, 0), 60);
    EXPECT_DOUBLE_EQ(fit.all.rate(1, 0), 240);
    EXPECT_DOUBLE_EQ(fit.used.rate(1, 0), 240);
}

TEST(Segments, OneOrTwoDemonstrationsAloneAreTheDemonstrations)
{
    // A take of a single grasp, or of two, with nothing else held: its holds are the demonstrations
    // (too few to tell a low-DoF set: the fit says what they support), not a stretch of the approach.
    for (int n : {1, 2}) {
        human::Habits h;
        h.seed = uint64_t(20 + n);
        h.demonstrations = n;
        h.restProbability = 0;
        const human::Take take = human::perform("grasp", h);
        FitRequest req;
        req.fixed.body = take.fixedBody;
        req.constrained.body = take.constrainedBody;
        const FitOutcome fit = runFit({&take.recording}, req);
        EXPECT_EQ(fit.segmentMode, "dwell") << n << ": " << fit.detection.seen;
        ASSERT_EQ(fit.segments.size(), size_t(n)) << fit.detection.seen;
        for (const auto& s : take.segments) EXPECT_GE(covered(s, fit.segments), 0.9) << n << ": " << fit.detection.seen;
        EXPECT_NE(fit.best(), nullptr) << fit.detection.seen;
    }
}

TEST(Segments, NothingFoundSaysWhatWasSeenAndWhatToChange)
{
    SynthOptions o;
    o.holdMinS = o.holdMaxS = 0.06;  // with the slow ends of the approach and retreat, ~0.18 s still
    o.demonstrations = 8;
    o.occlusionFraction = 0;
    try {
        detect("move", o);
        FAIL() << "stills of 0.2 s were taken for demonstrations";
    } catch (const NoDemonstrationsError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("shorter than the 0.25 s a hold needs"), std::string::npos) << m;
        EXPECT_NE(m.find("accept holds shorter than 0.25 s"), std::string::npos) << m;
        EXPECT_NE(e.seen().find("stills of 0.1"), std::string::npos) << e.seen();
    }
    // Accepting shorter holds finds them (a pause on the way as short is left out by the fit: off the set).
    SynthTake take = synthesizeSkill("move", o);
    FitRequest req;
    req.fixed.body = take.fixedBody;
    req.constrained.body = take.constrainedBody;
    req.detection.minHoldS = 0.1;
    FitOutcome out = runFit({&take.recording}, req);
    EXPECT_EQ(out.segmentMode, "dwell");
    EXPECT_EQ(out.segments.size(), take.segments.size()) << out.detection.seen;
}

TEST(Segments, StirsWithADifferentSpinEachAreOneTwoDofSkill)
{
    SynthOptions o;
    o.spinPerDemonstration = true;
    for (uint64_t seed : {1, 2, 3}) {
        o.seed = seed;
        SynthTake take = synthesizeSkill("mix", o);
        FitRequest req;
        req.fixed.body = take.fixedBody;
        req.constrained.body = take.constrainedBody;
        req.constrained.offset = {Mat3::Identity(), *take.constrainedPoint};
        FitOutcome out = runFit({&take.recording}, req);
        EXPECT_EQ(out.segmentMode, "continuous");
        ASSERT_TRUE(out.best());
        EXPECT_EQ(out.best()->model->name(), "circle×oneparallel") << "seed " << seed << ": " << out.detection.seen;
        EXPECT_EQ(out.segments.size(), take.segments.size()) << out.detection.seen;
    }
}
