#pragma once
// The timeline of the first take: scrub and play; the demonstrations drawn as bands whose edges drag
// (one undo step per drag, the frame shown at the edge, never shorter than the shortest hold), added
// and removed from the context menu; frames where the chosen bodies are not both tracked are shaded.
// An edge is grabbed only within its grab zone (at most a third of a narrow band, so a click inside
// one scrubs) and moves only once the mouse has travelled the drag distance; the cursor shows it.
#include <QWidget>

#include <optional>

class QTimer;

namespace nss::gui {

class ProjectDocument;

class TimelineWidget : public QWidget
{
    Q_OBJECT
public:
    explicit TimelineWidget(ProjectDocument& doc, QWidget* parent = nullptr);
    QSize sizeHint() const override { return {600, 64}; }
    void setPlaying(bool on);
    bool isPlaying() const;
    // Widget x of a row, and the row under x (for tests and drags).
    double xOfRow(size_t row) const;
    size_t rowAt(double x) const;

    // The line under the timeline: the playhead's frame and time, or while a demonstration's edge is
    // dragged, that demonstration's frames.
    QString readout() const;

    // Context-menu actions, callable directly.
    void addSegmentAt(size_t row);
    void removeSegmentAt(size_t row);

signals:
    void playingChanged(bool playing);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    // Left/Right: a frame (Shift: ten); Page Up/Down: a second; Home/End: the take's ends.
    void keyPressEvent(QKeyEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;

private:
    ProjectDocument& mDoc;
    QTimer* mPlay;
    struct Drag
    {
        int segment;
        bool firstEdge;
    };
    std::optional<Drag> mDrag;
    QPoint mPressedAt;
    bool mDragMoved = false, mClamped = false;  // the edge has moved; it stopped at the shortest hold
    std::optional<Drag> edgeAt(double x) const;
    long mDragKey = 0;
    std::vector<char> mMissing;  // per row: the fixed or constrained body is not tracked
    void refreshMissing();
    size_t rows() const;
    int segmentAt(size_t row) const;
    void step();
};

} // namespace nss::gui
