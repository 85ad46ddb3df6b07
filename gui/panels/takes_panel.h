#pragma once
// The takes and objects of the session: each take's bodies (with the share of frames tracked; those
// built from markers said so) and markers, and the objects bound to bodies. Double-clicking a body makes it the constrained frame,
// Ctrl+double-click the fixed one. Select three or more markers to make a rigid body of them.
#include <QTreeWidget>

namespace nss::gui {

class ProjectDocument;

class TakesPanel : public QTreeWidget
{
    Q_OBJECT
public:
    explicit TakesPanel(ProjectDocument& doc, QWidget* parent = nullptr);
    void selectBody(const QString& body);
    // The names of the selected markers (of the first take's list).
    QStringList selectedMarkers() const;
    // Selects a marker of the first take's list (picked in the 3D view); `add` keeps the others selected,
    // a second add of the same marker deselects it. Returns the markers now selected.
    QStringList selectMarker(const QString& marker, bool add);

signals:
    // Make a rigid body of these markers (the context menu on three or more selected markers).
    void markerBodyRequested(const QStringList& markers);

protected:
    void contextMenuEvent(QContextMenuEvent* e) override;

private:
    ProjectDocument& mDoc;
    void refresh();
};

} // namespace nss::gui
