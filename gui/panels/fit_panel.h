#pragma once
// The fit panel: choose the fixed and constrained frames and the thresholds, run the fit, and read
// every candidate model's residuals (table and plot) with the chosen one highlighted.
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QTableWidget;
class QLabel;

namespace nss::gui {

class ProjectDocument;
struct Thresholds;
class CandidatePlot;

class FitPanel : public QWidget
{
    Q_OBJECT
public:
    explicit FitPanel(ProjectDocument& doc, QWidget* parent = nullptr);
    QTableWidget* candidateTable() const { return mTable; }
    CandidatePlot* plot() const { return mPlot; }
    QComboBox* fixedBox() const { return mFixed; }
    QComboBox* constrainedBox() const { return mConstrained; }
    QDoubleSpinBox* translationBox() const { return mTranslation; }

signals:
    void fitRequested();
    // The operator changed a threshold (not an undo): the window re-selects at once and makes the change
    // and the re-selected skill one undo step (MainWindow::changeThresholds).
    void thresholdsRequested(const nss::gui::Thresholds& thresholds);

private:
    ProjectDocument& mDoc;
    QComboBox *mFixed, *mConstrained;
    QDoubleSpinBox *mTranslation, *mRotation, *mInliers;
    QPushButton* mFit;
    QLabel* mSummary;
    QTableWidget* mTable;
    CandidatePlot* mPlot;
    bool mUpdating = false;
    void refreshChoices();
    void refreshThresholds();
    void refreshCandidates();
    void framesEdited();
    void thresholdsEdited();
};

} // namespace nss::gui
