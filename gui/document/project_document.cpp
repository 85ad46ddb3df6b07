#include "document/project_document.h"

#include "nullspace_studio/fitting/marker_bodies.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/take_io.h"

#include <cmath>
#include <set>

namespace nss::gui {

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {}

void ProjectDocument::addTake(const QString& path)
{
    addTake(path, std::make_shared<const Recording>(readTake(path.toStdString())));
}

namespace {

// The take with the library's bodies built from its markers (the take itself when there are none).
std::shared_ptr<const Recording> withMarkerBodies(const std::shared_ptr<const Recording>& file, const ObjectLibrary* lib)
{
    if (!lib || !hasMarkerBodies(*lib)) return file;
    auto rec = std::make_shared<Recording>(*file);
    addMarkerBodies(*rec, *lib);
    return rec;
}

} // namespace

void ProjectDocument::addTake(const QString& path, std::shared_ptr<const Recording> recording)
{
    auto built = withMarkerBodies(recording, mObjects.get());
    mTakes.push_back({path, std::move(built), std::move(recording)});
    ++mRevision;
    if (mTakes.size() == 1) mRow = 0;
    emit takesChanged();
}

void ProjectDocument::setObjects(const QString& path)
{
    setObjects(path, path.isEmpty() ? nullptr
                                    : std::make_shared<const ObjectLibrary>(readObjectLibrary(path.toStdString())));
}

void ProjectDocument::setObjects(const QString& path, std::shared_ptr<const ObjectLibrary> library)
{
    // Every take again with the new library's marker-built bodies, all of them before anything changes.
    std::vector<std::shared_ptr<const Recording>> built;
    for (const auto& t : mTakes) built.push_back(withMarkerBodies(t.file, library.get()));
    for (size_t i = 0; i < mTakes.size(); ++i) mTakes[i].recording = built[i];
    mObjects = std::move(library);
    mObjectsPath = path;
    ++mRevision;
    if (!mTakes.empty()) emit takesChanged();
    emit objectsChanged();
}

void ProjectDocument::clear()
{
    mTakes.clear();
    mObjects.reset();
    mObjectsPath.clear();
    mFixed.clear();
    mConstrained.clear();
    mSegments.clear();
    mLeftOut.clear();
    mThresholds = {};
    mSkill.reset();
    mRow = 0;
    ++mRevision;
    mUndo.clear();
    setFilePath({});
    emit takesChanged();
    emit objectsChanged();
    emit framesChanged();
    emit segmentsChanged();
    emit thresholdsChanged();
    emit skillChanged();
}

QStringList ProjectDocument::frameChoices() const
{
    std::set<std::string> bodies;
    QStringList out;
    for (const auto& t : mTakes)
        for (const auto& b : t.recording->bodies)
            if (bodies.insert(b.name).second) {
                out << QString::fromStdString(b.name);
                if (const ObjectDef* o = mObjects ? mObjects->objectForBody(b.name) : nullptr)
                    for (const auto& g : o->geometries) out << QString::fromStdString(b.name + "/" + g.name);
            }
    return out;
}

FitRequest ProjectDocument::fitRequest(const Thresholds& thresholds) const
{
    FitRequest r;
    r.objects = mObjects.get();
    r.fixed = resolveFrame(mFixed.toStdString(), r.objects, "fixed frame");
    r.constrained = resolveFrame(mConstrained.toStdString(), r.objects, "constrained frame");
    r.ranges = mSegments;
    r.selection.maxTranslation = thresholds.translationMm / 1000.0;
    r.selection.maxRotation = thresholds.rotationDeg * M_PI / 180.0;
    r.selection.minInlierFraction = thresholds.minInliers;
    r.detection.minHoldS = thresholds.minHoldS;
    return r;
}

FrameRange ProjectDocument::secondAround(size_t row) const
{
    const Recording& rec = *mTakes.front().recording;
    row = std::min(row, rec.frameCount() - 1);
    const size_t half = size_t(std::max(1.0, rec.frameRate * 0.5));
    return {0, rec.frames[row > half ? row - half : 0], rec.frames[std::min(rec.frameCount() - 1, row + half)]};
}

void ProjectDocument::setCurrentRow(size_t row)
{
    if (mTakes.empty()) return;
    row = std::min(row, mTakes.front().recording->frameCount() - 1);
    if (row == mRow) return;
    mRow = row;
    emit currentRowChanged(row);
}

void ProjectDocument::setFilePath(const QString& p)
{
    if (p == mFilePath) return;
    mFilePath = p;
    emit filePathChanged(p);
}

void ProjectDocument::setFrames(const QString& fixed, const QString& constrained)
{
    mFixed = fixed;
    mConstrained = constrained;
    ++mRevision;
    emit framesChanged();
}

void ProjectDocument::setLeftOut(std::vector<LeftOutHold> leftOut)
{
    mLeftOut = std::move(leftOut);
    ++mRevision;
    emit segmentsChanged();
}

void ProjectDocument::setSegments(const std::vector<FrameRange>& segments)
{
    mSegments = segments;
    ++mRevision;
    emit segmentsChanged();
}

void ProjectDocument::setDemonstrations(const std::vector<FrameRange>& segments, const std::vector<LeftOutHold>& leftOut)
{
    mSegments = segments;
    mLeftOut = leftOut;
    ++mRevision;
    emit segmentsChanged();
}

void ProjectDocument::setThresholds(const Thresholds& t)
{
    mThresholds = t;
    ++mRevision;
    emit thresholdsChanged();
}

void ProjectDocument::setSkill(std::shared_ptr<const SkillState> skill)
{
    mSkill = std::move(skill);
    ++mRevision;
    emit skillChanged();
}

} // namespace nss::gui
