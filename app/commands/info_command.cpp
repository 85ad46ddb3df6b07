// `nullspace-studio info`: what a take holds (format, frames, rate, units, bodies and markers with the
// frames each is tracked in, warnings such as a take cut short), for a person or as JSON.
#include "cli_common.h"

#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/take_io.h"

#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct InfoArgs
{
    std::string take;
    bool json = false;
};

template <class Track>
long trackedFrames(const Track& t, size_t frames)
{
    long n = 0;
    for (size_t f = 0; f < frames; ++f) n += t.valid(f);
    return n;
}

int runInfo(const InfoArgs& a)
{
    const Recording rec = readTake(a.take);
    const auto units = rec.header.count("Length Units") ? rec.header.at("Length Units") : std::string();
    Json bodies = Json::array(), markers = Json::array();
    for (const auto& b : rec.bodies) bodies.push_back({{"name", b.name}, {"tracked_frames", trackedFrames(b, rec.frameCount())}});
    for (const auto& m : rec.markers) markers.push_back({{"name", m.name}, {"tracked_frames", trackedFrames(m, rec.frameCount())}});
    if (a.json) {
        const Json j = {{"format", rec.format},
                        {"file", rec.file},
                        {"frames", rec.frameCount()},
                        {"rate_hz", rec.frameRate},
                        {"first_frame", rec.frames.empty() ? Json() : Json(rec.frames.front())},
                        {"last_frame", rec.frames.empty() ? Json() : Json(rec.frames.back())},
                        {"units", units},
                        {"rigid_bodies", bodies},
                        {"markers", markers},
                        {"warnings", rec.warnings}};
        std::cout << j.dump(2) << "\n";
        return Done;
    }
    const std::string format = rec.format == "c3d"
                                   ? "C3D (" + rec.header.at("Processor") + ")"
                                   : "Motive CSV " + (rec.header.count("Format Version") ? rec.header.at("Format Version") : std::string());
    std::cout << rec.file << ": " << format << ", " << rec.frameCount() << " frames";
    if (!rec.frames.empty()) std::cout << " (" << rec.frames.front() << "-" << rec.frames.back() << ")";
    std::cout << " at " << rec.frameRate << " Hz, " << (units.empty() ? "no units" : units) << "\n";
    std::cout << rec.bodies.size() << " rigid bod" << (rec.bodies.size() == 1 ? "y" : "ies") << ":\n";
    for (const auto& b : bodies)
        std::cout << "  " << b["name"].get<std::string>() << ": tracked in " << b["tracked_frames"].get<long>() << " frames\n";
    std::cout << rec.markers.size() << " marker" << (rec.markers.size() == 1 ? "" : "s") << "\n";
    for (const auto& w : rec.warnings) std::cout << w << "\n";
    return Done;
}

} // namespace

Action addInfoCommand(CLI::App& app)
{
    auto a = std::make_shared<InfoArgs>();
    auto* c = app.add_subcommand("info", "Say what a take holds: frames, rate, units, bodies, markers, warnings");
    c->add_option("take", a->take, "TAKE.csv (Motive CSV)")->required()->check(CLI::ExistingFile);
    c->add_flag("--json", a->json, "One JSON object on stdout");
    return [a] { return runInfo(*a); };
}

} // namespace nss::cli
