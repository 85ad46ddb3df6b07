#include "nullspace_studio/io/skill_file.h"

#include "nullspace_studio/error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace nss {

Json readJsonFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (text.empty()) throw InputError(path, 0, "empty file: expected JSON");
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        size_t upto = std::min(text.size(), size_t(e.byte > 0 ? e.byte - 1 : 0));
        long line = 1 + long(std::count(text.begin(), text.begin() + long(upto), '\n'));
        std::string what = e.what();
        auto at = what.find("parse error");
        throw InputError(path, line, "invalid JSON: " + (at == std::string::npos ? what : what.substr(at)));
    } catch (const Json::exception& e) {
        // A number too large for a double (found by fuzzing): the parser names the text, not where it
        // is, so the line is that of its first occurrence.
        std::string what = e.what();
        long line = 0;
        const auto q1 = what.find('\''), q2 = what.rfind('\'');
        if (q1 != std::string::npos && q2 > q1) {
            const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
            if (at != std::string::npos) line = 1 + long(std::count(text.begin(), text.begin() + long(at), '\n'));
        }
        const auto msg = what.find("number overflow");
        throw InputError(path, line, "invalid JSON: " + (msg == std::string::npos ? what : what.substr(msg)));
    }
}

Skill readSkillFile(const std::string& path)
{
    return skillFromJson(readJsonFile(path), path);
}

namespace {
Skill skillFromJsonChecked(Json j, const std::string& path);
}

Skill skillFromJson(Json j, const std::string& path)
{
    // A value of the wrong JSON type anywhere (an object where a string belongs...) is a bad file, not
    // an escaped exception (found by fuzzing).
    try {
        return skillFromJsonChecked(std::move(j), path);
    } catch (const Json::exception& e) {
        throw InputError(path, 0, std::string("malformed skill: ") + e.what());
    }
}

namespace {
Skill skillFromJsonChecked(Json j, const std::string& path)
{
    // Errors name the line of the value at fault where the document came from a file.
    auto bad = [&](const std::string& what, std::vector<JsonStep> at = {}) {
        return InputError(path, at.empty() ? 0 : jsonFileLine(path, at), what);
    };
    if (!j.is_object()) throw bad("a skill file must hold a JSON object");
    if (j.value("format", std::string()) != kSkillFormat)
        throw bad(std::string("not a skill file: 'format' must be \"") + kSkillFormat + "\"");
    if (!j.contains("version") || !j["version"].is_number_integer())
        throw bad("missing integer field 'version'", {"version"});
    if (j["version"].get<int>() != kSkillVersion)
        throw bad("unsupported skill version " + std::to_string(j["version"].get<int>()) + " (this build reads version " +
                      std::to_string(kSkillVersion) + ")",
                  {"version"});
    Skill s;
    try {
    for (auto [key, dst] : {std::pair{"fixed", &s.fixed}, std::pair{"constrained", &s.constrained}}) {
        if (!j.contains(key) || !j[key].is_string()) throw bad(std::string("missing string field '") + key + "'");
        *dst = j[key].get<std::string>();
    }
    if (!j.contains("nullspace")) throw bad("missing field 'nullspace'");
    try {
        s.nullspace = modelFromJson(j["nullspace"]);
    } catch (const JsonFieldError& e) {
        throw bad(e.what(), {"nullspace"});
    }
    } catch (const Json::exception& e) {
        throw bad(std::string("malformed skill: ") + e.what());
    }
    try {
        const Json constraints = j.value("constraints", Json::array());
        for (size_t i = 0; i < constraints.size(); ++i) {
            try {
                s.constraints.push_back(constraintFromJson(constraints[i]));
            } catch (const JsonFieldError& e) {
                std::vector<JsonStep> at{"constraints", i};
                if (!e.field().empty()) at.emplace_back(e.field());
                throw bad("constraints[" + std::to_string(i) + "]: " + e.what(), at);
            }
        }
        const Json prov = j.value("provenance", Json::object());
        for (auto [key, dst] : {std::pair{"fixed_frame", &s.fixedOffset}, std::pair{"constrained_frame", &s.constrainedOffset}}) {
            if (!prov.contains(key) || !prov[key].contains("offset")) continue;
            const Json& o = prov[key]["offset"];
            *dst = Pose{rotationField(o, "rotation"), vec3Field(o, "position")};
        }
    } catch (const JsonFieldError& e) {
        throw bad(std::string("constraints: ") + e.what());
    } catch (const Json::exception& e) {
        throw bad(std::string("malformed constraints: ") + e.what());
    }
    s.document = std::move(j);
    return s;
}
} // namespace

std::unique_ptr<NullspaceModel> Skill::nullspaceFromConstraints() const
{
    return nss::nullspaceFromConstraints(constraints, InferenceContext{fixed, constrained, fixedOffset, constrainedOffset, nullptr});
}

} // namespace nss
