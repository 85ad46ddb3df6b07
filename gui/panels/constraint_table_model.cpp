#include "panels/constraint_table_model.h"

#include "document/project_document.h"
#include "undo/document_commands.h"

#include "nullspace_studio/error.h"

#include <QColor>
#include <QFont>
#include <QLocale>

#include <cmath>

namespace nss::gui {
namespace {

bool isAngle(const Constraint& c) { return c.type == ConstraintType::Angle; }
// A screw's Concentric shows and edits its lead (mm per turn) in the value columns.
bool isScrew(const Constraint& c) { return c.type == ConstraintType::Concentric && c.lead != 0; }
double unitScale(const Constraint& c) { return isAngle(c) ? 180 / M_PI : 1000; }

// The whole name, for the tooltip: BODY/NAME, and whether the fit derived it.
QString geometryText(const GeometryRef& g)
{
    return QString::fromStdString(g.body + "/" + g.name) +
           (g.derived ? ConstraintTableModel::tr(" (derived from the fit: no geometry of the object matched it)") : QString());
}

// What the cell shows: the geometry's own name (the column says whose it is; a derived one is
// coloured), so that the part that tells rows apart is never the part cut off.
QString geometryCell(const GeometryRef& g)
{
    QString name = QString::fromStdString(g.name);
    if (name.startsWith(QLatin1String("derived:"))) name = name.mid(8);
    return name;
}

} // namespace

ConstraintTableModel::ConstraintTableModel(ProjectDocument& doc, QObject* parent) : QAbstractTableModel(parent), mDoc(doc)
{
    connect(&mDoc, &ProjectDocument::skillChanged, this, &ConstraintTableModel::reset);
}

void ConstraintTableModel::reset()
{
    beginResetModel();
    endResetModel();
}

int ConstraintTableModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() || !mDoc.skill()) return 0;
    return int(mDoc.skill()->constraints.size());
}

int ConstraintTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ConstraintTableModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal || (role != Qt::DisplayRole && role != Qt::ToolTipRole)) return {};
    const auto skill = mDoc.skill();
    if (role == Qt::ToolTipRole) {  // whose geometries the columns name
        if (section == Constrained && skill) return tr("Geometries of %1, the constrained body").arg(QString::fromStdString(skill->constrained.body));
        if (section == Fixed && skill) return tr("Geometries of %1, the fixed body").arg(QString::fromStdString(skill->fixed.body));
        return {};
    }
    switch (section) {
    case Type: return tr("Constraint");
    case Constrained: return skill && !skill->constrained.body.empty() ? QString::fromStdString(skill->constrained.body) : tr("Constrained");
    case Fixed: return skill && !skill->fixed.body.empty() ? QString::fromStdString(skill->fixed.body) : tr("Fixed");
    case Minimum: return tr("Min");
    case Maximum: return tr("Max");
    case Unit: return tr("Unit");
    default: return {};
    }
}

QVariant ConstraintTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || !mDoc.skill() || index.row() >= rowCount()) return {};
    const Constraint& c = mDoc.skill()->constraints[size_t(index.row())];
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
        case Type: {
            QString t = QString::fromStdString(constraintTypeName(c.type));
            if (!c.about.empty()) t += " (" + QString::fromStdString(c.about) + ")";
            if (c.opposite) t += tr(", opposite");
            return t;
        }
        case Constrained: return geometryCell(c.constrained);
        case Fixed: return geometryCell(c.fixed);
        case Minimum:
        case Maximum: {
            if (isScrew(c)) return role == Qt::EditRole ? QVariant(1000 * c.lead) : QVariant(QLocale().toString(1000 * c.lead, 'f', 2));
            if (!c.hasValue) return role == Qt::EditRole ? QVariant() : QVariant(QStringLiteral("—"));
            const double v = (index.column() == Minimum ? c.min : c.max) * unitScale(c);
            return role == Qt::EditRole ? QVariant(v) : QVariant(QLocale().toString(v, 'f', 1));
        }
        case Unit:
            if (isScrew(c)) return tr("mm/turn");
            return c.hasValue ? (isAngle(c) ? tr("deg") : tr("mm")) : QString();
        }
    }
    if (role == Qt::ToolTipRole) {
        if (index.column() == Constrained || index.column() == Fixed)  // the whole name, elided in the cell
            return geometryText(index.column() == Constrained ? c.constrained : c.fixed);
        QString tip = QString::fromStdString(describe(c));
        if (isScrew(c)) tip += "\n" + tr("A screw: the turn and the advance along the axis are coupled by the lead.");
        if (!c.scalesWith.empty())
            tip += "\n" + tr("The range is a share of the height of %1/%2 (%3 mm): it scales with a taller or shorter object.")
                               .arg(QString::fromStdString(c.fixed.body), QString::fromStdString(c.scalesWith))
                               .arg(QLocale().toString(1000 * c.scaleHeight, 'f', 1));
        return tip;
    }
    if (role == Qt::FontRole && (index.column() == Constrained || index.column() == Fixed)) {
        QFont f;
        f.setItalic((index.column() == Constrained ? c.constrained : c.fixed).derived);
        return f;
    }
    if (role == Qt::ForegroundRole && (index.column() == Constrained || index.column() == Fixed)) {
        const GeometryRef& g = index.column() == Constrained ? c.constrained : c.fixed;
        if (g.derived) return QColor(200, 150, 60);
    }
    return {};
}

Qt::ItemFlags ConstraintTableModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (!index.isValid() || !mDoc.skill()) return f;
    const Constraint& c = mDoc.skill()->constraints[size_t(index.row())];
    if ((index.column() == Minimum || index.column() == Maximum) && (c.hasValue || isScrew(c))) f |= Qt::ItemIsEditable;
    return f;
}

bool ConstraintTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable)) return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        emit editRejected(tr("Not a number: %1").arg(value.toString()));
        return false;
    }
    const Constraint& c = mDoc.skill()->constraints[size_t(index.row())];
    if (isScrew(c)) {
        if (v == 0) {
            emit editRejected(tr("A screw needs a lead other than 0 mm per turn"));
            return false;
        }
        Constraint screw = c;
        screw.lead = v / 1000;
        return replaceConstraint(index.row(), screw, false);
    }
    const double k = unitScale(c);
    double lo = c.min * k, hi = c.max * k;
    if (c.min == c.max) lo = hi = v;  // a single value: editing either end sets it
    else if (index.column() == Minimum) lo = v;
    else hi = v;
    return setRange(index.row(), lo, hi, false);
}

bool ConstraintTableModel::setRange(int row, double lo, double hi, bool merge)
{
    auto skill = mDoc.skill();
    if (!skill || row < 0 || row >= int(skill->constraints.size())) return false;
    Constraint c = skill->constraints[size_t(row)];
    const double k = unitScale(c);
    c.min = lo / k;
    c.max = hi / k;
    return replaceConstraint(row, c, merge);
}

bool ConstraintTableModel::replaceConstraint(int row, const Constraint& c, bool merge)
{
    const QString refused = pushConstraintEdit(mDoc, size_t(row), c, merge ? row : -1);
    if (!refused.isEmpty()) emit editRejected(refused);
    return refused.isEmpty();
}

} // namespace nss::gui
