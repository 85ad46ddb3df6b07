// The tea-making task as one take: a hand moves objects around a table, skill after skill, with
// objects riding on the hand while held.
#include "nullspace_studio/synth/synth.h"

#include "synth/synth_motion.h"

#include <cmath>
#include <functional>
#include <map>

namespace nss {

using detail::interpolate;
using detail::minJerk;

namespace {

constexpr double kDeg = M_PI / 180;

Pose at(double x, double y, double z, const Mat3& R = Mat3::Identity()) { return {R, Vec3(x, y, z)}; }

// Moves bodies frame by frame; held objects ride on their holder.
class Stage
{
public:
    Stage(const SynthOptions& o, SynthSequence& out) : mO(o), mRng(o.seed), mOut(out) {}

    std::map<std::string, Pose> world;                            // current world pose per body
    std::map<std::string, std::pair<std::string, Pose>> held;     // body -> (holder, offset in holder)

    double gauss(double s) { return std::normal_distribution<double>(0, s)(mRng); }
    Pose jitter(const Pose& p, double m, double rad)
    {
        return {expSO3(Vec3(gauss(rad), gauss(rad), gauss(rad))) * p.R, p.t + Vec3(gauss(m), gauss(m), gauss(m))};
    }
    void grip(const std::string& body, const std::string& holder)
    {
        held[body] = {holder, world[holder].inverse() * world[body]};
    }
    void release(const std::string& body) { held.erase(body); }
    // Moves a body (and what it holds) along a path of world poses, tau in [0, 1].
    void path(const std::string& body, double seconds, const std::function<Pose(double)>& f)
    {
        int n = std::max(2, int(std::lround(seconds * mO.frameRate)));
        mDriver = body;
        for (int i = 1; i <= n; ++i) {
            world[body] = f(double(i) / n);
            frame();
        }
        mDriver.clear();
    }
    void moveTo(const std::string& body, const Pose& target, double seconds)
    {
        Pose from = world[body];
        path(body, seconds, [&](double tau) { return interpolate(from, target, minJerk(tau)); });
    }
    void hold(double seconds)
    {
        for (int i = 0, n = int(std::lround(seconds * mO.frameRate)); i < n; ++i) frame();
    }
    int64_t now() const { return mO.firstFrame + int64_t(mFrames.size()); }
    void step(const std::string& skill, const std::string& fixed, const std::string& constrained, int64_t first,
              std::optional<Vec3> point = std::nullopt)
    {
        mOut.steps.push_back({skill, fixed, constrained, point, first, now() - 1});
    }
    void finish(const std::vector<std::string>& order)
    {
        Recording& rec = mOut.recording;
        rec.frameRate = mO.frameRate;
        int k = 0;
        for (const auto& name : order) {
            BodyTrack b{name, "7E1" + std::to_string(1000 + k++) + "0A1B2C3D4E5F60718293A4B5C6D7E8", "Rigid Body", {}};
            // Occlusion gaps on the hand and the things it handles.
            std::vector<char> hidden(mFrames.size(), 0);
            if (name != "Table") {
                size_t lost = 0, target = size_t(mO.occlusionFraction * double(mFrames.size()));
                std::uniform_real_distribution<double> u(0, 1);
                while (lost < target) {
                    size_t len = 5 + size_t(25 * u(mRng)), from = size_t(u(mRng) * double(mFrames.size() - len));
                    for (size_t i = from; i < from + len; ++i) lost += !hidden[i], hidden[i] = 1;
                }
            }
            for (size_t i = 0; i < mFrames.size(); ++i) {
                if (hidden[i]) {
                    b.data.insert(b.data.end(), 7, std::nan(""));
                    continue;
                }
                Pose p = jitter(mFrames[i].at(name), mO.trackingNoiseM / std::sqrt(3.0), mO.trackingNoiseRad / std::sqrt(3.0));
                Quat q(p.R);
                double v[7] = {q.x(), q.y(), q.z(), q.w(), p.t.x(), p.t.y(), p.t.z()};
                b.data.insert(b.data.end(), v, v + 7);
            }
            rec.bodies.push_back(std::move(b));
        }
        for (size_t i = 0; i < mFrames.size(); ++i) {
            rec.frames.push_back(mO.firstFrame + int64_t(i));
            rec.times.push_back(double(rec.frames.back()) / mO.frameRate);
            rec.lines.push_back(long(i) + 8);
        }
    }

private:
    void frame()
    {
        // A held object that is being moved carries its holder (the bottle leads, the hand follows).
        auto driven = held.find(mDriver);
        if (driven != held.end()) world[driven->second.first] = world[mDriver] * driven->second.second.inverse();
        for (const auto& [body, h] : held)
            if (body != mDriver) world[body] = world[h.first] * h.second;
        mFrames.push_back(world);
    }
    std::string mDriver;
    SynthOptions mO;
    Rng mRng;
    SynthSequence& mOut;
    std::vector<std::map<std::string, Pose>> mFrames;
};

} // namespace

SynthSequence synthesizeTeaMaking(const SynthOptions& o)
{
    SynthSequence seq;
    seq.task = "tea";
    Stage s(o, seq);
    const Pose table = at(0, 0.74, 0);
    auto onTable = [&](double x, double y, double z, double spin = 0) {
        return table * at(x, y, z, rotAxis(Vec3::UnitY(), spin));
    };
    s.world["Table"] = table;
    s.world["Cup"] = onTable(0.05, 0.05, 0.45);         // too far: it gets pulled near first
    s.world["Tea"] = onTable(-0.25, 0.11, 0.15);
    s.world["Milk"] = onTable(-0.35, 0.11, -0.1);
    s.world["Spoon"] = onTable(0.25, 0.2, 0.0);          // upright in a holder, tip 13 cm below its origin
    s.world["Hand"] = onTable(0.0, 0.35, -0.1, 0);

    // Side grasps: the palm faces the object's axis (z of the hand towards it), as in the grasp skill.
    const Mat3 palmIn = (Mat3() << 0, 0, -1, 0, 1, 0, 1, 0, 0).finished();   // hand z = -x of the object
    auto sideGrasp = [&](double radius, double height, double around) {
        Mat3 Rz = rotAxis(Vec3::UnitY(), around);
        return Pose{Rz * palmIn, Rz * Vec3(radius, height, 0)};
    };
    const Pose approachOffset = at(0, 0.12, 0);   // come down onto a grasp from above

    auto graspObject = [&](const std::string& obj, const Pose& g) {
        Pose target = s.jitter(s.world[obj] * g, 0.002, 1.0 * kDeg);
        s.moveTo("Hand", Pose{target.R, target.t + approachOffset.t}, 0.9);
        s.moveTo("Hand", target, 0.5);
        int64_t first = s.now();  // the step is the hold at the grasp
        s.hold(0.8);
        s.step("grasp", obj, "Hand", first);
        s.grip(obj, "Hand");
    };

    // 1. pull the cup near: the hand holds the cup and draws it 22 cm along the table.
    graspObject("Cup", sideGrasp(0.065, 0.0, M_PI / 2));
    {
        Pose start = s.world["Hand"];
        int64_t first = s.now();
        s.path("Hand", 1.8, [&](double tau) { return Pose{start.R, start.t - Vec3(0, 0, 0.22 * minJerk(tau))}; });
        s.step("pull", "Table", "Hand", first);
        s.release("Cup");
        s.moveTo("Hand", Pose{start.R, s.world["Hand"].t + Vec3(0.05, 0.1, -0.05)}, 0.6);
    }

    // 2-4 and 5-7: grasp, pour into the cup (rotation about the bottle lip), place back on the table.
    auto pourAndPlace = [&](const std::string& bottle, double placeX, double placeZ) {
        graspObject(bottle, sideGrasp(0.055, 0.0, M_PI));
        const Pose cup = s.world["Cup"];
        const Vec3 lip(0.03, 0.14, 0);  // in the cup frame: the pivot over the rim
        auto poured = [&](double theta) {
            Mat3 R = rotAxis(Vec3::UnitZ(), theta);
            return cup * Pose{R, lip + R * Vec3(0, -0.16, 0)};
        };
        s.moveTo(bottle, poured(35 * kDeg), 1.2);
        s.hold(0.3);
        int64_t first = s.now();
        const double end = (100 + s.gauss(5)) * kDeg;
        s.path(bottle, 1.4, [&](double tau) { return poured((35 * kDeg) + (end - 35 * kDeg) * minJerk(tau)); });
        s.hold(0.6);
        s.path(bottle, 1.2, [&](double tau) { return poured(end - (end - 35 * kDeg) * minJerk(tau)); });
        s.step("pour", "Cup", bottle, first);
        Pose place = s.jitter(onTable(placeX, 0.11, placeZ, s.gauss(0.4)), 0.002, 0.5 * kDeg);
        s.moveTo(bottle, Pose{place.R, place.t + Vec3(0, 0.08, 0)}, 1.2);
        s.moveTo(bottle, place, 0.5);
        first = s.now();
        s.hold(0.8);
        s.step("place", "Table", bottle, first);
        s.release(bottle);
        s.moveTo("Hand", Pose{s.world["Hand"].R, s.world["Hand"].t + Vec3(0, 0.12, -0.08)}, 0.6);
    };
    pourAndPlace("Tea", -0.3, 0.25);
    pourAndPlace("Milk", -0.4, -0.05);

    // 8. mix: take the spoon from its holder, two laps of its tip around the inside of the cup.
    {
        Pose handle{s.world["Spoon"].R * palmIn, s.world["Spoon"].t + Vec3(0.03, 0.04, 0)};
        s.moveTo("Hand", handle, 1.0);
        s.hold(0.3);
        s.grip("Spoon", "Hand");
        const Pose cup = s.world["Cup"];
        const Vec3 tip(0, -0.13, 0);
        auto stir = [&](double phi, double spin) {
            Vec3 onCircle = Vec3(0.025 * std::cos(phi), -0.02, 0.025 * std::sin(phi));
            Mat3 R = rotAxis(Vec3::UnitY(), spin);
            return cup * Pose{R, onCircle - R * tip};
        };
        s.moveTo("Spoon", stir(0, 0) * at(0, 0.1, 0), 1.2);
        s.moveTo("Spoon", stir(0, 0), 0.5);
        int64_t first = s.now();
        s.path("Spoon", 3.0, [&](double tau) { return stir(4 * M_PI * tau, 20 * kDeg * std::sin(2 * M_PI * 1.5 * tau)); });
        s.step("mix", "Cup", "Spoon", first, tip);
        s.moveTo("Spoon", s.world["Spoon"] * at(0, 0.15, 0), 0.6);
        s.moveTo("Spoon", onTable(0.25, 0.2, 0.0), 1.0);
        s.release("Spoon");
        s.moveTo("Hand", Pose{s.world["Hand"].R, s.world["Hand"].t + Vec3(0, 0.1, -0.1)}, 0.6);
    }

    // 9. move the cup upright to the person, turning it a little on the way.
    graspObject("Cup", sideGrasp(0.065, 0.0, M_PI / 2));
    {
        Pose from = s.world["Cup"];
        Pose to = onTable(0.35, 0.05, -0.3, 25 * kDeg);
        int64_t first = s.now();
        s.path("Cup", 2.4, [&](double tau) {
            double m = minJerk(tau);
            Pose p = interpolate(from, to, m);
            p.t.y() += 0.12 * std::sin(M_PI * m);  // lifted on the way: the cup stays upright
            return p;
        });
        s.step("move", "Table", "Cup", first);
        s.release("Cup");
        s.moveTo("Hand", Pose{s.world["Hand"].R, s.world["Hand"].t + Vec3(0, 0.12, 0.1)}, 0.7);
    }
    s.finish({"Table", "Cup", "Tea", "Milk", "Spoon", "Hand"});
    return seq;
}

} // namespace nss
