#pragma once
// Finds the texts a window shows cut off: buttons, labels, tabs, combo boxes, dock titles and table or
// tree cells narrower than their text, where no tooltip gives the whole text. For the readability test
// (issue 24: nothing cut at 1024x700 and 1600x1000 in English, German and Chinese).
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QStringList>
#include <QStyle>
#include <QTabBar>
#include <QTreeView>

namespace nss::gui::testing {

inline bool shown(const QWidget* w) { return w->isVisible() && w->width() > 0 && w->height() > 0; }

// What is cut in `root`, one line each ("QPushButton 'Detec…'"), empty when nothing is.
inline QStringList cutTexts(QWidget* root)
{
    QStringList cut;
    auto say = [&](const QWidget* w, const QString& text, int has, int needs) {
        cut << QStringLiteral("%1 %2 '%3': %4 px of %5").arg(QString::fromLatin1(w->metaObject()->className()),
                                                              w->objectName(), text).arg(has).arg(needs);
    };
    for (QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
        if (!shown(b) || b->text().isEmpty() || qobject_cast<QTabBar*>(b->parentWidget())) continue;
        if (b->width() < b->sizeHint().width() && b->toolTip().isEmpty()) say(b, b->text(), b->width(), b->sizeHint().width());
        else if (b->width() < b->minimumSizeHint().width()) say(b, b->text(), b->width(), b->minimumSizeHint().width());
    }
    // Texts a dock's scroll area cuts at its right edge (reading them takes scrolling sideways: a panel
    // wider than its dock). Scrolling down a long panel is fine; a button cut in half is not.
    for (QScrollArea* area : root->findChildren<QScrollArea*>()) {
        if (!shown(area) || !area->widget()) continue;
        const QRect view = area->viewport()->rect();
        for (QWidget* w : area->widget()->findChildren<QWidget*>()) {
            if (!shown(w)) continue;
            QString text;
            if (auto* b = qobject_cast<QAbstractButton*>(w)) text = b->text();
            else if (auto* l = qobject_cast<QLabel*>(w)) text = l->text();
            else if (auto* c = qobject_cast<QComboBox*>(w)) text = c->currentText();
            if (text.isEmpty()) continue;
            const QRect at(w->mapTo(area->viewport(), QPoint(0, 0)), w->size());
            if (at.intersects(view) && at.right() > view.right() + 1)
                say(w, text, view.right() - at.left(), at.width());
        }
    }
    for (QLabel* l : root->findChildren<QLabel*>()) {
        if (!shown(l) || l->wordWrap() || l->text().isEmpty() || !l->pixmap(Qt::ReturnByValue).isNull()) continue;
        const int needs = l->fontMetrics().horizontalAdvance(l->text().section(QLatin1Char('\n'), 0, 0)) + 2 * l->margin();
        if (!l->text().contains(QLatin1Char('<')) && l->contentsRect().width() < needs && l->toolTip().isEmpty())
            say(l, l->text(), l->contentsRect().width(), needs);
    }
    for (QTabBar* t : root->findChildren<QTabBar*>()) {
        if (!shown(t)) continue;
        for (int i = 0; i < t->count(); ++i) {
            const int needs = t->fontMetrics().horizontalAdvance(QString(t->tabText(i)).remove(QLatin1Char('&'))) +
                              t->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, t);
            // A tab's tooltip is its title (QMainWindow sets it): a cut tab title counts all the same.
            if (t->tabRect(i).width() < needs) say(t, t->tabText(i), t->tabRect(i).width(), needs);
        }
    }
    for (QComboBox* c : root->findChildren<QComboBox*>()) {
        if (!shown(c) || c->currentText().isEmpty()) continue;
        const int needs = c->fontMetrics().horizontalAdvance(c->currentText()) + 28;  // the arrow and frame
        if (c->width() < needs && c->itemData(c->currentIndex(), Qt::ToolTipRole).isNull() && c->toolTip().isEmpty())
            say(c, c->currentText(), c->width(), needs);
    }
    for (QDockWidget* d : root->findChildren<QDockWidget*>()) {
        if (!shown(d) || d->isFloating()) continue;
        const int needs = d->fontMetrics().horizontalAdvance(d->windowTitle()) + 50;  // the float and close buttons
        if (d->width() < needs && !qobject_cast<QTabBar*>(d->parentWidget())) {
            // Tabified docks show their titles in the tab bar (checked above), not in the title bar.
            bool tabbed = false;
            for (QTabBar* t : root->findChildren<QTabBar*>())
                for (int i = 0; i < t->count(); ++i) tabbed = tabbed || t->tabText(i) == d->windowTitle();
            if (!tabbed) say(d, d->windowTitle(), d->width(), needs);
        }
    }
    for (QAbstractItemView* v : root->findChildren<QAbstractItemView*>()) {
        if (!shown(v) || !v->model() || qobject_cast<QComboBox*>(v->parentWidget())) continue;
        QAbstractItemModel* m = v->model();
        const QRect area = v->viewport()->rect();
        // Visible cells (the first levels of a tree): their text against their rectangle.
        std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
            for (int r = 0; r < m->rowCount(parent); ++r)
                for (int c = 0; c < m->columnCount(parent); ++c) {
                    const QModelIndex i = m->index(r, c, parent);
                    const QRect rect = v->visualRect(i);
                    if (!rect.isValid() || !area.intersects(rect)) continue;
                    const QString text = i.data(Qt::DisplayRole).toString();
                    if (text.isEmpty() || !i.data(Qt::ToolTipRole).toString().isEmpty()) continue;
                    const int needs = v->fontMetrics().horizontalAdvance(text) + 8;
                    // A cell is cut where its column ends before its text does (the last column may scroll).
                    const int visible = std::min(rect.right(), area.right()) - rect.left();
                    if (visible < needs - 1 && rect.width() < needs - 1) say(v, text, rect.width(), needs);
                    if (auto* tree = qobject_cast<QTreeView*>(v); tree && c == 0 && tree->isExpanded(i)) visit(i);
                }
        };
        visit(QModelIndex());
        if (auto* header = v->findChild<QHeaderView*>(); header && header->isVisible() && header->orientation() == Qt::Horizontal)
                for (int c = 0; c < header->count(); ++c) {
                    const QString text = m->headerData(c, Qt::Horizontal).toString();
                    const int needs = header->fontMetrics().horizontalAdvance(text) + 16;
                    if (!header->isSectionHidden(c) && header->sectionSize(c) < needs && m->headerData(c, Qt::Horizontal, Qt::ToolTipRole).isNull() &&
                        header->sectionViewportPosition(c) + needs < header->width())
                        say(header, text, header->sectionSize(c), needs);
                }
    }
    return cut;
}

} // namespace nss::gui::testing
