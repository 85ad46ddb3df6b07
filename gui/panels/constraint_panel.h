#pragma once
// The constraint inspector: the skill's constraints (editable values and ranges) and the notes on
// derived geometry, redundant constraints and refused edits.
#include <QWidget>

class QTableView;
class QLabel;

namespace nss::gui {

class ProjectDocument;
class ConstraintTableModel;

class ConstraintPanel : public QWidget
{
    Q_OBJECT
public:
    explicit ConstraintPanel(ProjectDocument& doc, QWidget* parent = nullptr);
    ConstraintTableModel* model() const { return mModel; }
    QTableView* view() const { return mView; }
    QString message() const;

private:
    ProjectDocument& mDoc;
    ConstraintTableModel* mModel;
    QTableView* mView;
    QLabel *mNotes, *mMessage;
    struct Kept
    {
        int row = -1, column = 0, h = 0, v = 0;
    } mKeep;  // across a model reset
    void refreshNotes();
};

} // namespace nss::gui
