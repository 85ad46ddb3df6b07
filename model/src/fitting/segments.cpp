// Telling demonstrations from the rest of a take: holds at differing poses (discrete skills), or the
// stretches a low-DoF model explains (continuous ones).
#include "nullspace_studio/fitting/segments.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace nss {
namespace {

std::string seconds(double lo, double hi)
{
    char b[64];
    if (std::abs(hi - lo) < 0.005) std::snprintf(b, sizeof b, "%.2f s", lo);
    else std::snprintf(b, sizeof b, "%.2f-%.2f s", lo, hi);
    return b;
}

std::string holdsText(const std::vector<const Hold*>& hs, const char* what)
{
    double lo = 1e300, hi = 0;
    for (const Hold* h : hs) lo = std::min(lo, h->seconds), hi = std::max(hi, h->seconds);
    return std::to_string(hs.size()) + " " + what + (hs.size() == 1 ? "" : "s") + " of " + seconds(lo, hi);
}

// Which holds are demonstrations: not a pose held again and again (a rest, or the top of every pour);
// of the others, those one low-DoF model explains together (detail::holdConsensus). Where no model
// explains enough of them, the old cue decides: not outside the cluster the others form.
struct HoldRoles
{
    std::vector<const Hold*> demonstrations, repeated, unexplained, outside, shorter, passing;
    std::string model;  // the consensus's model, when it decided
};

// A pause on the way: the motion into the hold goes on out of it in the same direction (the poses a
// fifth of a second before and after lie on opposite sides, 2 cm or more away), where a demonstration
// or a rest is reached and left again (approach and retreat on the same side).
bool passesThrough(const RelativePoses& rel, const Hold& h, double rate)
{
    const int64_t span = std::max<int64_t>(2, std::llround(0.2 * rel.rate(rel.take[h.first], rate)));
    auto at = [&](size_t from, int step) -> const Pose* {
        for (long i = long(from); i >= 0 && i < long(rel.size()) && rel.take[size_t(i)] == rel.take[from]; i += step)
            if (std::abs(rel.frame[size_t(i)] - rel.frame[from]) >= span) return &rel.poses[size_t(i)];
        return nullptr;
    };
    const Pose *before = at(h.first, -1), *after = at(h.last, 1);
    if (!before || !after) return false;
    const Vec3 in = before->t - h.mean.t, out = after->t - h.mean.t;
    return in.norm() > 0.02 && out.norm() > 0.02 && in.dot(out) < -0.95 * in.norm() * out.norm();
}

HoldRoles classify(const RelativePoses& rel, double rate, const std::vector<Hold>& holds, const SelectionOptions& sel,
                   const SegmentOptions& o)
{
    HoldRoles out;
    std::vector<const Hold*> longEnough;
    for (const auto& h : holds) {
        if (h.seconds + 1e-9 < o.minHoldS) out.shorter.push_back(&h);
        else if (passesThrough(rel, h, rate)) out.passing.push_back(&h);
        else longEnough.push_back(&h);
    }
    std::vector<const Hold*> rest;
    for (const Hold* h : longEnough) {
        int same = 0;
        for (const Hold* g : longEnough)
            same += (g->mean.t - h->mean.t).norm() < sel.maxTranslation && rotationAngle(g->mean.R, h->mean.R) < sel.maxRotation;
        (same >= 3 ? out.repeated : rest).push_back(h);
    }
    if (rest.size() < 4) {
        out.demonstrations = rest;
        return out;
    }
    std::vector<Pose> means;
    for (const Hold* h : rest) means.push_back(h->mean);
    const detail::HoldConsensus consensus = detail::holdConsensus(means, sel);
    if (!consensus.model.empty()) {
        out.model = consensus.model;
        std::vector<char> in(rest.size(), 0);
        for (size_t i : consensus.members) in[i] = 1;
        for (size_t i = 0; i < rest.size(); ++i) (in[i] ? out.demonstrations : out.unexplained).push_back(rest[i]);
        // A pose held again and again is a rest only as a tie-breaker: grips that happen to fall on one
        // spot of the set the others span are demonstrations too.
        std::vector<Pose> members;
        for (const Hold* h : out.demonstrations) members.push_back(h->mean);
        std::unique_ptr<NullspaceModel> m = makeModel(consensus.model, sel.metric);
        m->fit(members, true);
        std::vector<const Hold*> repeated;
        for (const Hold* h : out.repeated) {
            const PoseResidual r = m->residual(h->mean, false);
            (r.translation <= sel.maxTranslation && r.rotation <= sel.maxRotation ? out.demonstrations : repeated).push_back(h);
        }
        out.repeated = repeated;
        return out;
    }
    std::vector<double> xs[3], d;
    for (const Hold* h : rest)
        for (int a = 0; a < 3; ++a) xs[a].push_back(h->mean.t[a]);
    Vec3 c;
    for (int a = 0; a < 3; ++a) {
        std::nth_element(xs[a].begin(), xs[a].begin() + long(xs[a].size() / 2), xs[a].end());
        c[a] = xs[a][xs[a].size() / 2];
    }
    for (const Hold* h : rest) d.push_back((h->mean.t - c).norm());
    std::vector<double> ds = d;
    std::nth_element(ds.begin(), ds.begin() + long(ds.size() / 2), ds.end());
    const double limit = 3 * ds[ds.size() / 2] + 2 * sel.maxTranslation;
    for (size_t i = 0; i < rest.size(); ++i) (d[i] > limit ? out.outside : out.demonstrations).push_back(rest[i]);
    return out;
}

// A hold's confidence: long enough by a margin, and still well within the noise.
double holdConfidence(const Hold& h, const SegmentOptions& o)
{
    const double length = std::min(1.0, h.seconds / (2 * o.minHoldS));
    const double still = std::clamp(1.0 - 0.6 * (h.spread - 0.75), 0.3, 1.0);
    return length * still;
}

} // namespace

Segmentation detectSegments(const RelativePoses& rel, double rate, const SelectionOptions& sel, const SegmentOptions& o)
{
    if (rel.size() < 10) throw JobError("too few tracked frames to find the demonstrations");
    Segmentation out;
    out.noise = estimateTrackingNoise(rel, rate);
    // A noiseless take (a simulation) still gets thresholds: a hundredth of the fit's own.
    TrackingNoise noise = out.noise;
    noise.translation = std::max(noise.translation, 0.01 * sel.maxTranslation);
    noise.rotation = std::max(noise.rotation, 0.01 * sel.maxRotation);

    stopIfAsked(sel);
    const std::vector<Hold> holds = findHolds(rel, rate, noise, o);
    const HoldRoles roles = classify(rel, rate, holds, sel, o);
    std::string seen;
    auto add = [&](const std::string& s) { seen += (seen.empty() ? "" : ", ") + s; };
    if (!roles.demonstrations.empty()) add(holdsText(roles.demonstrations, "hold"));
    if (!roles.repeated.empty()) add(holdsText(roles.repeated, "hold") + " at a pose held again and again (rests)");
    if (!roles.unexplained.empty())
        add(holdsText(roles.unexplained, "hold") + " left out as rests: none fits the " + roles.model + " model with the others");
    if (!roles.outside.empty()) add(holdsText(roles.outside, "hold") + " away from where the others are (rests)");
    if (!roles.passing.empty()) add(holdsText(roles.passing, "pause") + " on the way, the motion going on through");
    if (!roles.shorter.empty())
        add(holdsText(roles.shorter, "still") + ", shorter than the " + seconds(o.minHoldS, o.minHoldS) + " a hold needs");
    if (holds.empty()) add("no holds");

    std::vector<Pose> demonstrated;
    for (const Hold* h : roles.demonstrations) demonstrated.push_back(h->mean);
    // One or two holds with nothing else held in the take are demonstrations too (a take of a single
    // grasp), unless a continuous reading moves for longer than they last (below).
    const bool onlyThese = roles.repeated.empty() && roles.unexplained.empty() && roles.outside.empty();
    const bool discrete = demonstrated.size() >= 3 ? detail::posesDiffer(demonstrated, sel) : !demonstrated.empty() && onlyThese;
    // Poses held again and again (rests, or the top of every pour) count neither for nor against a
    // continuous hypothesis: it is judged by how it moves.
    std::vector<char> rests(rel.size(), 0);
    for (const auto* group : {&roles.repeated, &roles.outside, &roles.unexplained, &roles.passing})
        for (const Hold* h : *group)
            std::fill(rests.begin() + long(h->first), rests.begin() + long(h->last) + 1, 1);
    Segmentation stretches = detail::detectStretches(rel, rate, sel, o, rests);
    if (discrete && !stretches.mode.empty()) {
        // Both readings fit. Holds are the skill unless the stretches move along the set for longer
        // than the holds last (a stroke's ends can be still for a moment too).
        double holdSeconds = 0, movingSeconds = 0;
        for (const Hold* h : roles.demonstrations) holdSeconds += h->seconds;
        for (const auto& r : stretches.ranges) {
            const double takeRate = rel.rate(r.take, rate);
            const int64_t margin = std::llround(0.15 * takeRate);
            for (int64_t f = r.first; f <= r.last; ++f) {
                bool nearHold = false;
                for (const auto& h : holds)
                    nearHold |= rel.take[h.first] == r.take && f >= rel.frame[h.first] - margin && f <= rel.frame[h.last] + margin;
                if (!nearHold) movingSeconds += 1 / takeRate;
            }
        }
        if (movingSeconds > holdSeconds) {
            stretches.noise = out.noise;
            stretches.seen = seen + "; " + stretches.seen;
            return stretches;
        }
    }
    if (discrete) {
        out.mode = "dwell";
        out.model = roles.model;
        std::vector<const Hold*> hs = roles.demonstrations;
        std::sort(hs.begin(), hs.end(), [](const Hold* a, const Hold* b) { return a->first < b->first; });
        for (const Hold* h : hs) {
            out.ranges.push_back({rel.take[h->first], rel.frame[h->first], rel.frame[h->last]});
            out.confidence.push_back(holdConfidence(*h, o));
        }
        out.seen = seen;
        auto leave = [&](const std::vector<const Hold*>& group, const std::string& why) {
            for (const Hold* h : group) out.leftOut.push_back({{rel.take[h->first], rel.frame[h->first], rel.frame[h->last]}, why});
        };
        leave(roles.repeated, "rest: a pose held again and again");
        leave(roles.outside, "rest: away from where the others are");
        leave(roles.unexplained, "not explained by the " + roles.model + " model with the others");
        // Stills of under half a hold's length are the hand slowing down, not holds anyone would take in.
        std::vector<const Hold*> nearlyLongEnough;
        for (const Hold* h : roles.shorter)
            if (h->seconds >= 0.5 * o.minHoldS) nearlyLongEnough.push_back(h);
        leave(nearlyLongEnough, "too short");
        leave(roles.passing, "a pause on the way");
        std::sort(out.leftOut.begin(), out.leftOut.end(), [](const LeftOutHold& a, const LeftOutHold& b) {
            return std::tie(a.range.take, a.range.first) < std::tie(b.range.take, b.range.first);
        });
        return out;
    }
    if (!stretches.mode.empty()) {
        stretches.noise = out.noise;
        stretches.seen = seen + "; " + stretches.seen;
        return stretches;
    }
    std::string change = "mark the demonstrations' frames";
    if (roles.shorter.size() >= 3 && roles.demonstrations.size() < 3)
        change += ", or accept holds shorter than " + seconds(o.minHoldS, o.minHoldS);
    else if (roles.demonstrations.size() >= 3)
        change = "the holds are all at one pose: a discrete skill needs poses that differ; " + change;
    throw NoDemonstrationsError(seen + "; " + stretches.seen, change);
}

} // namespace nss
