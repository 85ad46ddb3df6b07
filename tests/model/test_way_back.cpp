// The way back never flips: fit -> constraints -> rebuilt nullspace holds the fitted one exactly, for
// random offsets between each body's tracked frame and its geometry (a marker cluster is put on an
// object any way round) and for object geometries made at random, whatever their sense.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/synth/synth.h"

#include <gtest/gtest.h>

#include <map>

using namespace nss;

namespace {

const ObjectLibrary& bundled()
{
    static const ObjectLibrary lib = readObjectLibrary(std::string(NSS_DEMOS) + "/../objects/objects.json");
    return lib;
}

Pose randomPose(Rng& rng, double reach)
{
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(-reach, reach);
    const Quat q(g(rng), g(rng), g(rng), g(rng));
    return {q.normalized().toRotationMatrix(), Vec3(u(rng), u(rng), u(rng))};
}

// The library with each body's geometries expressed in a new tracked frame B' = B * D.
ObjectLibrary retracked(const ObjectLibrary& lib, const std::map<std::string, Pose>& D)
{
    ObjectLibrary out = lib;
    for (auto& o : out.objects) {
        auto it = D.find(o.body);
        if (it == D.end()) continue;
        const Pose inv = it->second.inverse();
        for (auto& g : o.geometries) g.point = inv * g.point, g.direction = inv.R * g.direction;
    }
    return out;
}

// Largest distance of samples of `from` to `to` (bounded): metres and radians apart.
std::pair<double, double> worstGap(const NullspaceModel& from, const NullspaceModel& to, uint64_t seed)
{
    Rng rng(seed);
    double t = 0, r = 0;
    for (int i = 0; i < 500; ++i) {
        PoseResidual res = to.residual(from.sample(rng), true);
        t = std::max(t, res.translation), r = std::max(r, res.rotation);
    }
    return {t, r};
}

// fit -> constraints (through JSON) -> nullspace; the rebuilt set and the fitted one hold each other.
void expectWayBack(const NullspaceModel& fitted, const InferenceContext& ctx, const std::string& what)
{
    const InferredConstraints inferred = inferConstraints(fitted, ctx);
    std::vector<Constraint> back;
    std::string text;
    for (const auto& c : inferred.constraints) back.push_back(constraintFromJson(toJson(c))), text += describe(c) + " ";
    std::unique_ptr<NullspaceModel> rebuilt;
    try {
        rebuilt = nullspaceFromConstraints(back, ctx);
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": " << e.what() << " from " << text;
        return;
    }
    const auto [t1, r1] = worstGap(*rebuilt, fitted, 31);
    const auto [t2, r2] = worstGap(fitted, *rebuilt, 32);
    EXPECT_LT(t1, 1e-6) << what << ": the rebuilt set leaves the fitted one by " << t1 << " m, " << r1 << " rad; " << text;
    EXPECT_LT(r1, 1e-6) << what << ": the rebuilt set leaves the fitted one by " << t1 << " m, " << r1 << " rad; " << text;
    EXPECT_LT(t2, 1e-6) << what << ": the fitted set leaves the rebuilt one by " << t2 << " m, " << r2 << " rad; " << text;
    EXPECT_LT(r2, 1e-6) << what << ": the fitted set leaves the rebuilt one by " << t2 << " m, " << r2 << " rad; " << text;
}

} // namespace

TEST(WayBack, TheSixSkillsWithTrackedFramesTurnedAnyWayAgainstTheirObjects)
{
    struct Skill
    {
        const char *name, *fixed, *constrained;
        std::optional<Vec3> point;
    };
    const Skill skills[] = {{"grasp", "Cup", "Hand", {}},   {"place", "Table", "Bottle", {}},
                            {"move", "Table", "Cup", {}},   {"pull", "Table", "Hand", Vec3(0.03, 0, 0.08)},
                            {"mix", "Cup", "Spoon", Vec3(0, -0.13, 0)}, {"pour", "Cup", "Bottle", {}}};
    Rng rng(2026);
    for (const Skill& s : skills)
        for (int trial = 0; trial < 30; ++trial) {
            auto truth = skillTruth(s.name);
            const Pose DF = trial == 0 ? Pose{} : randomPose(rng, 0.1), DC = trial == 0 ? Pose{} : randomPose(rng, 0.1);
            // The demonstrated poses in the new frames: X' = DF^-1 X DC, or for a point on the body
            // (the same point, the body's new orientation) X' = DF^-1 X R_C.
            Pose offset;
            std::vector<Pose> poses;
            Rng sampler(uint64_t(trial) + 7);
            for (int i = 0; i < 600; ++i) {
                const Pose x = truth->sample(sampler);
                poses.push_back(DF.inverse() * x * (s.point ? Pose{DC.R, Vec3::Zero()} : DC));
            }
            if (s.point) offset = {Mat3::Identity(), DC.inverse() * *s.point};
            auto fitted = makeModel(truth->name());
            fitted->fit(poses, true);
            fitted->setBoundsFrom(poses);
            const ObjectLibrary lib = retracked(bundled(), {{s.fixed, DF}, {s.constrained, DC}});
            expectWayBack(*fitted, {s.fixed, s.constrained, {}, offset, &lib},
                          std::string(s.name) + " trial " + std::to_string(trial) + " (objects)");
            expectWayBack(*fitted, {s.fixed, s.constrained, {}, offset, nullptr},
                          std::string(s.name) + " trial " + std::to_string(trial) + " (derived)");
        }
}

TEST(WayBack, EveryRebuildableModelWithRandomObjectGeometriesOfEitherSense)
{
    const std::vector<std::string> rebuildable = {"point×fixed", "point×oneparallel", "line×fixed", "line×oneparallel",
                                                  "cylinder×fixed", "cylinder×oneparallel", "plane×fixed", "plane×oneparallel",
                                                  "circle×fixed", "circle×oneparallel", "r3×fixed", "r3×oneparallel",
                                                  "cylindrical", "revolute", "helical", "revolute-on-line", "revolute-on-circle"};
    Rng rng(13);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    for (const auto& name : rebuildable)
        for (int trial = 0; trial < 16; ++trial) {
            // A fit to a random cloud, seen from tracked frames turned and moved at random.
            const Pose DF = randomPose(rng, 0.1), DC = randomPose(rng, 0.1);
            std::vector<Pose> poses;
            for (int i = 0; i < 200; ++i) {
                const Pose x{expSO3(Vec3(0.5 * g(rng), 0.3 * g(rng), 0.4 * g(rng))), Vec3(0.1 * g(rng), 0.05 * g(rng), 0.08 * g(rng))};
                poses.push_back(DF.inverse() * x * DC);
            }
            auto fitted = makeModel(name);
            fitted->fit(poses, true);
            fitted->setBoundsFrom(poses);
            // Objects whose geometries are the fit's own (so inference binds to them), each of either sense,
            // with an "axis" at random and a stray point and line that match nothing.
            const InferenceContext bare{"Cup", "Hand", {}, {}, nullptr};
            ObjectLibrary lib;
            lib.file = "random-objects.json";
            lib.objects.resize(2);
            lib.objects[0].name = "cup", lib.objects[0].body = "Cup";
            lib.objects[1].name = "hand", lib.objects[1].body = "Hand";
            int k = 0;
            for (const auto& c : inferConstraints(*fitted, bare).constraints)
                for (const GeometryRef* r : {&c.constrained, &c.fixed}) {
                    if (!r->derived) continue;
                    Geometry geo = r->geometry;
                    geo.name = "g" + std::to_string(k++);
                    if (u(rng) < 0.5) geo.direction = -geo.direction;
                    lib.objects[r->body == "Cup" ? 0 : 1].geometries.push_back(geo);
                }
            for (auto& o : lib.objects) {
                Geometry axis{"axis", "line", Vec3(g(rng), g(rng), g(rng)) * 0.05, Vec3(g(rng), g(rng), g(rng)).normalized()};
                Geometry point{"stray point", "point", Vec3(g(rng), g(rng), g(rng)) * 0.3};
                o.geometries.push_back(axis);
                o.geometries.push_back(point);
            }
            expectWayBack(*fitted, {"Cup", "Hand", {}, {}, &lib}, name + " trial " + std::to_string(trial));
        }
}
