#pragma once
// The takes and objects of the session: each take's bodies (with the share of frames tracked) and
// markers, and the objects bound to bodies. Double-clicking a body makes it the constrained frame,
// Ctrl+double-click the fixed one.
#include <QTreeWidget>

namespace nss::gui {

class ProjectDocument;

class TakesPanel : public QTreeWidget
{
    Q_OBJECT
public:
    explicit TakesPanel(ProjectDocument& doc, QWidget* parent = nullptr);
    void selectBody(const QString& body);

private:
    ProjectDocument& mDoc;
    void refresh();
};

} // namespace nss::gui
