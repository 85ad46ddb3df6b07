#include "undo/document_commands.h"

#include "undo/change_value_command.h"

#include <QCoreApplication>

namespace nss::gui {

QUndoCommand* setSkillCommand(ProjectDocument& doc, std::shared_ptr<const SkillState> skill, const QString& text,
                              long mergeKey, QUndoCommand* parent)
{
    ProjectDocument* d = &doc;
    return new ChangeValueCommand<std::shared_ptr<const SkillState>>(
        text, doc.skill(), std::move(skill), [d](const auto& s) { d->setSkill(s); },
        mergeKey >= 0 ? MergeConstraintValue : -1, mergeKey, parent);
}

QString pushConstraintEdit(ProjectDocument& doc, size_t row, const Constraint& edited, long mergeKey)
{
    auto skill = doc.skill();
    if (!skill || row >= skill->constraints.size()) return QCoreApplication::translate("Undo", "There is no such constraint");
    try {
        auto next = withConstraint(*skill, row, edited);
        doc.undoStack()->push(setSkillCommand(doc, next, QCoreApplication::translate("Undo", "Edit %1").arg(constraintTypeName(edited.type)),
                                              mergeKey));
        return {};
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
}

QUndoCommand* setSegmentsCommand(ProjectDocument& doc, std::vector<FrameRange> segments, const QString& text,
                                 long mergeKey, QUndoCommand* parent)
{
    ProjectDocument* d = &doc;
    return new ChangeValueCommand<std::vector<FrameRange>>(
        text, doc.segments(), std::move(segments), [d](const auto& s) { d->setSegments(s); },
        mergeKey >= 0 ? MergeSegments : -1, mergeKey, parent);
}

QUndoCommand* setDemonstrationsCommand(ProjectDocument& doc, std::vector<FrameRange> segments,
                                       std::vector<LeftOutHold> leftOut, const QString& text, QUndoCommand* parent)
{
    ProjectDocument* d = &doc;
    using Both = std::pair<std::vector<FrameRange>, std::vector<LeftOutHold>>;
    return new ChangeValueCommand<Both>(text, Both{doc.segments(), doc.leftOut()}, Both{std::move(segments), std::move(leftOut)},
                                        [d](const Both& b) { d->setDemonstrations(b.first, b.second); }, -1, 0, parent);
}

QUndoCommand* setThresholdsCommand(ProjectDocument& doc, Thresholds t, QUndoCommand* parent)
{
    ProjectDocument* d = &doc;
    return new ChangeValueCommand<Thresholds>(QCoreApplication::translate("Undo", "Change Thresholds"),
                                              doc.thresholds(), t, [d](const Thresholds& v) { d->setThresholds(v); },
                                              parent ? -1 : MergeThresholds, 0, parent);
}

QUndoCommand* setFramesCommand(ProjectDocument& doc, const QString& fixed, const QString& constrained,
                               QUndoCommand* parent)
{
    ProjectDocument* d = &doc;
    using Pair = std::pair<QString, QString>;
    return new ChangeValueCommand<Pair>(QCoreApplication::translate("Undo", "Choose Frames"),
                                        Pair{doc.fixedFrame(), doc.constrainedFrame()}, Pair{fixed, constrained},
                                        [d](const Pair& p) { d->setFrames(p.first, p.second); }, -1, 0, parent);
}

} // namespace nss::gui
