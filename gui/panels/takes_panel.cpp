#include "panels/takes_panel.h"
#include "panels/locale_text.h"

#include "document/project_document.h"
#include "undo/document_commands.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QMenu>
#include <QFileInfo>
#include <QHeaderView>

namespace nss::gui {

TakesPanel::TakesPanel(ProjectDocument& doc, QWidget* parent) : QTreeWidget(parent), mDoc(doc)
{
    setColumnCount(2);
    setHeaderLabels({tr("Item"), tr("Tracked")});
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    connect(&mDoc, &ProjectDocument::takesChanged, this, &TakesPanel::refresh);
    connect(&mDoc, &ProjectDocument::objectsChanged, this, &TakesPanel::refresh);
    connect(this, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        const QString body = item->data(0, Qt::UserRole).toString();
        if (body.isEmpty()) return;
        const bool fixed = QApplication::keyboardModifiers() & Qt::ControlModifier;
        mDoc.undoStack()->push(setFramesCommand(mDoc, fixed ? body : mDoc.fixedFrame(), fixed ? mDoc.constrainedFrame() : body));
    });
    refresh();
}

void TakesPanel::refresh()
{
    clear();
    for (const auto& t : mDoc.takes()) {
        const Recording& rec = *t.recording;
        auto* take = new QTreeWidgetItem(this, {QFileInfo(t.path).fileName(),
                                                tr("%1 frames, %2 Hz").arg(rec.frameCount()).arg(rec.frameRate)});
        take->setToolTip(0, t.path);
        for (const auto& b : rec.bodies) {
            size_t valid = 0;
            for (size_t i = 0; i < rec.frameCount(); ++i) valid += b.valid(i);
            const double share = rec.frameCount() ? 100.0 * double(valid) / double(rec.frameCount()) : 0;
            QString name = QString::fromStdString(b.name);
            if (t.file && !t.file->body(b.name)) name += tr("  (built from markers)");
            else if (t.file && b.id == "markers") name += tr("  (built from markers, in place of the file's)");
            if (const ObjectDef* o = mDoc.objects() ? mDoc.objects()->objectForBody(b.name) : nullptr)
                name += QStringLiteral("  [%1]").arg(QString::fromStdString(o->name));
            auto* item = new QTreeWidgetItem(take, {name, percent(share / 100, 1)});
            item->setData(0, Qt::UserRole, QString::fromStdString(b.name));
        }
        if (!rec.markers.empty()) {
            auto* markers = new QTreeWidgetItem(take, {tr("%n marker(s)", "", int(rec.markers.size())), QString()});
            for (const auto& m : rec.markers) {
                size_t valid = 0;
                for (size_t i = 0; i < rec.frameCount(); ++i) valid += m.valid(i);
                const double share = rec.frameCount() ? 100.0 * double(valid) / double(rec.frameCount()) : 0;
                auto* item = new QTreeWidgetItem(markers, {QString::fromStdString(m.name), percent(share / 100, 1)});
                item->setData(0, Qt::UserRole + 1, QString::fromStdString(m.name));
            }
        }
        take->setExpanded(true);
    }
    if (const ObjectLibrary* lib = mDoc.objects()) {
        auto* objects = new QTreeWidgetItem(this, {QFileInfo(mDoc.objectsPath()).fileName(), tr("objects")});
        for (const auto& o : lib->objects) {
            auto* item = new QTreeWidgetItem(objects, {QString::fromStdString(o.name), QString::fromStdString(o.body)});
            for (const auto& g : o.geometries)
                new QTreeWidgetItem(item, {QString::fromStdString(g.name), QString::fromStdString(g.type)});
        }
        objects->setExpanded(true);
    }
    // Every cell says its whole text when the panel is too narrow for it.
    for (QTreeWidgetItemIterator it(this); *it; ++it)
        for (int c = 0; c < columnCount(); ++c)
            if ((*it)->toolTip(c).isEmpty() && !(*it)->text(c).isEmpty()) (*it)->setToolTip(c, (*it)->text(c));
}

QStringList TakesPanel::selectedMarkers() const
{
    QStringList out;
    for (const QTreeWidgetItem* item : selectedItems())
        if (const QString m = item->data(0, Qt::UserRole + 1).toString(); !m.isEmpty() && !out.contains(m)) out << m;
    return out;
}

void TakesPanel::contextMenuEvent(QContextMenuEvent* e)
{
    const QStringList markers = selectedMarkers();
    QMenu menu(this);
    QAction* make = menu.addAction(tr("Make a Rigid Body of %n Marker(s)…", "", int(markers.size())));
    make->setEnabled(markers.size() >= 3);
    if (markers.size() < 3) make->setToolTip(tr("Select three or more markers (Ctrl+click)"));
    if (menu.exec(e->globalPos()) == make) emit markerBodyRequested(markers);
}

QStringList TakesPanel::selectMarker(const QString& marker, bool add)
{
    for (QTreeWidgetItemIterator it(this); *it; ++it)
        if ((*it)->data(0, Qt::UserRole + 1).toString() == marker) {
            if (!add) {
                setCurrentItem(*it);
            } else {
                (*it)->setSelected(!(*it)->isSelected());
                scrollToItem(*it);
            }
            break;
        }
    return selectedMarkers();
}

void TakesPanel::selectBody(const QString& body)
{
    for (QTreeWidgetItemIterator it(this); *it; ++it)
        if ((*it)->data(0, Qt::UserRole).toString() == body) {
            setCurrentItem(*it);
            return;
        }
}

} // namespace nss::gui
