// Human-like demonstrations: approach, perform within the true nullspace (dwell or continuous), retreat.
#include "nullspace_studio/synth/synth.h"

#include "synth/synth_motion.h"

#include <cmath>
#include <stdexcept>

namespace nss {

using detail::interpolate;
using detail::minJerk;

namespace {

constexpr double kDeg = M_PI / 180;

struct SkillSpec
{
    std::string fixed, constrained;
    Json truth;                           // model JSON (parameters + coordinate bounds)
    bool continuous = false;
    std::optional<Vec3> point;            // constrained point in the constrained body frame
    Pose fixedWorld;                      // where the fixed body sits
};

Json coord(const char* name, bool angle, double lo, double hi)
{
    return {{"name", name}, {"unit", angle ? "rad" : "m"}, {"min", lo}, {"max", hi}};
}


Mat3 columns(const Vec3& x, const Vec3& y, const Vec3& z)
{
    Mat3 R;
    R << x, y, z;
    return R;
}

SkillSpec spec(const std::string& skill)
{
    SkillSpec s;
    const Json up = vectorJson(Vec3::UnitY());
    if (skill == "grasp") {
        s = {"Cup", "Hand", {}, false, std::nullopt, {Mat3::Identity(), Vec3(0.35, 0.78, -0.1)}};
        Mat3 R0 = columns(Vec3::UnitZ(), Vec3::UnitY(), -Vec3::UnitX());  // palm faces the cup axis
        s.truth = {{"model", "cylindrical"},
                   {"parameters", {{"point", vectorJson(Vec3::Zero())}, {"axis", up}, {"reference_rotation", quaternionJson(R0)},
                                   {"reference_position", vectorJson(Vec3(0.065, 0, 0))}}},
                   {"coordinates", {coord("theta", true, -100 * kDeg, 100 * kDeg), coord("h", false, -0.03, 0.03)}}};
    } else if (skill == "place") {
        s = {"Table", "Bottle", {}, false, std::nullopt, {Mat3::Identity(), Vec3(0, 0.74, 0)}};
        s.truth = {{"model", "plane×oneparallel"},
                   {"parameters",
                    {{"translation", {{"point", vectorJson(Vec3(0, 0.11, 0))}, {"normal", up}, {"u_axis", vectorJson(Vec3::UnitX())}}},
                     {"rotation", {{"fixed_vector", up}, {"constrained_vector", up}, {"reference", quaternionJson(Mat3::Identity())}}}}},
                   {"coordinates", {coord("u", false, -0.35, 0.35), coord("v", false, -0.25, 0.25),
                                    coord("spin", true, -90 * kDeg, 90 * kDeg)}}};
    } else if (skill == "move") {
        s = {"Table", "Cup", {}, false, std::nullopt, {Mat3::Identity(), Vec3(0, 0.74, 0)}};
        s.truth = {{"model", "r3×oneparallel"},
                   {"parameters",
                    {{"translation", Json::object()},
                     {"rotation", {{"fixed_vector", up}, {"constrained_vector", up}, {"reference", quaternionJson(Mat3::Identity())}}}}},
                   {"coordinates", {coord("x", false, -0.3, 0.3), coord("y", false, 0.15, 0.45), coord("z", false, -0.2, 0.2),
                                    coord("spin", true, -60 * kDeg, 60 * kDeg)}}};
    } else if (skill == "pull") {
        // The hand's marker cluster sits on the back of the hand, off the gripper centre.
        s = {"Table", "Hand", {}, true, Vec3(0.03, 0, 0.08), {Mat3::Identity(), Vec3(0, 0.74, 0)}};
        Mat3 down = columns(Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY());  // gripper z points at the table
        s.truth = {{"model", "line×oneparallel"},
                   {"parameters",
                    {{"translation", {{"point", vectorJson(Vec3(0, 0.05, 0.1))}, {"direction", vectorJson(Vec3::UnitX())}}},
                     {"rotation", {{"fixed_vector", vectorJson(Vec3(-Vec3::UnitY()))}, {"constrained_vector", vectorJson(Vec3::UnitZ())},
                                   {"reference", quaternionJson(down)}}}}},
                   {"coordinates", {coord("s", false, -0.15, 0.15), coord("spin", true, -25 * kDeg, 25 * kDeg)}}};
    } else if (skill == "mix") {
        s = {"Cup", "Spoon", {}, true, Vec3(0, -0.13, 0), {Mat3::Identity(), Vec3(0.35, 0.78, -0.1)}};
        s.truth = {{"model", "circle×oneparallel"},
                   {"parameters",
                    {{"translation", {{"center", vectorJson(Vec3(0, -0.02, 0))}, {"normal", up}, {"radius", 0.025},
                                      {"phi_zero", vectorJson(Vec3::UnitX())}}},
                     {"rotation", {{"fixed_vector", up}, {"constrained_vector", up}, {"reference", quaternionJson(Mat3::Identity())}}}}},
                   {"coordinates", {coord("phi", true, -M_PI, M_PI), coord("spin", true, -30 * kDeg, 30 * kDeg)}}};
    } else if (skill == "pour") {
        s = {"Cup", "Bottle", {}, true, std::nullopt, {Mat3::Identity(), Vec3(0.35, 0.78, -0.1)}};
        Vec3 lip(0.03, 0.14, 0);
        s.truth = {{"model", "revolute"},
                   {"parameters", {{"point", vectorJson(lip)}, {"axis", vectorJson(Vec3::UnitZ())},
                                   {"reference_rotation", quaternionJson(Mat3::Identity())},
                                   {"reference_position", vectorJson(Vec3(lip - Vec3(0, 0.16, 0)))}}},
                   {"coordinates", {coord("theta", true, 40 * kDeg, 130 * kDeg)}}};
    } else {
        throw std::invalid_argument("unknown skill '" + skill + "' (expected grasp, place, move, pull, mix or pour)");
    }
    return s;
}

class Generator
{
public:
    Generator(const std::string& skill, const SynthOptions& o) : mO(o), mRng(o.seed), mSpec(spec(skill))
    {
        mTake.skill = skill;
        mTake.fixedBody = mSpec.fixed;
        mTake.constrainedBody = mSpec.constrained;
        mTake.constrainedPoint = mSpec.point;
        mTake.truth = modelFromJson(mSpec.truth);
    }

    SynthTake run()
    {
        const auto& truth = *mTake.truth;
        const int K = mO.demonstrations > 0 ? mO.demonstrations : 8 + 3 * truth.dof();
        // Stratified coordinates: every coordinate's extremes are demonstrated, and the first demonstrations
        // go to the corners of the leading coordinates (a careful demonstrator shows the extent of the skill).
        std::vector<std::vector<double>> strata(truth.dof());
        for (int j = 0; j < truth.dof(); ++j) {
            for (int k = 0; k < K; ++k) strata[j].push_back(K == 1 ? 0.5 : double(k) / (K - 1));
            std::shuffle(strata[j].begin(), strata[j].end(), mRng);
        }
        int m = 0;
        while (m < truth.dof() && (2 << m) <= K / 2) ++m;
        for (int k = 0; k < (1 << m); ++k)
            for (int j = 0; j < m; ++j) strata[j][k] = (k >> j) & 1 ? 1.0 : 0.0;
        const Pose zero = mTake.truth->fromCoordinates(std::vector<double>(8, 0.0).data());
        push(away(zero));
        // A rest far from the fixed object, the same every time (a hand laid on the table).
        mRest = {expSO3(Vec3(0.3, 1, -0.2).normalized() * 50 * kDeg) * zero.R, zero.t + Vec3(0.32, 0.12, 0.28)};
        for (int k = 0; k < K; ++k) {
            if (mO.restS > 0) rest();
            std::vector<double> xi(truth.dof());
            for (int j = 0; j < truth.dof(); ++j) {
                const auto& c = truth.coordinates()[j];
                xi[j] = c.lo + strata[j][k] * (c.hi - c.lo);
            }
            demonstrate(xi, k);
        }
        if (mO.restS > 0) rest();
        buildRecording();
        return std::move(mTake);
    }

private:
    double gauss(double s) { return std::normal_distribution<double>(0, s)(mRng); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(mRng); }
    Vec3 gaussVec(double s) { return Vec3(gauss(s), gauss(s), gauss(s)); }
    int frames(double seconds) const { return std::max(1, int(std::lround(seconds * mO.frameRate))); }

    // The relative pose of the constrained *body* for a pose of the constrained frame.
    Pose bodyFromFrame(const Pose& x) const
    {
        return mSpec.point ? x * Pose{Mat3::Identity(), -*mSpec.point} : x;
    }
    Pose away(const Pose& x)
    {
        Vec3 dir = Vec3(uniform(-1, 1), uniform(0.3, 1), uniform(-1, 1)).normalized();
        Vec3 axis = gaussVec(1).normalized();
        return {expSO3(axis * uniform(25, 45) * kDeg) * x.R, x.t + dir * uniform(0.18, 0.3)};
    }
    void push(const Pose& rel, const Pose& fixedWorld) { mRel.push_back(rel), mFixedWorld.push_back(fixedWorld); }
    void push(const Pose& rel) { push(rel, mSpec.fixedWorld); }
    // To the rest pose, a little differently each time, and still there for restS.
    void rest()
    {
        Pose at{expSO3(gaussVec(1 * kDeg / std::sqrt(3.0))) * mRest.R, mRest.t + gaussVec(0.002 / std::sqrt(3.0))};
        const Pose from = mRel.back();  // a copy: transit grows mRel
        transit(from, at, 0.7, false);
        for (int i = 0; i < frames(mO.restS); ++i) push(at);
    }
    // A hold of `rel` for n frames; carried: lifted 8 cm with a slight tilt and set down again, both bodies
    // moving while their relative pose stays.
    void hold(const Pose& rel, int n)
    {
        for (int i = 0; i < n; ++i) {
            Pose world = mSpec.fixedWorld;
            if (mO.carry) {
                double tau = double(i) / std::max(1, n - 1), lift = 0;
                if (tau > 0.2 && tau < 0.8) lift = std::sin(M_PI * (tau - 0.2) / 0.6);
                world = Pose{expSO3(Vec3(0.2, 0, 1).normalized() * 8 * kDeg * lift) * world.R, world.t + Vec3(0, 0.08, 0.03) * lift};
            }
            push(rel, world);
        }
    }
    void transit(const Pose& from, const Pose& to, double seconds, bool approach)
    {
        int n = frames(seconds);
        int64_t start = mO.firstFrame + int64_t(mRel.size());
        for (int i = 1; i <= n; ++i) push(interpolate(from, to, minJerk(double(i) / n)));
        if (approach) mTake.approaches.push_back({start, start + n - 1});
    }

    void demonstrate(const std::vector<double>& xi, int k)
    {
        const auto& truth = *mTake.truth;
        // Per-demonstration scatter: the person repeats the skill a little differently each time.
        Pose scatter{expSO3(gaussVec(mO.demoScatterRad / std::sqrt(3.0))), gaussVec(mO.demoScatterM / std::sqrt(3.0))};
        auto at = [&](std::vector<double> c) {
            Pose x = truth.fromCoordinates(c.data());
            return bodyFromFrame(Pose{x.R * scatter.R, x.t + scatter.t});
        };
        std::vector<Pose> skillPath;
        int holdFrames = 0;
        if (!mSpec.continuous) {
            holdFrames = frames(uniform(mO.holdMinS, mO.holdMaxS));
            skillPath.push_back(at(xi));
        } else if (mTake.skill == "pull") {
            // Along the line from one end to the other, the grip turning slowly within its range.
            const auto& s = truth.coordinates()[0];
            const auto& sp = truth.coordinates()[1];
            bool forward = k % 2 == 0;
            int n = frames(2.0);
            double phase = uniform(0, 2 * M_PI);
            for (int i = 0; i < n; ++i) {
                double tau = double(i) / (n - 1);
                double sv = forward ? s.lo + (s.hi - s.lo) * minJerk(tau) : s.hi - (s.hi - s.lo) * minJerk(tau);
                double spin = 0.5 * (sp.lo + sp.hi) + 0.5 * (sp.hi - sp.lo) * std::sin(phase + 2 * M_PI * tau * 1.3);
                if (mO.spinPerDemonstration) spin = xi[1];
                skillPath.push_back(at({sv, spin}));
            }
        } else if (mTake.skill == "mix") {
            // Two laps around the cup, the spoon wobbling about its own axis.
            const auto& sp = truth.coordinates()[1];
            int n = frames(3.0);
            double phi0 = uniform(-M_PI, M_PI), phase = uniform(0, 2 * M_PI);
            for (int i = 0; i < n; ++i) {
                double tau = double(i) / (n - 1);
                double spin = 0.5 * (sp.lo + sp.hi) + 0.5 * (sp.hi - sp.lo) * std::sin(phase + 2 * M_PI * tau * 1.7);
                if (mO.spinPerDemonstration) spin = xi[1];
                skillPath.push_back(at({wrapAngle(phi0 + 4 * M_PI * tau), spin}));
            }
        } else {  // pour: tilt from the start angle to the end angle, hold, tilt back
            const auto& th = truth.coordinates()[0];
            int n = frames(1.5), hold = frames(0.5);
            for (int i = 0; i < n; ++i) skillPath.push_back(at({th.lo + (th.hi - th.lo) * minJerk(double(i) / (n - 1))}));
            for (int i = 0; i < hold; ++i) skillPath.push_back(skillPath.back());
            for (int i = n - 1; i >= 0; --i) skillPath.push_back(skillPath[size_t(i)]);
        }
        Pose from = mRel.back();
        Pose start = skillPath.front(), end = skillPath.back();
        Pose approachFrom = away(start);
        transit(from, approachFrom, 0.5, false);
        transit(approachFrom, start, 0.6, true);
        int64_t s0 = mO.firstFrame + int64_t(mRel.size());
        if (holdFrames > 0) hold(start, holdFrames);
        else for (const auto& p : skillPath) push(p);
        mTake.segments.push_back({s0, mO.firstFrame + int64_t(mRel.size()) - 1});
        transit(end, away(end), 0.6, true);
    }

    void buildRecording()
    {
        Recording& rec = mTake.recording;
        rec.frameRate = mO.frameRate;
        const size_t n = mRel.size();
        BodyTrack fixed{mSpec.fixed, "F1C2A3B4D5E6F708192A3B4C5D6E7F80", "Rigid Body", {}};
        BodyTrack moving{mSpec.constrained, "0A1B2C3D4E5F60718293A4B5C6D7E8F9", "Rigid Body", {}};
        std::vector<MarkerTrack> markers;
        const Vec3 offsets[3] = {Vec3(0.03, 0.01, 0), Vec3(-0.02, 0.02, 0.025), Vec3(0, -0.015, -0.03)};
        for (int m = 0; m < 3; ++m)
            markers.push_back({mSpec.constrained + ":Marker" + std::to_string(m + 1), "8392B20CF49E357310000000" + std::to_string(m + 1),
                               "Marker", {}});
        // Occlusion gaps of the constrained body.
        std::vector<char> hidden(n, 0);
        size_t target = size_t(mO.occlusionFraction * double(n)), lost = 0;
        while (lost < target) {
            size_t len = size_t(uniform(mO.occlusionMinS * mO.frameRate, mO.occlusionMaxS * mO.frameRate)), at = size_t(uniform(0, double(n - len)));
            for (size_t i = at; i < at + len; ++i) lost += !hidden[i], hidden[i] = 1;
        }
        auto write = [&](BodyTrack& b, const Pose& p) {
            Pose noisy{expSO3(gaussVec(mO.trackingNoiseRad / std::sqrt(3.0))) * p.R, p.t + gaussVec(mO.trackingNoiseM / std::sqrt(3.0))};
            Quat q(noisy.R);
            if (uniform(0, 1) < 0.5) q.coeffs() = -q.coeffs();  // q and -q both occur in real exports
            double v[7] = {q.x(), q.y(), q.z(), q.w(), noisy.t.x(), noisy.t.y(), noisy.t.z()};
            b.data.insert(b.data.end(), v, v + 7);
        };
        const double nan = std::nan("");
        for (size_t i = 0; i < n; ++i) {
            rec.frames.push_back(mO.firstFrame + int64_t(i));
            rec.times.push_back(double(rec.frames.back()) / mO.frameRate);
            rec.lines.push_back(long(i) + 8);
            write(fixed, mFixedWorld[i]);
            Pose world = mFixedWorld[i] * mRel[i];
            if (hidden[i]) {
                moving.data.insert(moving.data.end(), 7, nan);
                for (auto& m : markers) m.xyz.insert(m.xyz.end(), 3, nan);
            } else {
                write(moving, world);
                for (int m = 0; m < 3; ++m) {
                    Vec3 p = world * offsets[m] + gaussVec(0.0002);
                    markers[size_t(m)].xyz.insert(markers[size_t(m)].xyz.end(), {p.x(), p.y(), p.z()});
                }
            }
        }
        rec.bodies = {std::move(fixed), std::move(moving)};
        rec.markers = std::move(markers);
    }

    SynthOptions mO;
    Rng mRng;
    SkillSpec mSpec;
    SynthTake mTake;
    std::vector<Pose> mRel;         // constrained body in the fixed body, per frame
    std::vector<Pose> mFixedWorld;  // the fixed body in the world, per frame (moves when carried)
    Pose mRest;
};

} // namespace

const std::vector<std::string>& synthSkillNames()
{
    static const std::vector<std::string> names = {"grasp", "place", "move", "pull", "mix", "pour"};
    return names;
}

std::unique_ptr<NullspaceModel> skillTruth(const std::string& skill) { return modelFromJson(spec(skill).truth); }

SynthTake synthesizeSkill(const std::string& skill, const SynthOptions& options)
{
    return Generator(skill, options).run();
}

} // namespace nss
