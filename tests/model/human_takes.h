#pragma once
// A second generator of demonstrations, independent of synth/ (which varies a relative pose): a person
// at a table, in world coordinates. The hand (or the object in it) reaches by minimum-jerk motions,
// sometimes pausing halfway; holds drift slowly and tremble; after a demonstration it is put down to
// rest somewhere on the table, at a different place and turn each time; demonstrations differ in length.
// Only the skills' definitions are shared with synth/ (their true sets, bodies and points), not how
// anything moves, so the two cannot share a blind spot. Test code: the study in
// test_detection_variations.cpp and the cases in test_segments.cpp.
#include "nullspace_studio/io/recording.h"
#include "nullspace_studio/synth/synth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace nss::human {

struct Habits
{
    uint64_t seed = 1;
    int demonstrations = 10;
    double frameRate = 120;
    int64_t firstFrame = 1;
    double restProbability = 1;                   // a rest after a demonstration (and before the first)
    double restNearM = 0.15, restFarM = 0.6;      // how far from the fixed object the hand is put down
    double restMinS = 0.3, restMaxS = 0.5;        // how long it rests
    double pauseProbability = 0;                  // a reach pauses halfway (0.2-0.5 s, in the air)
    double driftMps = 0;                          // during holds and rests, the hand creeps (m/s)
    double holdMinS = 0.4, holdMaxS = 1.2;        // discrete skills: how long each demonstration is held
    double noiseM = 0.0003, noiseRad = 0.15 * M_PI / 180;  // tracking noise per body and frame
    double tremorM = 0.0002;                      // a 9 Hz tremor of the hand
    double carryS = 0;                            // > 0: each demonstration's hold is the pair carried together
                                                  // this long (lifted, moved 0.3-0.6 m, set down there; not a table)
};

struct Take
{
    Recording recording;
    std::string fixedBody, constrainedBody;
    std::optional<Vec3> point;                          // the constrained frame in its body (fit with it)
    std::string model;                                  // the true model's name
    std::vector<std::pair<int64_t, int64_t>> segments;  // Frame ranges of the demonstrations
    int rests = 0, pauses = 0;
};

// Two hands on one box: the same demonstrations for each hand (fit Box with LeftHand, Box with RightHand).
struct BoxTake
{
    Recording recording;
    std::vector<std::pair<int64_t, int64_t>> segments;  // Frame ranges of the carries, both hands
};

namespace detail {

inline double minimumJerk(double t) { return t * t * t * (10 - 15 * t + 6 * t * t); }

inline Pose between(const Pose& a, const Pose& b, double s)
{
    return {a.R * expSO3(s * logSO3(a.R.transpose() * b.R)), a.t + s * (b.t - a.t)};
}

// What both performers draw from: their habits and their own random numbers, and a body's pose written
// with tracking noise.
class Performer
{
protected:
    Performer(const Habits& h, uint64_t seed) : mH(h), mRng(seed) {}
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(mRng); }
    double gauss(double s) { return std::normal_distribution<double>(0, s)(mRng); }
    Vec3 gaussVec(double s) { return Vec3(gauss(s), gauss(s), gauss(s)); }
    Vec3 unitVec() { return gaussVec(1).normalized(); }
    int frames(double s) const { return std::max(2, int(std::lround(s * mH.frameRate))); }
    void writeNoisy(BodyTrack& b, const Pose& p)
    {
        const Quat q(Mat3(expSO3(gaussVec(mH.noiseRad / std::sqrt(3.0))) * p.R));
        const Vec3 t = p.t + gaussVec(mH.noiseM / std::sqrt(3.0));
        b.data.insert(b.data.end(), {q.x(), q.y(), q.z(), q.w(), t.x(), t.y(), t.z()});
    }

    Habits mH;
    Rng mRng;
};

class Person : public Performer
{
public:
    Person(const std::string& skill, const Habits& h) : Performer(h, h.seed * 2654435761ULL + 17)
    {
        // What the skill is (bodies, the constrained point, the true set) from synth/'s definitions;
        // where things stand is this generator's own.
        SynthOptions one;
        one.demonstrations = 1;
        SynthTake def = synthesizeSkill(skill, one);
        mTake.fixedBody = def.fixedBody;
        mTake.constrainedBody = def.constrainedBody;
        mTake.point = def.constrainedPoint;
        mTake.model = def.truth->name();
        mTruth = std::move(def.truth);
        mSkill = skill;
        // The table's top at y = 0.74 (Y up); a cup stands on it 4 cm below its frame's origin.
        mFixed = mTake.fixedBody == "Table" ? Pose{Mat3::Identity(), Vec3(0, 0.74, 0)}
                                            : Pose{rotAxis(Vec3::UnitY(), uniform(-0.5, 0.5)), Vec3(uniform(0.2, 0.4), 0.78, uniform(-0.2, 0.0))};
    }

    Take perform()
    {
        mHand = rest();
        if (uniform(0, 1) < mH.restProbability) stay(mHand, uniform(mH.restMinS, mH.restMaxS)), ++mTake.rests;
        for (int k = 0; k < mH.demonstrations; ++k) {
            demonstrate();
            if (uniform(0, 1) < mH.restProbability) {
                const Pose r = rest();
                reach(r, uniform(0.6, 1.0));
                stay(r, uniform(mH.restMinS, mH.restMaxS));
                ++mTake.rests;
            }
        }
        reach(rest(), 0.8);
        record();
        return std::move(mTake);
    }

private:

    // The constrained body's world pose for a pose of the constrained frame relative to the fixed body.
    Pose bodyInWorld(const Pose& rel) const { return mFixed * (mTake.point ? rel * Pose{Mat3::Identity(), -*mTake.point} : rel); }

    // Somewhere on the table, 0.15-0.6 m from the fixed object, turned any way about the vertical and
    // tilted 10-50 degrees (a hand laid down on its side, a bottle leant in the hand).
    Pose rest()
    {
        const double angle = uniform(-M_PI, M_PI), away = uniform(mH.restNearM, mH.restFarM);
        const Vec3 at = mFixed.t + Vec3(std::cos(angle) * away, 0, std::sin(angle) * away);
        const Vec3 tiltAxis = Vec3(std::cos(angle + 1.3), 0, std::sin(angle + 1.3));
        const Mat3 R = rotAxis(tiltAxis, uniform(10, 50) * M_PI / 180) * rotAxis(Vec3::UnitY(), uniform(-M_PI, M_PI));
        return {R, Vec3(at.x(), 0.74 + uniform(0.02, 0.07), at.z())};
    }

    void push(const Pose& p) { mPath.push_back(p), mFixedPath.push_back(mFixed); }
    // Still for `seconds`, but for the drift and the tremor.
    void stay(const Pose& p, double seconds)
    {
        const Vec3 creep = unitVec() * mH.driftMps / mH.frameRate;
        Pose q = p;
        for (int i = 0, n = frames(seconds); i < n; ++i) {
            q.t += creep;
            push(q);
        }
        mHand = q;
    }
    // A minimum-jerk reach, pausing halfway now and then.
    void reach(const Pose& to, double seconds)
    {
        const Pose from = mHand;
        const bool pause = uniform(0, 1) < mH.pauseProbability;
        const int n = frames(seconds);
        for (int i = 1; i <= n; ++i) {
            push(between(from, to, minimumJerk(double(i) / n)));
            if (pause && i == n / 2) {
                stay(mPath.back(), uniform(0.2, 0.5));
                ++mTake.pauses;
            }
        }
        mHand = to;
    }

    // The hand holds the object and carries it: still a moment, lifted and moved along the table for
    // carryS, set down, still again; the relative pose stays (but for tremor and noise).
    void carry(const Pose& grip)
    {
        const Pose rel = mFixed.inverse() * grip;
        const Pose from = mFixed;
        const double angle = uniform(-M_PI, M_PI);
        Pose to = from;
        to.t += Vec3(std::cos(angle), 0, std::sin(angle)) * uniform(0.3, 0.6);
        to.R = rotAxis(Vec3::UnitY(), uniform(-0.6, 0.6)) * from.R;
        stay(grip, 0.3);
        for (int i = 1, n = frames(mH.carryS); i <= n; ++i) {
            const double u = double(i) / n;
            mFixed = between(from, to, minimumJerk(u));
            mFixed.t.y() += 0.12 * std::sin(M_PI * u);  // lifted on the way
            push(mFixed * rel);
        }
        mFixed = to;
        stay(mFixed * rel, 0.3);
    }

    void demonstrate()
    {
        const NullspaceModel& truth = *mTruth;
        std::vector<double> xi(size_t(truth.dof()));
        for (int j = 0; j < truth.dof(); ++j) xi[size_t(j)] = uniform(truth.coordinates()[size_t(j)].lo, truth.coordinates()[size_t(j)].hi);
        // Each demonstration a little off the ideal, as people do it.
        const Pose scatter{expSO3(gaussVec(0.6 * M_PI / 180)), gaussVec(0.0008)};
        auto at = [&](const std::vector<double>& c) {
            const Pose x = truth.fromCoordinates(c.data());
            return bodyInWorld({x.R * scatter.R, x.t + scatter.t});
        };
        std::vector<Pose> path;
        if (mSkill == "pull") {  // a stroke of some length, its grip turning a little
            const auto& s = truth.coordinates()[0];
            const auto& sp = truth.coordinates()[1];
            const double a = uniform(s.lo, 0.5 * (s.lo + s.hi)), b = uniform(0.5 * (s.lo + s.hi), s.hi), spin = xi[1];
            const bool forward = uniform(0, 1) < 0.5;
            for (int i = 0, n = frames(uniform(1.0, 2.5)); i < n; ++i) {
                const double u = minimumJerk(double(i) / (n - 1));
                const double turn = std::clamp(spin + 0.15 * (sp.hi - sp.lo) * std::sin(3 * u), sp.lo, sp.hi);
                path.push_back(at({forward ? a + (b - a) * u : b - (b - a) * u, turn}));
            }
        } else if (mSkill == "mix") {  // one to three laps, the spoon turning as it goes
            const double laps = uniform(1, 3), phi0 = uniform(-M_PI, M_PI);
            const auto& sp = truth.coordinates()[1];
            for (int i = 0, n = frames(1.2 * laps); i < n; ++i) {
                const double u = double(i) / (n - 1);
                path.push_back(at({wrapAngle(phi0 + 2 * M_PI * laps * u), sp.lo + (sp.hi - sp.lo) * 0.5 * (1 + std::sin(5 * u))}));
            }
        } else if (mSkill == "pour") {  // tilt to some angle, back
            const auto& th = truth.coordinates()[0];
            const double top = uniform(th.lo + 0.5 * (th.hi - th.lo), th.hi);
            const int n = frames(uniform(0.8, 1.6));
            for (int i = 0; i < n; ++i) path.push_back(at({th.lo + (top - th.lo) * minimumJerk(double(i) / (n - 1))}));
            for (int i = n - 1; i >= 0; --i) path.push_back(path[size_t(i)]);
        }
        const Pose start = path.empty() ? at(xi) : path.front();
        // Come from 10-20 cm off, along some direction away from the table.
        Vec3 off = unitVec();
        off.y() = std::abs(off.y()) + 0.3;
        const Pose approach{expSO3(unitVec() * uniform(15, 35) * M_PI / 180) * start.R, start.t + off.normalized() * uniform(0.1, 0.2)};
        reach(approach, uniform(0.5, 0.9));
        reach(start, uniform(0.4, 0.7));
        const int64_t first = mH.firstFrame + int64_t(mPath.size());
        if (path.empty() && mH.carryS > 0 && mTake.fixedBody != "Table") {  // nobody carries the table
            carry(start);
        } else if (path.empty()) {
            stay(start, uniform(mH.holdMinS, mH.holdMaxS));
        } else {
            for (const Pose& p : path) push(p);
            mHand = path.back();
        }
        mTake.segments.push_back({first, mH.firstFrame + int64_t(mPath.size()) - 1});
        Vec3 back = unitVec();
        back.y() = std::abs(back.y()) + 0.3;
        reach({mHand.R, mHand.t + back.normalized() * uniform(0.1, 0.2)}, uniform(0.4, 0.7));
    }

    void record()
    {
        Recording& rec = mTake.recording;
        rec.frameRate = mH.frameRate;
        BodyTrack fixed{mTake.fixedBody, "1", "Rigid Body", {}}, hand{mTake.constrainedBody, "2", "Rigid Body", {}};
        auto write = [&](BodyTrack& b, const Pose& p) { writeNoisy(b, p); };
        // The hand drops out now and then (a marker hidden by the other hand): 1-2% of frames.
        std::vector<char> lost(mPath.size(), 0);
        for (size_t i = 0; i < mPath.size(); i += size_t(uniform(80, 400)))
            for (size_t k = i, n = size_t(uniform(2, 10)); k < std::min(mPath.size(), i + n); ++k) lost[k] = 1;
        const double phase = uniform(0, 2 * M_PI);
        for (size_t i = 0; i < mPath.size(); ++i) {
            rec.frames.push_back(mH.firstFrame + int64_t(i));
            rec.times.push_back(double(rec.frames.back()) / mH.frameRate);
            rec.lines.push_back(long(i) + 8);
            write(fixed, mFixedPath[i]);
            if (lost[i]) {
                hand.data.insert(hand.data.end(), 7, std::nan(""));
                continue;
            }
            Pose p = mPath[i];
            p.t += Vec3(1, 0.6, -0.8).normalized() * mH.tremorM * std::sin(phase + 2 * M_PI * 9 * double(i) / mH.frameRate);
            write(hand, p);
        }
        rec.bodies = {std::move(fixed), std::move(hand)};
    }

    std::string mSkill;
    std::unique_ptr<NullspaceModel> mTruth;
    Take mTake;
    Pose mFixed, mHand;
    std::vector<Pose> mPath;       // the constrained body in the world, per frame
    std::vector<Pose> mFixedPath;  // the fixed body in the world, per frame (it moves when carried)
};

// Two hands carry a box: each time both grip its side handles (anywhere along them, the palm facing
// in), lift it, carry it carryS across the table, set it down, let go and rest somewhere on the table.
// Per hand the true set is prismatic (along its handle); both hands hold during the same frames.
class BoxCarrier : public Performer
{
public:
    explicit BoxCarrier(const Habits& h) : Performer(h, h.seed * 40503ULL + 3) {}

    BoxTake perform()
    {
        mBox = {rotAxis(Vec3::UnitY(), uniform(-0.5, 0.5)), Vec3(0.3, 0.84, -0.1)};
        mHands = {rest(-1), rest(1)};
        stay(uniform(mH.restMinS, mH.restMaxS));
        for (int k = 0; k < mH.demonstrations; ++k) {
            // The grips, in the box: on the handle at x = -+0.2, anywhere along z, the palm facing in.
            std::array<Pose, 2> grip;
            for (int side = 0; side < 2; ++side)
                grip[size_t(side)] = {gripTurn(side), Vec3(side ? 0.2 : -0.2, 0.05, uniform(-0.12, 0.12))};
            std::array<Pose, 2> above = {mBox * grip[0], mBox * grip[1]};
            for (auto& p : above) p.t.y() += uniform(0.1, 0.18);
            reach(above, uniform(0.5, 0.9));
            reach({mBox * grip[0], mBox * grip[1]}, uniform(0.4, 0.7));
            const int64_t first = mH.firstFrame + int64_t(mPath.size());
            stay(0.3);
            const Pose from = mBox;
            Pose to = from;
            const double angle = uniform(-M_PI, M_PI);
            to.t += Vec3(std::cos(angle), 0, std::sin(angle)) * uniform(0.3, 0.6);
            to.R = rotAxis(Vec3::UnitY(), uniform(-0.6, 0.6)) * from.R;
            for (int i = 1, n = frames(mH.carryS); i <= n; ++i) {
                const double u = double(i) / n;
                mBox = between(from, to, minimumJerk(u));
                mBox.t.y() += 0.15 * std::sin(M_PI * u);
                mHands = {mBox * grip[0], mBox * grip[1]};
                push();
            }
            mBox = to;
            stay(0.3);
            mTake.segments.push_back({first, mH.firstFrame + int64_t(mPath.size()) - 1});
            std::array<Pose, 2> off = mHands;
            for (auto& p : off) p.t.y() += uniform(0.1, 0.2);
            reach(off, uniform(0.4, 0.7));
            reach({rest(-1), rest(1)}, uniform(0.6, 1.0));
            stay(uniform(mH.restMinS, mH.restMaxS));
        }
        record();
        return std::move(mTake);
    }

private:
    // The palm faces the box: the hand's x axis points in (towards +x for the left hand).
    static Mat3 gripTurn(int side) { return side ? rotAxis(Vec3::UnitY(), M_PI) * rotAxis(Vec3::UnitX(), 0.3) : rotAxis(Vec3::UnitX(), -0.3); }
    // A hand put down on its own side of the table, anywhere, turned any way.
    Pose rest(int side)
    {
        const Vec3 at = mBox.t + Vec3(side * uniform(0.25, 0.6), 0, uniform(-0.4, 0.4));
        const Mat3 R = rotAxis(Vec3::UnitZ(), uniform(-0.8, 0.8)) * rotAxis(Vec3::UnitY(), uniform(-M_PI, M_PI));
        return {R, Vec3(at.x(), 0.74 + uniform(0.02, 0.06), at.z())};
    }
    void push() { mPath.push_back(mHands), mBoxPath.push_back(mBox); }
    void stay(double seconds)
    {
        for (int i = 0, n = frames(seconds); i < n; ++i) push();
    }
    void reach(const std::array<Pose, 2>& to, double seconds)
    {
        const std::array<Pose, 2> from = mHands;
        for (int i = 1, n = frames(seconds); i <= n; ++i) {
            const double u = minimumJerk(double(i) / n);
            mHands = {between(from[0], to[0], u), between(from[1], to[1], u)};
            push();
        }
    }
    void record()
    {
        Recording& rec = mTake.recording;
        rec.frameRate = mH.frameRate;
        BodyTrack box{"Box", "1", "Rigid Body", {}}, left{"LeftHand", "2", "Rigid Body", {}}, right{"RightHand", "3", "Rigid Body", {}};
        auto write = [&](BodyTrack& b, const Pose& p) { writeNoisy(b, p); };
        for (size_t i = 0; i < mPath.size(); ++i) {
            rec.frames.push_back(mH.firstFrame + int64_t(i));
            rec.times.push_back(double(rec.frames.back()) / mH.frameRate);
            rec.lines.push_back(long(i) + 8);
            write(box, mBoxPath[i]);
            write(left, mPath[i][0]);
            write(right, mPath[i][1]);
        }
        rec.bodies = {std::move(box), std::move(left), std::move(right)};
    }

    BoxTake mTake;
    Pose mBox;
    std::array<Pose, 2> mHands;
    std::vector<std::array<Pose, 2>> mPath;  // both hands in the world, per frame
    std::vector<Pose> mBoxPath;
};

} // namespace detail

// One take of `skill` (grasp, place, move, pull, mix, pour) as this person does it.
inline Take perform(const std::string& skill, const Habits& habits) { return detail::Person(skill, habits).perform(); }

// A box carried with both hands (bodies Box, LeftHand, RightHand), habits.demonstrations times.
inline BoxTake carryBox(const Habits& habits) { return detail::BoxCarrier(habits).perform(); }

} // namespace nss::human
