#include "panels/timeline_widget.h"

#include "document/project_document.h"
#include "undo/document_commands.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QPainter>
#include <QTimer>

#include <cmath>

namespace nss::gui {
namespace {
constexpr int kMargin = 10;
}

TimelineWidget::TimelineWidget(ProjectDocument& doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    setMinimumHeight(48);
    mPlay = new QTimer(this);
    connect(mPlay, &QTimer::timeout, this, &TimelineWidget::step);
    for (auto sig : {&ProjectDocument::takesChanged, &ProjectDocument::segmentsChanged, &ProjectDocument::framesChanged,
                     &ProjectDocument::objectsChanged})
        connect(&mDoc, sig, this, [this] {
            refreshMissing();
            update();
        });
    connect(&mDoc, &ProjectDocument::currentRowChanged, this, [this] { update(); });
    setToolTip(tr("Click or drag to scrub (arrows, Page Up/Down, Home/End step); drag a demonstration's edge to adjust it; "
                  "right-click to add or remove one"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // the cursor shows where an edge can be grabbed
}

size_t TimelineWidget::rows() const
{
    return mDoc.takes().empty() ? 0 : mDoc.takes().front().recording->frameCount();
}

double TimelineWidget::xOfRow(size_t row) const
{
    const size_t n = rows();
    if (n < 2) return kMargin;
    return kMargin + double(row) / double(n - 1) * (width() - 2 * kMargin);
}

size_t TimelineWidget::rowAt(double x) const
{
    const size_t n = rows();
    if (n < 2) return 0;
    const double f = std::clamp((x - kMargin) / double(width() - 2 * kMargin), 0.0, 1.0);
    return size_t(std::lround(f * double(n - 1)));
}

void TimelineWidget::refreshMissing()
{
    mMissing.clear();
    if (mDoc.takes().empty()) return;
    const Recording& rec = *mDoc.takes().front().recording;
    auto bodyOf = [](const QString& spec) { return spec.section('/', 0, 0).toStdString(); };
    const BodyTrack* a = rec.body(bodyOf(mDoc.fixedFrame()));
    const BodyTrack* b = rec.body(bodyOf(mDoc.constrainedFrame()));
    if (!a || !b) return;
    mMissing.resize(rec.frameCount());
    for (size_t i = 0; i < rec.frameCount(); ++i) mMissing[i] = !(a->valid(i) && b->valid(i));
}

int TimelineWidget::segmentAt(size_t row) const
{
    if (mDoc.takes().empty()) return -1;
    const int64_t frame = mDoc.takes().front().recording->frames[row];
    const auto& segs = mDoc.segments();
    for (size_t i = 0; i < segs.size(); ++i)
        if (segs[i].take == 0 && frame >= segs[i].first && frame <= segs[i].last) return int(i);
    return -1;
}

void TimelineWidget::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QRect band(kMargin, 6, width() - 2 * kMargin, height() - 22);
    p.fillRect(band, palette().base());
    const size_t n = rows();
    if (n == 0) {
        p.drawText(rect(), Qt::AlignCenter, tr("Open a take to see its timeline"));
        return;
    }
    const Recording& rec = *mDoc.takes().front().recording;
    // Missing data: runs of rows where the chosen bodies are not both tracked.
    for (size_t i = 0; i < mMissing.size();) {
        if (!mMissing[i]) { ++i; continue; }
        size_t j = i;
        while (j < mMissing.size() && mMissing[j]) ++j;
        p.fillRect(QRectF(xOfRow(i), band.top(), std::max(1.0, xOfRow(j - 1) - xOfRow(i)), band.height()),
                   QColor(120, 120, 120, 110));
        i = j;
    }
    // Demonstrations.
    for (const auto& s : mDoc.segments()) {
        if (s.take != 0) continue;
        auto a = rec.indexOfFrame(s.first), b = rec.indexOfFrame(s.last);
        if (!a || !b) continue;
        const QRectF r(xOfRow(*a), band.top() + 4, std::max(2.0, xOfRow(*b) - xOfRow(*a)), band.height() - 8);
        p.fillRect(r, QColor(70, 140, 255, 150));
        p.setPen(QPen(QColor(140, 190, 255), 2));
        p.drawLine(r.topLeft(), r.bottomLeft());
        p.drawLine(r.topRight(), r.bottomRight());
    }
    // Playhead and time.
    const size_t row = std::min(mDoc.currentRow(), n - 1);
    const double x = xOfRow(row);
    p.setPen(QPen(QColor(255, 200, 60), 2));
    p.drawLine(QPointF(x, band.top() - 3), QPointF(x, band.bottom() + 3));
    // The dragged edge's frame, on the band beside the edge.
    if (mDrag && size_t(mDrag->segment) < mDoc.segments().size()) {
        const FrameRange& s = mDoc.segments()[size_t(mDrag->segment)];
        if (auto r = rec.indexOfFrame(mDrag->firstEdge ? s.first : s.last)) {
            const QString f = QString::number(mDrag->firstEdge ? s.first : s.last);
            const int w = fontMetrics().horizontalAdvance(f) + 8, h = fontMetrics().height() + 2;
            const double ex = xOfRow(*r);
            QRectF box(mDrag->firstEdge ? ex + 3 : ex - 3 - w, band.top() + 2, w, h);
            box.moveLeft(std::clamp(box.left(), 0.0, double(width() - w)));
            p.fillRect(box, QColor(20, 40, 80, 220));
            p.setPen(Qt::white);
            p.drawText(box, Qt::AlignCenter, f);
        }
    }
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRect(kMargin, height() - 16, width() - 2 * kMargin, 16), Qt::AlignLeft | Qt::AlignVCenter, readout());
}

QString TimelineWidget::readout() const
{
    const size_t n = rows();
    if (n == 0) return QString();
    const Recording& rec = *mDoc.takes().front().recording;
    if (mDrag && size_t(mDrag->segment) < mDoc.segments().size()) {
        const FrameRange& s = mDoc.segments()[size_t(mDrag->segment)];
        const QString span = tr("demonstration %1: frames %2-%3 (%4 s)")
                                 .arg(mDrag->segment + 1)
                                 .arg(s.first)
                                 .arg(s.last)
                                 .arg(locale().toString(double(s.last - s.first + 1) / std::max(1.0, rec.frameRate), 'f', 2));
        return mClamped ? tr("%1, as short as a hold may be (%2 s)")
                              .arg(span, locale().toString(mDoc.thresholds().minHoldS, 'f', 2))
                        : span;
    }
    const size_t row = std::min(mDoc.currentRow(), n - 1);
    return tr("frame %1 · %2 s · %n demonstration(s)", "", int(mDoc.segments().size()))
        .arg(rec.frames[row])
        .arg(locale().toString(rec.times[row], 'f', 2));
}

std::optional<TimelineWidget::Drag> TimelineWidget::edgeAt(double x) const
{
    if (rows() == 0) return std::nullopt;
    // The nearest edge within its grab zone: 6 px, or a third of a band narrower than 18 px, so that
    // inside a narrow demonstration there is room to scrub.
    const auto& segs = mDoc.segments();
    const Recording& rec = *mDoc.takes().front().recording;
    std::optional<Drag> best;
    double nearest = 1e9;
    for (size_t i = 0; i < segs.size(); ++i) {
        if (segs[i].take != 0) continue;
        auto a = rec.indexOfFrame(segs[i].first), b = rec.indexOfFrame(segs[i].last);
        if (!a || !b) continue;
        const double xa = xOfRow(*a), xb = xOfRow(*b);
        const double zone = std::clamp((xb - xa) / 3, 1.5, 6.0);
        for (bool first : {true, false}) {
            const double edge = first ? xa : xb;
            // Outside the band the zone is full width; inside, it is the third.
            const bool inside = first ? x > edge : x < edge;
            const double d = std::abs(x - edge);
            if (d <= (inside ? zone : 6.0) && d < nearest) {
                nearest = d;
                best = Drag{int(i), first};
            }
        }
    }
    return best;
}

void TimelineWidget::mousePressEvent(QMouseEvent* e)
{
    if (rows() == 0 || e->button() != Qt::LeftButton) return;
    if ((mDrag = edgeAt(e->localPos().x()))) {
        ++mDragKey;
        mPressedAt = e->pos();
        mDragMoved = mClamped = false;
        update();
        return;
    }
    mDoc.setCurrentRow(rowAt(e->localPos().x()));
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* e)
{
    if (rows() == 0) return;
    const size_t row = rowAt(e->localPos().x());
    if (!mDrag) {
        if (e->buttons() & Qt::LeftButton) mDoc.setCurrentRow(row);
        else setCursor(edgeAt(e->localPos().x()) ? Qt::SizeHorCursor : Qt::ArrowCursor);
        return;
    }
    // A press on an edge that has not travelled the drag distance yet is a click, not a drag.
    if (!mDragMoved && std::abs(e->pos().x() - mPressedAt.x()) < QApplication::startDragDistance()) return;
    mDragMoved = true;
    std::vector<FrameRange> segs = mDoc.segments();
    if (size_t(mDrag->segment) >= segs.size()) return;
    FrameRange& s = segs[size_t(mDrag->segment)];
    const Recording& rec = *mDoc.takes().front().recording;
    // Never shorter than the shortest hold (a demonstration collapsed to a frame is no demonstration).
    const int64_t span = std::max<int64_t>(0, int64_t(std::ceil(mDoc.thresholds().minHoldS * rec.frameRate)) - 1);
    const int64_t frame = rec.frames[row];
    if (mDrag->firstEdge) {
        const int64_t lowest = std::max(rec.frames.front(), s.last - span);
        s.first = std::min(frame, lowest);
        mClamped = frame > lowest;
    } else {
        const int64_t highest = std::min(rec.frames.back(), s.first + span);
        s.last = std::max(frame, highest);
        mClamped = frame < highest;
    }
    update();
    if (s.first == mDoc.segments()[size_t(mDrag->segment)].first && s.last == mDoc.segments()[size_t(mDrag->segment)].last)
        return;
    mDoc.undoStack()->push(setSegmentsCommand(mDoc, segs, tr("Adjust Demonstration"), mDragKey));
}

void TimelineWidget::keyPressEvent(QKeyEvent* e)
{
    const size_t n = rows();
    if (n == 0) return QWidget::keyPressEvent(e);
    const long second = long(std::max(1.0, mDoc.takes().front().recording->frameRate));
    const long row = long(std::min(mDoc.currentRow(), n - 1));
    long to = row;
    switch (e->key()) {
    case Qt::Key_Left: to = row - (e->modifiers() & Qt::ShiftModifier ? 10 : 1); break;
    case Qt::Key_Right: to = row + (e->modifiers() & Qt::ShiftModifier ? 10 : 1); break;
    case Qt::Key_PageUp: to = row - second; break;
    case Qt::Key_PageDown: to = row + second; break;
    case Qt::Key_Home: to = 0; break;
    case Qt::Key_End: to = long(n) - 1; break;
    default: return QWidget::keyPressEvent(e);
    }
    mDoc.setCurrentRow(size_t(std::clamp(to, 0L, long(n) - 1)));
    e->accept();
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent*)
{
    mDrag.reset();
    mClamped = false;
    update();
}

void TimelineWidget::addSegmentAt(size_t row)
{
    std::vector<FrameRange> segs = mDoc.segments();
    segs.push_back(mDoc.secondAround(row));
    mDoc.undoStack()->push(setSegmentsCommand(mDoc, segs, tr("Add Demonstration")));
}

void TimelineWidget::removeSegmentAt(size_t row)
{
    const int s = segmentAt(row);
    if (s < 0) return;
    std::vector<FrameRange> segs = mDoc.segments();
    segs.erase(segs.begin() + s);
    mDoc.undoStack()->push(setSegmentsCommand(mDoc, segs, tr("Remove Demonstration")));
}

void TimelineWidget::contextMenuEvent(QContextMenuEvent* e)
{
    if (rows() == 0) return;
    const size_t row = rowAt(e->pos().x());
    QMenu menu(this);
    if (segmentAt(row) >= 0) menu.addAction(tr("Remove Demonstration"), this, [this, row] { removeSegmentAt(row); });
    else menu.addAction(tr("Add Demonstration Here"), this, [this, row] { addSegmentAt(row); });
    menu.exec(e->globalPos());
}

void TimelineWidget::setPlaying(bool on)
{
    if (on == isPlaying()) return;
    if (on && rows()) {
        const double rate = mDoc.takes().front().recording->frameRate;
        mPlay->start(int(std::lround(1000.0 / 30)));
        mPlay->setProperty("step", std::max(1.0, rate / 30));
    } else {
        mPlay->stop();
    }
    emit playingChanged(isPlaying());
}

bool TimelineWidget::isPlaying() const { return mPlay->isActive(); }

void TimelineWidget::step()
{
    const size_t n = rows();
    if (n == 0) return setPlaying(false);
    const size_t next = mDoc.currentRow() + size_t(mPlay->property("step").toDouble());
    mDoc.setCurrentRow(next >= n ? 0 : next);
}

} // namespace nss::gui
