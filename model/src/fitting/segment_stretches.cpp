// Continuous skills: the low-DoF model that explains the most frames (a consensus over short windows,
// grown across demonstrations that differ in a coordinate constant within each), and its stretches.
#include "nullspace_studio/fitting/segments.h"

#include "nullspace_studio/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nss::detail {
namespace {

struct Hypothesis
{
    std::unique_ptr<NullspaceModel> model;
    double score = -1;
};

bool explains(const NullspaceModel& m, const Pose& p, const SelectionOptions& sel)
{
    auto r = m.residual(p, false);
    return r.translation <= sel.maxTranslation && r.rotation <= sel.maxRotation;
}

} // namespace

Segmentation detectStretches(const RelativePoses& rel, double rate, const SelectionOptions& sel,
                             const SegmentOptions& o, const std::vector<char>& ignore)
{
    Segmentation out;
    std::vector<std::string> lowDof, growable;
    for (const auto& n : candidateModelNames())
        if (auto m = makeModel(n, sel.metric); m && m->dof() >= 1 && m->dof() <= 3) {
            growable.push_back(n);
            if (m->dof() <= 2) lowDof.push_back(n);
        }
    std::vector<size_t> counted;
    for (size_t i = 0; i < rel.size(); ++i)
        if (ignore.empty() || !ignore[i]) counted.push_back(i);
    std::vector<size_t> scoreIdx;
    const size_t nScore = std::min<size_t>(counted.size(), 600);
    for (size_t i = 0; i < nScore; ++i) scoreIdx.push_back(counted[i * counted.size() / nScore]);
    auto score = [&](const NullspaceModel& m) {
        size_t in = 0;
        for (size_t i : scoreIdx) in += explains(m, rel.poses[i], sel);
        return double(in) / double(std::max<size_t>(1, nScore)) - 0.03 * m.dof();
    };

    // Windows of hypothesisWindowS (at most ~48, spread over the takes).
    auto windowAt = [&](size_t i) { return std::max<int64_t>(8, int64_t(o.hypothesisWindowS * rel.rate(rel.take[i], rate))); };
    std::vector<std::vector<Pose>> windows;
    const size_t stride = std::max<size_t>(size_t(windowAt(0) / 2), rel.size() / 48);
    for (size_t start = 0; start < rel.size(); start += stride) {
        const int64_t win = windowAt(start);
        std::vector<Pose> w;
        for (size_t k = start; k < rel.size() && rel.take[k] == rel.take[start] && rel.frame[k] - rel.frame[start] < win; ++k)
            w.push_back(rel.poses[k]);
        if (w.size() >= size_t(win / 2)) windows.push_back(std::move(w));
    }
    auto moving = [&](const std::vector<Pose>& w) {
        Vec3 lo = w.front().t, hi = w.front().t;
        double turn = 0;
        for (const auto& p : w) lo = lo.cwiseMin(p.t), hi = hi.cwiseMax(p.t), turn = std::max(turn, rotationAngle(p.R, w.front().R));
        return (hi - lo).norm() > sel.maxTranslation || turn > sel.maxRotation;
    };
    Hypothesis best;
    for (const auto& w : windows) {
        stopIfAsked(sel);
        if (!moving(w)) continue;  // a continuous skill moves: still windows (rests, holds) seed nothing
        for (const auto& name : lowDof) {
            auto m = makeModel(name, sel.metric);
            m->fit(w, false);
            if (double s = score(*m); s > best.score) best = {std::move(m), s};
        }
    }

    // Growing: a window the hypothesis does not explain, fitted together with what it does, may show a
    // coordinate that each demonstration keeps constant (the spoon's spin from one stir to the next).
    for (int round = 0; round < 3 && best.model; ++round) {
        std::vector<Pose> inliers;
        for (size_t i : counted)
            if (explains(*best.model, rel.poses[i], sel)) inliers.push_back(rel.poses[i]);
        if (inliers.size() < 10) break;
        std::vector<Pose> base;
        for (size_t i = 0; i < 200; ++i) base.push_back(inliers[i * inliers.size() / 200]);
        Hypothesis grown;
        for (const auto& w : windows) {
            stopIfAsked(sel);
            size_t in = 0;
            for (const auto& p : w) in += explains(*best.model, p, sel);
            if (2 * in > w.size() || !moving(w)) continue;
            std::vector<Pose> both = base;
            both.insert(both.end(), w.begin(), w.end());
            for (const auto& name : growable) {
                auto m = makeModel(name, sel.metric);
                if (m->dof() < best.model->dof() || m->dof() > best.model->dof() + 1) continue;
                m->fit(both, false);
                if (double s = score(*m); s > grown.score) grown = {std::move(m), s};
            }
        }
        if (!grown.model || grown.score < best.score + 0.05) break;
        best = std::move(grown);
    }
    if (!best.model || best.score < 0.15) {
        char b[160];
        std::snprintf(b, sizeof b, "no stretch that a model of 1-2 DoF explains (the best explains %.0f%% of the frames, 15%% needed)",
                      100 * std::max(0.0, best.score + (best.model ? 0.03 * best.model->dof() : 0)));
        out.seen = b;
        return out;
    }
    // Refit the winning hypothesis on everything it explains, then keep its stretches.
    for (int round = 0; round < 2; ++round) {
        std::vector<Pose> in;
        for (size_t i : counted)
            if (explains(*best.model, rel.poses[i], sel)) in.push_back(rel.poses[i]);
        if (in.size() >= 10) best.model->fit(in, true);
    }
    std::vector<char> mark(rel.size());
    for (size_t i = 0; i < rel.size(); ++i) mark[i] = explains(*best.model, rel.poses[i], sel);
    for (auto [a, b] : markedRuns(rel, mark, o.maxGapS, rate, 5)) {
        const double span = double(rel.frame[b] - rel.frame[a] + 1), takeRate = rel.rate(rel.take[a], rate);
        if (span < o.minStretchS * takeRate) continue;
        size_t in = 0;
        std::vector<Pose> run;
        for (size_t k = a; k <= b; ++k) in += mark[k], run.push_back(rel.poses[k]);
        if (!moving(run)) continue;  // a rest that happens to lie on the set is not a demonstration
        out.ranges.push_back({rel.take[a], rel.frame[a], rel.frame[b]});
        // Frames explained over frames spanned (gaps lower it), and short stretches less sure.
        out.confidence.push_back(std::min(1.0, double(in) / span * 1.05) * std::min(1.0, span / (2 * o.minStretchS * takeRate)));
    }
    char b[160];
    std::snprintf(b, sizeof b, "%zu stretch%s that a %s model explains", out.ranges.size(), out.ranges.size() == 1 ? "" : "es",
                  best.model->name().c_str());
    out.seen = b;
    if (out.ranges.empty()) {
        out.seen += ", none of them " + std::to_string(int(o.minStretchS * 1000)) + " ms long";
        return out;
    }
    out.mode = "continuous";
    out.model = best.model->name();
    return out;
}

} // namespace nss::detail
