#pragma once
// Project files (*.nssproj, JSON, versioned): takes by path (relative to the project), the object
// library, frames, demonstrations, thresholds, the edited skill and the view. Saved atomically.
#include "document/project_document.h"

#include "nullspace_studio/io/project_format.h"

#include <QString>

namespace nss::gui {


// The view state a project remembers besides the document.
struct ViewState
{
    size_t row = 0;
    Json camera;  // eye/centre/up, as the 3D view writes it; null = default view
    Json robot;   // the robot panel's state (RobotPanel::stateJson); null = no robot
    QString autosaveOf;  // an autosave: the project (absolute path) whose unsaved work it holds; "" = none
};

// Writes through QSaveFile: an interrupted or failed save leaves the previous file as it was.
// Throws nss::InputError naming the file when it cannot be written.
void saveProject(const ProjectDocument& doc, const ViewState& view, const QString& path);
// Writes text atomically (QSaveFile, flushed before it replaces the file); InputError naming the file.
void saveTextFile(const QString& path, const std::string& text);
// The document as the project file's JSON (also what autosave writes).
Json projectJson(const ProjectDocument& doc, const ViewState& view, const QString& projectPath);

// Reads a project into `doc` (cleared first): takes and objects are loaded from their paths.
// Throws nss::InputError ("FILE:LINE: what") for a malformed project or a take that cannot be read; the
// document is left empty then, never half-loaded.
ViewState openProject(ProjectDocument& doc, const QString& path);

} // namespace nss::gui
