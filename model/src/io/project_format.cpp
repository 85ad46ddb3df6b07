#include "nullspace_studio/io/project_format.h"

#include "nullspace_studio/error.h"

#include <cmath>

namespace nss {

Json projectToJson(const ProjectData& p)
{
    // A project refers to its files by name: one that JSON cannot hold exactly could not be opened again.
    for (const auto& f : p.takes)
        if (!validUtf8(f)) throw InputError(f, 0, "the file name is not valid UTF-8, so a project cannot refer to it: rename the file");
    if (!validUtf8(p.objects))
        throw InputError(p.objects, 0, "the file name is not valid UTF-8, so a project cannot refer to it: rename the file");
    Json takes = Json::array(), segments = Json::array();
    for (const auto& t : p.takes) takes.push_back({{"path", t}});
    for (const auto& s : p.segments) segments.push_back({{"take", s.take}, {"first", s.first}, {"last", s.last}});
    Json leftOut = Json::array();
    for (const auto& h : p.leftOut)
        leftOut.push_back({{"take", h.range.take}, {"first", h.range.first}, {"last", h.range.last}, {"why", h.why}});
    Json j = {{"format", kProjectFormat},
            {"version", kProjectVersion},
            {"takes", takes},
            {"objects", p.objects},
            {"fixed", p.fixed},
            {"constrained", p.constrained},
            {"segments", segments},
            {"left_out", leftOut},
            {"thresholds", {{"translation_mm", p.translationMm}, {"rotation_deg", p.rotationDeg}, {"min_inliers", p.minInliers}, {"min_hold_s", p.minHoldS}}},
            {"skill", p.skill},
            {"view", {{"row", p.row}, {"camera", p.camera}, {"robot", p.robot}}}};
    if (!p.autosaveOf.empty()) j["autosave_of"] = p.autosaveOf;
    return j;
}

ProjectData projectFromJson(const Json& j, const std::string& file)
{
    auto bad = [&](const std::string& what) { return InputError(file, 0, what); };
    if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kProjectFormat)
        throw bad(std::string("not a project file: 'format' must be \"") + kProjectFormat + "\"");
    if (!j.contains("version") || !j["version"].is_number_integer()) throw bad("missing integer field 'version'");
    if (j["version"].get<int>() != kProjectVersion)
        throw bad("unsupported project version " + std::to_string(j["version"].get<int>()) +
                  " (this build reads version " + std::to_string(kProjectVersion) + ")");
    ProjectData p;
    try {
        for (const auto& t : j.at("takes")) p.takes.push_back(t.at("path").get<std::string>());
        p.objects = j.value("objects", std::string());
        p.fixed = j.value("fixed", std::string());
        p.constrained = j.value("constrained", std::string());
        for (const auto& s : j.value("segments", Json::array())) {
            FrameRange r{s.at("take").get<int>(), s.at("first").get<int64_t>(), s.at("last").get<int64_t>()};
            if (r.take < 0 || r.take >= int(p.takes.size()) || r.first > r.last)
                throw bad("segment " + s.dump() + " names no frames of the project's takes");
            p.segments.push_back(r);
        }
        for (const auto& s : j.value("left_out", Json::array())) {  // projects before it have none
            LeftOutHold h{{s.at("take").get<int>(), s.at("first").get<int64_t>(), s.at("last").get<int64_t>()},
                          s.at("why").get<std::string>()};
            if (h.range.take < 0 || h.range.take >= int(p.takes.size()) || h.range.first > h.range.last)
                throw bad("left_out " + s.dump() + " names no frames of the project's takes");
            p.leftOut.push_back(std::move(h));
        }
        if (j.contains("thresholds")) {
            const Json& t = j["thresholds"];
            p.translationMm = t.at("translation_mm").get<double>();
            p.rotationDeg = t.at("rotation_deg").get<double>();
            p.minInliers = t.at("min_inliers").get<double>();
            p.minHoldS = t.value("min_hold_s", p.minHoldS);  // projects before it have the default
            if (!(p.minHoldS > 0) || !std::isfinite(p.minHoldS)) throw bad("thresholds: min_hold_s must be positive");
            if (!(p.translationMm > 0 && p.rotationDeg > 0 && p.minInliers > 0 && p.minInliers <= 1) ||
                !std::isfinite(p.translationMm) || !std::isfinite(p.rotationDeg))
                throw bad("thresholds must be positive and min_inliers in (0, 1]");
        }
        p.autosaveOf = j.value("autosave_of", std::string());
        p.skill = j.value("skill", Json());
        if (!p.skill.is_null() && !p.skill.is_object()) throw bad("'skill' must be a skill document or null");
        if (j.contains("view") && j["view"].is_object()) {
            p.row = j["view"].value("row", size_t(0));
            p.camera = j["view"].value("camera", Json());
            p.robot = j["view"].value("robot", Json());
            if (!p.robot.is_null() && !p.robot.is_object()) throw bad("'view.robot' must be an object or null");
        }
    } catch (const Json::exception& e) {
        throw bad(std::string("malformed project: ") + e.what());
    }
    return p;
}

} // namespace nss
