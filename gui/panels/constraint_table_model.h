#pragma once
// The skill's constraints as a table: type, the two geometries, the value or range (mm or degrees).
// Editing a value pushes one undoable command; an edit that contradicts the other constraints is
// refused and editRejected says why.
#include <QAbstractTableModel>

namespace nss {
struct Constraint;
}

namespace nss::gui {

class ProjectDocument;

class ConstraintTableModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    // The values first (what the operator edits), the geometries after them.
    enum Column { Type, Minimum, Maximum, Unit, Constrained, Fixed, ColumnCount };
    explicit ConstraintTableModel(ProjectDocument& doc, QObject* parent = nullptr);
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    // Sets constraint `row`'s range in display units (mm or degrees); merges with the previous edit of
    // the same row when `merge` (a handle drag). Returns false (and emits editRejected) when refused.
    bool setRange(int row, double min, double max, bool merge);

signals:
    void editRejected(const QString& why);

private:
    bool replaceConstraint(int row, const Constraint& c, bool merge);
    ProjectDocument& mDoc;
    void reset();
};

} // namespace nss::gui
