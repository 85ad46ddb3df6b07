// `nullspace-studio synth`: a seeded, reproducible Motive take of a skill demonstrated with human variability.
#include "cli_common.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/synth/bundled_objects.h"
#include "nullspace_studio/synth/synth.h"

#include <filesystem>

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct SynthArgs
{
    std::string skill, output, truth, units = "Meters";
    unsigned long long seed = 1;
    int demos = 0;
    double rate = 120, rest = 0;
    std::string hold, noise;
    bool carry = false, spinPerDemo = false;
};

int runTea(const SynthArgs& a)
{
    SynthOptions o;
    o.seed = a.seed;
    SynthSequence seq = synthesizeTeaMaking(o);
    MotiveWriteOptions w;
    w.takeName = "synthetic tea making seed " + std::to_string(a.seed);
    w.lengthUnits = a.units;
    writeMotiveCsv(a.output, seq.recording, w);
    if (!a.truth.empty()) {
        Json steps = Json::array();
        for (const auto& s : seq.steps) {
            Json j = {{"skill", s.skill}, {"fixed", s.fixedBody}, {"constrained", s.constrainedBody},
                      {"frames", {s.first, s.last}}};
            if (s.constrainedPoint) j["constrained_point"] = vectorJson(*s.constrainedPoint);
            steps.push_back(j);
        }
        writeFileAtomically(a.truth, jsonText(Json({{"task", seq.task}, {"steps", steps}})));
    }
    std::cerr << "synth: tea making: " << seq.recording.frameCount() << " frames, " << seq.steps.size() << " steps\n";
    return Done;
}

int runSynth(const SynthArgs& a)
{
    if (a.skill == "tea") return runTea(a);
    if (a.skill == "objects") {
        std::error_code ec;
        std::filesystem::create_directories(a.output, ec);
        if (ec) throw InputError(a.output, 0, "cannot create the folder: " + ec.message());
        writeBundledObjects(a.output);
        std::cerr << "synth: objects: meshes and objects.json written to " << a.output << "\n";
        return Done;
    }
    SynthOptions o;
    o.seed = a.seed;
    if (a.demos != 0 && a.demos < 2) throw std::invalid_argument("--demos must be at least 2");
    o.demonstrations = a.demos;
    o.frameRate = a.rate;
    o.restS = a.rest;
    o.carry = a.carry;
    o.spinPerDemonstration = a.spinPerDemo;
    if (!a.hold.empty()) {
        auto v = parseNumbers(a.hold, a.hold.find(',') == std::string::npos ? 1 : 2, "--hold");
        o.holdMinS = v[0], o.holdMaxS = v.size() > 1 ? v[1] : v[0];
        if (!(o.holdMinS > 0 && o.holdMaxS >= o.holdMinS)) throw std::invalid_argument("--hold: MIN must be > 0 and MAX >= MIN");
    }
    if (!a.noise.empty()) {
        auto v = parseNumbers(a.noise, 2, "--noise");
        if (!(v[0] >= 0 && v[1] >= 0)) throw std::invalid_argument("--noise: MM,DEG must not be negative");
        o.trackingNoiseM = v[0] / 1000, o.trackingNoiseRad = v[1] * M_PI / 180;
    }
    SynthTake take = synthesizeSkill(a.skill, o);
    MotiveWriteOptions w;
    w.takeName = "synthetic " + a.skill + " seed " + std::to_string(a.seed);
    w.lengthUnits = a.units;
    writeMotiveCsv(a.output, take.recording, w);
    if (!a.truth.empty()) {
        Json t = {{"skill", a.skill},
                  {"fixed", take.fixedBody},
                  {"constrained", take.constrainedBody},
                  {"nullspace", take.truth->toJson()}};
        if (take.constrainedPoint) t["constrained_point"] = vectorJson(*take.constrainedPoint);
        Json seg = Json::array(), app = Json::array();
        for (auto [f, l] : take.segments) seg.push_back({f, l});
        for (auto [f, l] : take.approaches) app.push_back({f, l});
        t["segments"] = seg;
        t["approaches"] = app;
        writeFileAtomically(a.truth, jsonText(t));
    }
    std::cerr << "synth: " << a.skill << ": " << take.recording.frameCount() << " frames, " << take.segments.size()
              << " demonstrations, " << take.fixedBody << " (fixed) / " << take.constrainedBody << " (constrained)\n";
    return Done;
}

} // namespace

Action addSynthCommand(CLI::App& app)
{
    auto a = std::make_shared<SynthArgs>();
    auto* c = app.add_subcommand("synth", "Generate a Motive take of a skill with known truth (demo and test data)");
    c->add_option("skill", a->skill, "grasp, place, move, pull, mix, pour, tea (the tea-making sequence) or objects")->required()
        ->check(CLI::IsMember({"grasp", "place", "move", "pull", "mix", "pour", "tea", "objects"}));
    c->add_option("-o,--output", a->output, "Write the take (Motive CSV) here; for objects, a folder")->required();
    c->add_option("--truth", a->truth, "Also write the true nullspace and segments (for tea: the steps) as JSON here");
    c->add_option("--seed", a->seed, "Random seed");
    c->add_option("--demos", a->demos, "Number of demonstrations (default: 8 + 3 per DoF of the skill)");
    c->add_option("--rate", a->rate, "Frame rate in Hz (default 120)")->check(CLI::Range(10.0, 2000.0));
    c->add_option("--hold", a->hold, "S or MIN,MAX: how long each pose of a discrete skill is held (default 1,1.5)");
    c->add_option("--rest", a->rest, "S: rest this long at one pose between demonstrations (default: no rests)")
        ->check(CLI::Range(0.0, 60.0));
    c->add_option("--noise", a->noise, "MM,DEG: tracking noise per frame and body (default 0.3,0.15)");
    c->add_flag("--carry", a->carry, "Discrete skills: the pair is lifted and set down together during each hold");
    c->add_flag("--spin-per-demo", a->spinPerDemo, "pull, mix: the spin is constant in each demonstration");
    c->add_option("--units", a->units, "Length units of the take")->check(CLI::IsMember({"Meters", "Millimeters", "Centimeters"}));
    return [a] { return runSynth(*a); };
}

} // namespace nss::cli
