// Which holds are demonstrations: those one low-DoF model explains together, found by a consensus over
// holds (RANSAC with a hold as the unit), not by where the holds lie.
#include "nullspace_studio/fitting/segments.h"

#include "nullspace_studio/error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <random>

namespace nss::detail {
namespace {

struct Explained
{
    std::unique_ptr<NullspaceModel> model;  // fitted as it explained them
    std::vector<size_t> members;
    double residual = 0;  // summed squares of the members' residuals, in thresholds
    double distance = 0;  // the members' mean distance from the fixed frame's origin
};

Explained explainedBy(const NullspaceModel& m, const std::vector<Pose>& holds, const SelectionOptions& sel)
{
    Explained e;
    for (size_t i = 0; i < holds.size(); ++i) {
        const PoseResidual r = m.residual(holds[i], false);
        if (r.translation > sel.maxTranslation || r.rotation > sel.maxRotation) continue;
        e.members.push_back(i);
        e.residual += std::pow(r.translation / sel.maxTranslation, 2) + std::pow(r.rotation / sel.maxRotation, 2);
        e.distance += holds[i].t.norm();
    }
    if (!e.members.empty()) e.distance /= double(e.members.size());
    return e;
}

// More holds first; then nearer the fixed object (demonstrations happen at it, rests away from it);
// then the smaller residual.
bool better(const Explained& a, const Explained& b)
{
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    if (std::abs(a.distance - b.distance) > 1e-9) return a.distance < b.distance;
    return a.residual < b.residual;
}

// The largest set of holds `m` explains: from minimal samples (every one when there are few, else drawn),
// each fitted in closed form and scored on all holds; the best set refitted until it stops growing.
Explained consensusOf(NullspaceModel& m, const std::vector<Pose>& holds, const SelectionOptions& sel, size_t sample, Rng& rng)
{
    const size_t n = holds.size();
    Explained best;
    std::vector<Pose> picked(sample);
    auto tryFit = [&](const std::vector<Pose>& poses, bool refine) {
        try {
            m.fit(poses, refine);
        } catch (const std::exception&) {
            return false;  // a degenerate sample
        }
        return true;
    };
    auto tryIndices = [&](const std::vector<size_t>& idx) {
        stopIfAsked(sel);
        for (size_t k = 0; k < sample; ++k) picked[k] = holds[idx[k]];
        if (!tryFit(picked, false)) return;
        Explained e = explainedBy(m, holds, sel);
        if (better(e, best)) {
            e.model = m.clone();
            best = std::move(e);
        }
    };
    // Every minimal sample when there are at most kTries of them, else kTries drawn at random.
    constexpr double kTries = 300;
    double combinations = 1;
    for (size_t k = 0; k < sample; ++k) combinations = combinations * double(n - k) / double(k + 1);
    std::vector<size_t> idx(sample);
    if (combinations <= kTries) {
        std::iota(idx.begin(), idx.end(), size_t(0));
        while (true) {
            tryIndices(idx);
            size_t k = sample;
            while (k > 0 && idx[k - 1] == n - sample + k - 1) --k;
            if (k == 0) break;
            ++idx[k - 1];
            for (size_t j = k; j < sample; ++j) idx[j] = idx[j - 1] + 1;
        }
    } else {
        std::vector<size_t> all(n);
        std::iota(all.begin(), all.end(), size_t(0));
        for (int t = 0; t < int(kTries); ++t) {
            for (size_t k = 0; k < sample; ++k) std::swap(all[k], all[k + std::uniform_int_distribution<size_t>(0, n - 1 - k)(rng)]);
            std::copy(all.begin(), all.begin() + long(sample), idx.begin());
            tryIndices(idx);
        }
    }
    for (int round = 0; round < 3 && best.members.size() > sample; ++round) {
        std::vector<Pose> members;
        for (size_t i : best.members) members.push_back(holds[i]);
        if (!tryFit(members, true)) break;
        Explained e = explainedBy(m, holds, sel);
        if (!better(e, best)) break;
        e.model = m.clone();
        best = std::move(e);
    }
    return best;
}

} // namespace

namespace {

// Bits to tell one value in a range apart at a tolerance.
double bits(double range, double tolerance) { return std::log2(1 + std::max(0.0, range) / tolerance); }

// What the holds cost to describe with a model explaining `members` (a description length, in bits): each
// member by its coordinates over their extent among the members, each other hold as a whole pose over the
// extent all the holds span, and the model's parameters. A compact set of demonstrations at the object
// is cheap by its coordinates; rests strewn over the table cost as much inside a model as outside it.
double descriptionLength(NullspaceModel& m, const std::vector<Pose>& holds, const std::vector<size_t>& members,
                         const SelectionOptions& sel)
{
    std::vector<Pose> in;
    for (size_t i : members) in.push_back(holds[i]);
    m.setBoundsFrom(in);
    // Each coordinate at the resolution of the thresholds where the members are: the step that moves the
    // pose by one threshold (an angle round a circle of radius r resolves maxTranslation / r, not the
    // rotation threshold; a slide resolves maxTranslation, a turn maxRotation).
    const size_t dof = m.coordinates().size();
    std::vector<double> xi(dof), moved(dof);
    m.toCoordinates(in.front(), xi.data());
    const Pose at = m.fromCoordinates(xi.data());
    double each = 0;
    for (size_t j = 0; j < dof; ++j) {
        const Coordinate& c = m.coordinates()[j];
        constexpr double h = 1e-4;
        moved = xi, moved[j] += h;
        const Pose step = m.fromCoordinates(moved.data());
        const double perUnit = std::max((step.t - at.t).norm() / sel.maxTranslation, rotationAngle(step.R, at.R) / sel.maxRotation) / h;
        each += bits(c.fullCircle() ? 2 * M_PI : c.hi - c.lo, 1 / std::max(perUnit, 1e-9));
    }
    Vec3 lo = holds[0].t, hi = holds[0].t;
    for (const Pose& p : holds) lo = lo.cwiseMin(p.t), hi = hi.cwiseMax(p.t);
    double whole = 3 * bits(M_PI, sel.maxRotation);
    for (int a = 0; a < 3; ++a) whole += bits(hi[a] - lo[a], sel.maxTranslation);
    return double(members.size()) * each + double(holds.size() - members.size()) * whole +
           m.parameterCount() * std::log2(double(holds.size()) + 1);
}

// The set chosen, its model is the simplest that explains every member: the lowest DoF, then the fewest
// parameters (a nearly straight row of grips is a line, though a wide circle or a thin box of r3 may cost
// as few bits), so that what the report names is what the fit will find.
void nameTheSimplest(HoldConsensus& c, const std::vector<Pose>& holds, const SelectionOptions& sel)
{
    std::vector<Pose> members;
    for (size_t i : c.members) members.push_back(holds[i]);
    int bestParameters = makeModel(c.model, sel.metric)->parameterCount();
    for (const std::string& name : candidateModelNames()) {
        std::unique_ptr<NullspaceModel> m = makeModel(name, sel.metric);
        if (!m || m->dof() < 1 || m->dof() > c.dof || (m->dof() == c.dof && m->parameterCount() >= bestParameters)) continue;
        try {
            m->fit(members, true);
        } catch (const std::exception&) {
            continue;
        }
        if (explainedBy(*m, members, sel).members.size() != members.size()) continue;
        c.model = name, c.dof = m->dof(), bestParameters = m->parameterCount();
    }
}

} // namespace

bool posesDiffer(const std::vector<Pose>& poses, const SelectionOptions& sel)
{
    for (size_t a = 0; a < poses.size(); ++a)
        for (size_t b = a + 1; b < poses.size(); ++b)
            if ((poses[a].t - poses[b].t).norm() > sel.maxTranslation || rotationAngle(poses[a].R, poses[b].R) > sel.maxRotation)
                return true;
    return false;
}

HoldConsensus holdConsensus(const std::vector<Pose>& holds, const SelectionOptions& sel)
{
    HoldConsensus out;
    double cheapest = HUGE_VAL;
    for (const std::string& name : candidateModelNames()) {
        std::unique_ptr<NullspaceModel> m = makeModel(name, sel.metric);
        // A discrete skill's demonstrations differ (no 0-DoF model); a model that constrains only one of the
        // six coordinates (5 DoF) explains a share of any holds by chance, rests and pauses included.
        if (!m || m->dof() < 1 || m->dof() > 4) continue;
        stopIfAsked(sel);
        const size_t sample = std::max<size_t>(1, posesToDetermine(*m));
        // Enough: as many as the model needs to be supported, and two beyond the sample that defines it.
        const size_t needed = std::max({distinctPosesNeeded(*m), sample + 2, size_t(4)});
        if (holds.size() < needed) continue;
        Rng rng(std::hash<std::string>{}(name) ^ 0x5eedULL);
        const Explained e = consensusOf(*m, holds, sel, sample, rng);
        if (!e.model || e.members.size() < needed) continue;
        std::vector<Pose> members;
        for (size_t i : e.members) members.push_back(holds[i]);
        if (!posesDiffer(members, sel)) continue;
        // Of the models that explain enough, the one that describes all the holds in the fewest bits.
        const double cost = descriptionLength(*e.model, holds, e.members, sel);
        if (cost < cheapest) {
            cheapest = cost;
            out.model = name;
            out.dof = m->dof();
            out.members = e.members;
            out.bits = cost;
        }
    }
    if (!out.model.empty()) nameTheSimplest(out, holds, sel);
    return out;
}

} // namespace nss::detail
