#pragma once
// The editor's undo commands, each named as the verb the Edit menu shows ("Undo Edit Distance").
#include "document/project_document.h"

#include <QUndoCommand>

namespace nss::gui {

// Merge ids: successive commands of one kind and key merge into one undo step.
enum MergeId { MergeConstraintValue = 1, MergeSegments = 2, MergeThresholds = 3 };

// Replaces the skill (a fit, a constraint edit); edits of one constraint in a row merge when mergeKey >= 0.
QUndoCommand* setSkillCommand(ProjectDocument& doc, std::shared_ptr<const SkillState> skill, const QString& text,
                              long mergeKey = -1, QUndoCommand* parent = nullptr);
// Pushes the skill with constraint `row` replaced by `edited` ("Edit Distance"); successive edits with
// the same mergeKey >= 0 merge (one handle drag). Returns "" when pushed, else why the edit was refused
// (the edited set contradicts itself or no longer makes a nullspace): the skill is kept then.
QString pushConstraintEdit(ProjectDocument& doc, size_t row, const Constraint& edited, long mergeKey = -1);
// Replaces the demonstrations (add, remove, drag an edge: drags of one segment merge when mergeKey >= 0).
QUndoCommand* setSegmentsCommand(ProjectDocument& doc, std::vector<FrameRange> segments, const QString& text,
                                 long mergeKey = -1, QUndoCommand* parent = nullptr);
// Replaces the demonstrations and the list of holds left out of them (a detection; Take In; Remove).
QUndoCommand* setDemonstrationsCommand(ProjectDocument& doc, std::vector<FrameRange> segments,
                                       std::vector<LeftOutHold> leftOut, const QString& text,
                                       QUndoCommand* parent = nullptr);
// Changes the selection thresholds (spin-box steps merge when nothing else changes with them).
QUndoCommand* setThresholdsCommand(ProjectDocument& doc, Thresholds t, QUndoCommand* parent = nullptr);
// Chooses the fixed and constrained frames.
QUndoCommand* setFramesCommand(ProjectDocument& doc, const QString& fixed, const QString& constrained,
                               QUndoCommand* parent = nullptr);

} // namespace nss::gui
