// Telling demonstrations from the rest of a take: holds at differing poses (discrete skills), or the
// stretches a low-DoF model explains (continuous ones).
#include "nullspace_studio/fitting/segments.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// Which holds are demonstrations: not a pose held again and again (a rest, or the top of every pour),
// not outside the cluster the others form (a rest far from the fixed object).
struct HoldRoles
{
    std::vector<const Hold*> demonstrations, repeated, outside, shorter;
};

HoldRoles classify(const std::vector<Hold>& holds, const SelectionOptions& sel, const SegmentOptions& o)
{
    HoldRoles out;
    std::vector<const Hold*> longEnough;
    for (const auto& h : holds) (h.seconds + 1e-9 >= o.minHoldS ? longEnough : out.shorter).push_back(&h);
    std::vector<const Hold*> rest;
    for (const Hold* h : longEnough) {
        int same = 0;
        for (const Hold* g : longEnough)
            same += (g->mean.t - h->mean.t).norm() < sel.maxTranslation && rotationAngle(g->mean.R, h->mean.R) < sel.maxRotation;
        (same >= 3 ? out.repeated : rest).push_back(h);
    }
    if (rest.size() >= 4) {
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
    } else {
        out.demonstrations = rest;
    }
    return out;
}

// Do the demonstration holds differ from one another (more than the thresholds of one pose)?
bool differ(const std::vector<const Hold*>& hs, const SelectionOptions& sel)
{
    Vec3 c = Vec3::Zero();
    std::vector<Mat3> Rs;
    for (const Hold* h : hs) c += h->mean.t, Rs.push_back(h->mean.R);
    c /= double(hs.size());
    const Mat3 Rm = meanRotation(Rs.data(), Rs.size());
    double spreadT = 0, spreadR = 0;
    for (const Hold* h : hs)
        spreadT = std::max(spreadT, (h->mean.t - c).norm()), spreadR = std::max(spreadR, rotationAngle(h->mean.R, Rm));
    return spreadT > sel.maxTranslation || spreadR > sel.maxRotation;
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

    const std::vector<Hold> holds = findHolds(rel, rate, noise, o);
    const HoldRoles roles = classify(holds, sel, o);
    std::string seen;
    auto add = [&](const std::string& s) { seen += (seen.empty() ? "" : ", ") + s; };
    if (!roles.demonstrations.empty()) add(holdsText(roles.demonstrations, "hold"));
    if (!roles.repeated.empty()) add(holdsText(roles.repeated, "hold") + " at a pose held again and again (rests)");
    if (!roles.outside.empty()) add(holdsText(roles.outside, "hold") + " away from where the others are (rests)");
    if (!roles.shorter.empty())
        add(holdsText(roles.shorter, "still") + ", shorter than the " + seconds(o.minHoldS, o.minHoldS) + " a hold needs");
    if (holds.empty()) add("no holds");

    const bool discrete = roles.demonstrations.size() >= 3 && differ(roles.demonstrations, sel);
    // Poses held again and again (rests, or the top of every pour) count neither for nor against a
    // continuous hypothesis: it is judged by how it moves.
    std::vector<char> rests(rel.size(), 0);
    for (const auto* group : {&roles.repeated, &roles.outside})
        for (const Hold* h : *group)
            std::fill(rests.begin() + long(h->first), rests.begin() + long(h->last) + 1, 1);
    Segmentation stretches = detail::detectStretches(rel, rate, sel, o, rests);
    if (discrete && !stretches.mode.empty()) {
        // Both readings fit. Holds are the skill unless the stretches move along the set for longer
        // than the holds last (a stroke's ends can be still for a moment too).
        const int64_t margin = std::llround(0.15 * rate);
        int64_t holdFrames = 0, movingFrames = 0;
        for (const Hold* h : roles.demonstrations) holdFrames += rel.frame[h->last] - rel.frame[h->first] + 1;
        for (const auto& r : stretches.ranges)
            for (int64_t f = r.first; f <= r.last; ++f) {
                bool nearHold = false;
                for (const auto& h : holds)
                    nearHold |= rel.take[h.first] == r.take && f >= rel.frame[h.first] - margin && f <= rel.frame[h.last] + margin;
                movingFrames += !nearHold;
            }
        if (movingFrames > holdFrames) {
            stretches.noise = out.noise;
            stretches.seen = seen + "; " + stretches.seen;
            return stretches;
        }
    }
    if (discrete) {
        out.mode = "dwell";
        std::vector<const Hold*> hs = roles.demonstrations;
        std::sort(hs.begin(), hs.end(), [](const Hold* a, const Hold* b) { return a->first < b->first; });
        for (const Hold* h : hs) {
            out.ranges.push_back({rel.take[h->first], rel.frame[h->first], rel.frame[h->last]});
            out.confidence.push_back(holdConfidence(*h, o));
        }
        out.seen = seen;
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
