#pragma once
// One editing session: the takes, the object library, the chosen frames, the demonstrations, the
// thresholds and the skill with its edits. Owns the undo stack; undo commands change it through the
// set* methods, which emit what changed so views repaint.
#include "document/skill_state.h"

#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/fitting/segments.h"
#include "nullspace_studio/io/recording.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <vector>

namespace nss::gui {

// The model-selection limits the operator sets (DESIGN 2c).
struct Thresholds
{
    double translationMm = 8, rotationDeg = 5, minInliers = 0.8;
    double minHoldS = SegmentOptions{}.minHoldS;  // detection: the shortest hold that is a demonstration
    bool operator==(const Thresholds& o) const
    {
        return translationMm == o.translationMm && rotationDeg == o.rotationDeg && minInliers == o.minInliers &&
               minHoldS == o.minHoldS;
    }
    bool operator!=(const Thresholds& o) const { return !(*this == o); }
};

class ProjectDocument : public QObject
{
    Q_OBJECT
public:
    struct Take
    {
        QString path;
        std::shared_ptr<const Recording> recording;  // as read, with the library's marker-built bodies added
        std::shared_ptr<const Recording> file;       // as read
    };

    explicit ProjectDocument(QObject* parent = nullptr);

    // Loading: replaces session data, not undoable. Throw nss::InputError naming the file (a take
    // that lacks a marker the library's marker-built bodies need names the library); nothing changes then.
    void addTake(const QString& path);
    void addTake(const QString& path, std::shared_ptr<const Recording> recording);
    void setObjects(const QString& path);
    void setObjects(const QString& path, std::shared_ptr<const ObjectLibrary> library);
    void clear();

    const std::vector<Take>& takes() const { return mTakes; }
    const ObjectLibrary* objects() const { return mObjects.get(); }
    QString objectsPath() const { return mObjectsPath; }
    // Every tracked body of every take, and BODY/GEOMETRY for bodies with an object.
    QStringList frameChoices() const;

    QString fixedFrame() const { return mFixed; }
    QString constrainedFrame() const { return mConstrained; }
    const std::vector<FrameRange>& segments() const { return mSegments; }
    // The holds the last detection did not take as demonstrations, with why (saved with the project; it
    // changes with the demonstrations, in the same undo step).
    const std::vector<LeftOutHold>& leftOut() const { return mLeftOut; }
    void setLeftOut(std::vector<LeftOutHold> leftOut);
    Thresholds thresholds() const { return mThresholds; }
    std::shared_ptr<const SkillState> skill() const { return mSkill; }

    // The fit the current state asks for (with other thresholds, when given); throws
    // std::invalid_argument / InputError for bad frames.
    FitRequest fitRequest() const { return fitRequest(mThresholds); }
    FitRequest fitRequest(const Thresholds& thresholds) const;
    // Counts every change of the document (edits, undo, loads): a result computed for an older
    // revision is stale.
    quint64 revision() const { return mRevision; }

    // A new demonstration: a second of the first take centred on `row` (clipped to the take).
    FrameRange secondAround(size_t row) const;

    // Playback position: an index into the first take's rows (not part of undo).
    size_t currentRow() const { return mRow; }
    void setCurrentRow(size_t row);

    QUndoStack* undoStack() { return &mUndo; }
    QString filePath() const { return mFilePath; }
    void setFilePath(const QString& p);
    bool isModified() const { return !mUndo.isClean(); }

    // Used by undo commands.
    void setFrames(const QString& fixed, const QString& constrained);
    void setSegments(const std::vector<FrameRange>& segments);
    void setDemonstrations(const std::vector<FrameRange>& segments, const std::vector<LeftOutHold>& leftOut);
    void setThresholds(const Thresholds& t);
    void setSkill(std::shared_ptr<const SkillState> skill);

signals:
    void takesChanged();
    void objectsChanged();
    void framesChanged();
    void segmentsChanged();
    void thresholdsChanged();
    void skillChanged();
    void currentRowChanged(size_t row);
    void filePathChanged(const QString& path);

private:
    std::vector<Take> mTakes;
    std::shared_ptr<const ObjectLibrary> mObjects;
    QString mObjectsPath, mFixed, mConstrained, mFilePath;
    std::vector<FrameRange> mSegments;
    std::vector<LeftOutHold> mLeftOut;
    Thresholds mThresholds;
    std::shared_ptr<const SkillState> mSkill;
    size_t mRow = 0;
    quint64 mRevision = 0;
    QUndoStack mUndo;
};

} // namespace nss::gui
