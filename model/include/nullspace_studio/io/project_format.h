#pragma once
// Project files (*.nssproj): what an editing session refers to and holds, as plain data, so the
// headless commands can write projects (`fit --project`) that the editor opens, and the editor's
// reader and writer share one definition of the format.
#include "nullspace_studio/fitting/relative_poses.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/io/json_util.h"

#include <string>
#include <vector>

namespace nss {

inline constexpr const char* kProjectFormat = "nullspace-studio.project";
inline constexpr int kProjectVersion = 1;

struct ProjectData
{
    std::vector<std::string> takes;  // paths as written (relative to the project's folder, or absolute)
    std::string objects;             // "" = none
    std::string fixed, constrained;  // BODY[/GEOMETRY]
    std::vector<FrameRange> segments;
    std::vector<LeftOutHold> leftOut;  // the holds the last detection did not take, with why
    double translationMm = 8, rotationDeg = 5, minInliers = 0.8;
    double minHoldS = 0.25;  // segment detection's shortest hold
    Json skill;                      // a SKILL.json document, or null
    size_t row = 0;                  // view: playback position
    Json camera;                     // view: eye/centre/up, or null
    Json robot;                      // view: the robot preview (robot, placement, obstacles), or null
    std::string autosaveOf;          // an autosave: the project file it holds the unsaved work of ("" = none)
};

Json projectToJson(const ProjectData& p);
// Checks format, version and every field; throws InputError naming `file`. The skill is only
// checked to be an object here (the reader of skills checks it).
ProjectData projectFromJson(const Json& j, const std::string& file);

} // namespace nss
