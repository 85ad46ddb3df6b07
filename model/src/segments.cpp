#include "nss/segments.h"

#include "nss/error.h"

#include <algorithm>
#include <cmath>

namespace nss {
namespace {

// Runs of marked poses that are consecutive in one take (gaps up to maxGap frames bridged).
std::vector<std::pair<size_t, size_t>> runs(const RelativePoses& rel, const std::vector<char>& mark, int64_t maxGap)
{
    std::vector<std::pair<size_t, size_t>> out;
    size_t i = 0;
    while (i < rel.size()) {
        if (!mark[i]) { ++i; continue; }
        size_t j = i;
        for (size_t k = i + 1; k < rel.size(); ++k) {
            if (rel.take[k] != rel.take[j] || rel.frame[k] - rel.frame[j] > maxGap + 1) break;
            if (mark[k]) j = k;
        }
        out.push_back({i, j});
        i = j + 1;
    }
    return out;
}

FrameRange rangeOf(const RelativePoses& rel, std::pair<size_t, size_t> r)
{
    return {rel.take[r.first], rel.frame[r.first], rel.frame[r.second]};
}

std::vector<char> dwellMask(const RelativePoses& rel, double rate, const SegmentOptions& o)
{
    const int64_t half = std::max<int64_t>(1, int64_t(o.dwellWindowS * rate / 2));
    std::vector<char> still(rel.size(), 0);
    for (size_t i = 0; i < rel.size(); ++i) {
        bool ok = true;
        size_t span = 0;
        for (size_t j = i; j-- > 0 && ok;) {
            if (rel.take[j] != rel.take[i] || rel.frame[i] - rel.frame[j] > half) break;
            ok = (rel.poses[j].t - rel.poses[i].t).norm() < o.dwellTranslation &&
                 rotationAngle(rel.poses[j].R, rel.poses[i].R) < o.dwellRotation;
            ++span;
        }
        for (size_t j = i + 1; j < rel.size() && ok; ++j) {
            if (rel.take[j] != rel.take[i] || rel.frame[j] - rel.frame[i] > half) break;
            ok = (rel.poses[j].t - rel.poses[i].t).norm() < o.dwellTranslation &&
                 rotationAngle(rel.poses[j].R, rel.poses[i].R) < o.dwellRotation;
            ++span;
        }
        still[i] = ok && double(span) >= o.dwellWindowS * rate * 0.3;  // enough tracked frames around it
    }
    return still;
}

} // namespace

Segmentation detectSegments(const RelativePoses& rel, double rate, const SelectionOptions& sel,
                            const SegmentOptions& o)
{
    if (rel.size() < 10) throw JobError("too few tracked frames to find the demonstrations");
    Segmentation out;

    // Discrete skills: long dwells at poses that differ from one demonstration to the next.
    std::vector<std::pair<size_t, size_t>> dwells;
    // Occlusion gaps (up to a quarter second) do not split a dwell.
    for (auto r : runs(rel, dwellMask(rel, rate, o), int64_t(0.25 * rate)))
        if (double(rel.frame[r.second] - rel.frame[r.first] + 1) >= o.minDwellS * rate) dwells.push_back(r);
    if (dwells.size() >= 3) {
        std::vector<Pose> means;
        for (auto [a, b] : dwells) means.push_back(rel.poses[(a + b) / 2]);
        Vec3 c = Vec3::Zero();
        for (const auto& m : means) c += m.t;
        c /= double(means.size());
        std::vector<Mat3> Rs;
        for (const auto& m : means) Rs.push_back(m.R);
        Mat3 Rm = meanRotation(Rs.data(), Rs.size());
        double spreadT = 0, spreadR = 0;
        for (const auto& m : means) {
            spreadT = std::max(spreadT, (m.t - c).norm());
            spreadR = std::max(spreadR, rotationAngle(m.R, Rm));
        }
        if (spreadT > sel.maxTranslation || spreadR > sel.maxRotation) {
            out.mode = "dwell";
            for (auto r : dwells) out.ranges.push_back(rangeOf(rel, r));
            return out;
        }
    }

    // Continuous skills: hypotheses from short windows, scored on the whole take (consensus).
    std::vector<std::string> lowDof;
    for (const auto& n : candidateModelNames())
        if (auto m = makeModel(n, sel.metric); m && m->dof() >= 1 && m->dof() <= 2) lowDof.push_back(n);
    std::vector<size_t> scoreIdx;
    const size_t nScore = std::min<size_t>(rel.size(), 600);
    for (size_t i = 0; i < nScore; ++i) scoreIdx.push_back(i * rel.size() / nScore);
    const int64_t win = std::max<int64_t>(8, int64_t(o.hypothesisWindowS * rate));
    double bestScore = -1;
    std::unique_ptr<NullspaceModel> best;
    // At most ~48 windows, spread over the takes.
    const size_t stride = std::max<size_t>(size_t(win / 2), rel.size() / 48);
    for (size_t start = 0; start < rel.size(); start += stride) {
        std::vector<Pose> window;
        for (size_t k = start; k < rel.size() && rel.take[k] == rel.take[start] &&
                               rel.frame[k] - rel.frame[start] < win; ++k)
            window.push_back(rel.poses[k]);
        if (window.size() < size_t(win / 2)) continue;
        for (const auto& name : lowDof) {
            auto m = makeModel(name, sel.metric);
            m->fit(window, false);
            size_t in = 0;
            for (size_t i : scoreIdx) {
                auto r = m->residual(rel.poses[i], false);
                in += r.translation <= sel.maxTranslation && r.rotation <= sel.maxRotation;
            }
            double score = double(in) / double(nScore) - 0.03 * m->dof();
            if (score > bestScore) { bestScore = score; best = std::move(m); }
        }
    }
    if (!best || bestScore < 0.15)
        throw JobError("found no demonstrations: no dwell periods and no stretch that a low-DoF model explains "
                       "(give the frames with --frames)");
    // Refit the winning hypothesis on everything it explains, then keep its stretches.
    for (int round = 0; round < 2; ++round) {
        std::vector<Pose> in;
        for (const auto& p : rel.poses) {
            auto r = best->residual(p, false);
            if (r.translation <= sel.maxTranslation && r.rotation <= sel.maxRotation) in.push_back(p);
        }
        if (in.size() >= 10) best->fit(in, true);
    }
    std::vector<char> mark(rel.size());
    for (size_t i = 0; i < rel.size(); ++i) {
        auto r = best->residual(rel.poses[i], false);
        mark[i] = r.translation <= sel.maxTranslation && r.rotation <= sel.maxRotation;
    }
    out.mode = "continuous";
    out.model = best->name();
    for (auto r : runs(rel, mark, 5))
        if (double(rel.frame[r.second] - rel.frame[r.first] + 1) >= o.minStretchS * rate)
            out.ranges.push_back(rangeOf(rel, r));
    if (out.ranges.empty()) throw JobError("found no demonstration stretch long enough (give the frames with --frames)");
    return out;
}

} // namespace nss
