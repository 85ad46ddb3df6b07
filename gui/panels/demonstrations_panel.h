#pragma once
// The demonstrations as frame ranges: typed into the table, added, removed, or pasted in the
// command line's --frames syntax; each edit is one undo step. Shows each detected one's confidence,
// and below them the holds the detection left out, each with why; one click takes one in (or Remove
// takes a demonstration out, and it is listed there).
#include "nullspace_studio/fitting/segments.h"

#include <QWidget>

#include <vector>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace nss::gui {

class ProjectDocument;
struct Thresholds;

class DemonstrationsPanel : public QWidget
{
    Q_OBJECT
public:
    explicit DemonstrationsPanel(ProjectDocument& doc, QWidget* parent = nullptr);
    QTableWidget* table() const { return mTable; }
    QLineEdit* rangesField() const { return mRanges; }
    QDoubleSpinBox* minHold() const { return mMinHold; }
    QLabel* message() const { return mMessage; }
    QTableWidget* leftOutTable() const { return mLeftOut; }

    // Replaces the demonstrations with ranges in --frames syntax ("A-B,C-D", "2:A-B" for the second
    // take). Returns false, with the reason in message(), when the text or a range is not valid.
    bool applyRanges(const QString& text);
    void addRange();         // a second's worth at the playhead, in the first take
    void removeSelected();   // out of the demonstrations, into the left-out list ("taken out")
    void takeInSelected();   // the selected left-out holds become demonstrations (one undo step)
    // The last detection, whose confidences are shown while the demonstrations are still its ranges.
    void setDetection(const Segmentation& detection);

signals:
    void detectRequested();
    // The operator changed the shortest hold (MainWindow::changeThresholds lands it).
    void thresholdsRequested(const nss::gui::Thresholds& thresholds);

private:
    ProjectDocument& mDoc;
    QTableWidget* mTable;
    QTableWidget* mLeftOut;
    QLabel* mLeftOutTitle;
    QPushButton* mTakeIn;
    std::vector<LeftOutHold> mShownLeftOut;  // mLeftOut's rows
    QLineEdit* mRanges;
    QDoubleSpinBox* mMinHold;
    QLabel* mMessage;
    bool mRefreshing = false;
    Segmentation mDetection;
    void refresh();
    void refreshLeftOut();
    void cellEdited(int row, int column);
    // Checks every range against its take; pushes them as one undo step or says why not.
    // With `leftOut`, the list of holds left out changes in the same step.
    bool push(std::vector<FrameRange> segments, const QString& text, const std::vector<LeftOutHold>* leftOut = nullptr);
};

} // namespace nss::gui
