#include "nullspace_studio/fitting/model_selection.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/manifolds/manifolds.h"
#include "manifolds/least_squares.h"
#include "manifolds/product_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace nss {

using detail::evenSubsample;

namespace {

// The q-quantile of v (reorders v).
double quantileInPlace(std::vector<double>& v, double q)
{
    if (v.empty()) return 0;
    size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
}

// Trimmed refitting: fit, keep the poses within an adaptive cut-off (never fewer than the better half,
// so that a first fit pulled off by outliers still recovers), refit; three trims.
template <class Item, class Fit, class Score>
void robustFit(const std::vector<Item>& items, Fit fit, Score normalisedResidual)
{
    std::vector<Item> current = items;
    for (int round = 0; round < 4; ++round) {
        fit(current, round == 3);  // closed-form starts while trimming, refined at the end
        if (round == 3) break;
        std::vector<double> r;
        r.reserve(items.size());
        for (const auto& it : items) r.push_back(normalisedResidual(it));
        std::vector<double> sorted = r;
        const double median = quantileInPlace(sorted, 0.5);
        const double cut = std::max(std::clamp(3.0 * 1.4826 * median, 0.5, 2.0), median);
        std::vector<Item> next;
        for (size_t i = 0; i < items.size(); ++i)
            if (r[i] <= cut) next.push_back(items[i]);
        if (next.size() < 3) break;
        current.swap(next);
    }
}

// Residual dimensions the distinct poses offer per geometric parameter: two per parameter for a set
// with freedom (else a surface through a handful of demonstrations fits by chance), one for a single
// pose or rotation (one demonstration does define "exactly this").
bool hasSupport(const NullspaceModel& m, size_t distinct, bool determinedOnly = false)
{
    auto enough = [distinct, determinedOnly](int params, int dof, int dims) {
        return params == 0 || double(distinct) * (dims - dof) >= (dof == 0 || determinedOnly ? 1.0 : 2.0) * params;
    };
    if (auto* p = dynamic_cast<const ProductModel*>(&m))
        return enough(p->translation().parameterCount(), p->translation().dof(), 3) &&
               enough(p->rotation().parameterCount(), p->rotation().dof(), 3);
    return enough(m.parameterCount(), m.dof(), 6);
}

void score(CandidateFit& c, const std::vector<PoseResidual>& res, const SelectionOptions& o, size_t distinct,
           std::vector<char>* mask)
{
    static thread_local std::vector<double> dt, dr;  // reused: scoring runs once per candidate
    dt.clear();
    dr.clear();
    double st = 0, sr = 0;
    if (mask) mask->assign(res.size(), 0);
    for (size_t i = 0; i < res.size(); ++i) {
        if (res[i].translation <= o.maxTranslation && res[i].rotation <= o.maxRotation) {
            dt.push_back(res[i].translation);
            dr.push_back(res[i].rotation);
            st += res[i].translation * res[i].translation;
            sr += res[i].rotation * res[i].rotation;
            if (mask) (*mask)[i] = 1;
        }
    }
    c.inlierFraction = res.empty() ? 0 : double(dt.size()) / double(res.size());
    c.rmsTranslation = dt.empty() ? 0 : std::sqrt(st / double(dt.size()));
    c.rmsRotation = dr.empty() ? 0 : std::sqrt(sr / double(dr.size()));
    c.p95Translation = quantileInPlace(dt, 0.95);
    c.p95Rotation = quantileInPlace(dr, 0.95);
    c.supported = hasSupport(*c.model, distinct);
    c.accepted = c.inlierFraction >= o.minInlierFraction && c.supported;
    double data = 0;
    const double wt = 3.0 / o.maxTranslation, wr = 3.0 / o.maxRotation;
    for (const auto& r : res) {
        const double et = r.translation * wt, er = r.rotation * wr;
        data += std::min(et * et + er * er, 9.0);
    }
    // Frames of one dwell are not independent evidence: weigh the data by distinct poses.
    const double nEff = double(std::max<size_t>(2, distinct));
    c.cost = data * nEff / double(std::max<size_t>(1, res.size())) + c.model->parameterCount() * std::log(nEff);
}

} // namespace

Selection selectModel(const std::vector<Pose>& samples, const SelectionOptions& o)
{
    if (samples.size() < 5) throw JobError("too few relative poses to fit (" + std::to_string(samples.size()) + ")");
    std::vector<std::string> names = o.models.empty() ? candidateModelNames() : o.models;
    const std::vector<Pose> fitSet = evenSubsample(samples, o.fitSamples);
    const size_t n = samples.size();

    // Product factors are independent: fit each translation and rotation manifold once, and keep their
    // distances (on the fit set, and on all poses once a candidate needs them).
    struct Distances
    {
        std::vector<double> onFit, onAll;
    };
    std::map<std::string, std::unique_ptr<TranslationManifold>> tFits;
    std::map<std::string, std::unique_ptr<RotationManifold>> rFits;
    std::map<std::string, Distances> tDist, rDist;
    std::vector<Vec3> ts;
    std::vector<Mat3> Rs;
    for (const auto& s : fitSet) { ts.push_back(s.t); Rs.push_back(s.R); }
    auto translationDistances = [&](const std::string& tn, bool all) -> const std::vector<double>& {
        auto& v = all ? tDist[tn].onAll : tDist[tn].onFit;
        const auto& poses = all ? samples : fitSet;
        if (v.empty())
            for (const auto& p : poses) v.push_back(tFits[tn]->distance(p.t));
        return v;
    };
    auto rotationDistances = [&](const std::string& rn, bool all) -> const std::vector<double>& {
        auto& v = all ? rDist[rn].onAll : rDist[rn].onFit;
        const auto& poses = all ? samples : fitSet;
        if (v.empty())
            for (const auto& p : poses) v.push_back(rFits[rn]->distance(p.R));
        return v;
    };
    Selection sel;
    sel.distinctPoses = distinctPoseCount(fitSet, o.maxTranslation, o.maxRotation);
    for (const auto& name : names) {
        auto model = makeModel(name, o.metric);
        if (!model) throw JobError("unknown model '" + name + "'");
        std::function<std::vector<PoseResidual>(bool)> residuals;
        if (auto* product = dynamic_cast<ProductModel*>(model.get())) {
            const std::string tn = product->translation().name(), rn = product->rotation().name();
            if (!tFits.count(tn)) {
                auto t = makeTranslationManifold(tn);
                robustFit(ts, [&](const std::vector<Vec3>& pts, bool refine) { t->fit(pts, refine); },
                          [&](const Vec3& u) { return t->distance(u) / o.maxTranslation; });
                tFits[tn] = std::move(t);
            }
            if (!rFits.count(rn)) {
                auto r = makeRotationManifold(rn);
                robustFit(Rs, [&](const std::vector<Mat3>& rs, bool refine) { r->fit(rs, refine); },
                          [&](const Mat3& R) { return r->distance(R) / o.maxRotation; });
                rFits[rn] = std::move(r);
            }
            product->setFactors(*tFits[tn], *rFits[rn]);
            residuals = [&, tn, rn](bool all) {
                const auto &tr = translationDistances(tn, all), &rr = rotationDistances(rn, all);
                std::vector<PoseResidual> res(tr.size());
                for (size_t i = 0; i < tr.size(); ++i) res[i] = {tr[i], rr[i]};
                return res;
            };
        } else {
            robustFit(fitSet, [&](const std::vector<Pose>& s, bool refine) { model->fit(s, refine); },
                      [&](const Pose& x) {
                          auto r = model->residual(x, false);
                          return std::max(r.translation / o.maxTranslation, r.rotation / o.maxRotation);
                      });
            const NullspaceModel* m = model.get();
            residuals = [&, m](bool all) {
                const auto& poses = all ? samples : fitSet;
                std::vector<PoseResidual> res(poses.size());
                for (size_t i = 0; i < poses.size(); ++i) res[i] = m->residual(poses[i], false);
                return res;
            };
        }
        CandidateFit c;
        c.model = std::move(model);
        // Scored on the fit set first: a candidate far from acceptance there is not scored on all poses.
        score(c, residuals(false), o, sel.distinctPoses, nullptr);
        c.scoredOn = fitSet.size();
        if (fitSet.size() < n && c.inlierFraction >= o.minInlierFraction - 0.1) {
            score(c, residuals(true), o, sel.distinctPoses, nullptr);
            c.scoredOn = n;
        }
        sel.candidates.push_back(std::move(c));
        if (o.progress && !o.progress(double(sel.candidates.size()) / double(names.size() + 1))) throw Cancelled();
    }

    std::stable_sort(sel.candidates.begin(), sel.candidates.end(), [&](const CandidateFit& a, const CandidateFit& b) {
        if (a.model->dof() != b.model->dof()) return a.model->dof() < b.model->dof();
        return a.cost < b.cost;
    });
    for (size_t i = 0; i < sel.candidates.size(); ++i)
        if (sel.candidates[i].accepted) {
            chooseCandidate(sel, i, samples, o);
            break;
        }
    return sel;
}

void chooseCandidate(Selection& sel, size_t index, const std::vector<Pose>& samples, const SelectionOptions& o)
{
    sel.chosen = int(index);
    CandidateFit& c = sel.candidates[index];
    const size_t n = samples.size();
    std::vector<PoseResidual> res(n);
    for (size_t i = 0; i < n; ++i) res[i] = c.model->residual(samples[i], false);
    score(c, res, o, sel.distinctPoses, &sel.inliers);
    std::vector<Pose> in;
    for (size_t i = 0; i < n; ++i)
        if (sel.inliers[i]) in.push_back(samples[i]);
    c.model->setBoundsFrom(in, o.boundsTrim);
}

size_t distinctPoseCount(const std::vector<Pose>& samples, double translation, double rotation)
{
    const std::vector<Pose> s = evenSubsample(samples, 2000);
    const double t2 = 4 * translation * translation;
    const double minTrace = 1 + 2 * std::cos(std::min(M_PI, 2 * rotation));  // angle < 2 rotation
    std::vector<const Pose*> centres;
    for (const auto& p : s) {
        bool near = false;
        for (const Pose* c : centres)
            if ((c->t - p.t).squaredNorm() < t2 && (c->R.transpose() * p.R).trace() > minTrace) { near = true; break; }
        if (!near) centres.push_back(&p);
    }
    return centres.size();
}

size_t distinctPosesNeeded(const NullspaceModel& m)
{
    size_t n = 1;
    while (!hasSupport(m, n) && n < 1000) ++n;
    return n;
}

size_t posesToDetermine(const NullspaceModel& m)
{
    size_t n = 1;
    while (!hasSupport(m, n, true) && n < 1000) ++n;
    return n;
}

Json candidateToJson(const CandidateFit& c)
{
    Json j = {{"model", c.model->name()},
              {"dof", c.model->dof()},
              {"inlier_fraction", c.inlierFraction},
              {"rms_translation_m", c.rmsTranslation},
              {"rms_rotation_rad", c.rmsRotation},
              {"p95_translation_m", c.p95Translation},
              {"p95_rotation_rad", c.p95Rotation},
              {"supported", c.supported},
              {"distinct_poses_needed", distinctPosesNeeded(*c.model)},
              {"accepted", c.accepted},
              {"parameters", c.model->parameterCount()},
              {"cost", c.cost},
              {"scored_on", c.scoredOn}};
    if (!c.model->subgroup().empty()) j["subgroup"] = c.model->subgroup();
    return j;
}

} // namespace nss
