#include "panels/constraint_panel.h"

#include "document/project_document.h"
#include "panels/constraint_table_model.h"

#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>

namespace nss::gui {

ConstraintPanel::ConstraintPanel(ProjectDocument& doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    mModel = new ConstraintTableModel(doc, this);
    mView = new QTableView;
    mView->setModel(mModel);
    // Values sized to their contents and always in view; geometry names share the rest, elided in the
    // middle (the whole name in the tooltip).
    QHeaderView* header = mView->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Every column as wide as its text (the geometry names tell the rows apart): a narrow dock scrolls
    // sideways rather than cutting them.
    header->setStretchLastSection(true);
    mView->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    header->setMinimumSectionSize(40);
    mView->setTextElideMode(Qt::ElideMiddle);
    mView->setWordWrap(false);
    // An edit resets the model: the edited cell stays current and in view, the table where it was.
    connect(mModel, &QAbstractItemModel::modelAboutToBeReset, this, [this] {
        mKeep = {mView->currentIndex().row(), mView->currentIndex().column(), mView->horizontalScrollBar()->value(),
                 mView->verticalScrollBar()->value()};
    });
    connect(mModel, &QAbstractItemModel::modelReset, this, [this] {
        if (mKeep.row >= 0 && mKeep.row < mModel->rowCount()) mView->setCurrentIndex(mModel->index(mKeep.row, mKeep.column));
        mView->horizontalScrollBar()->setValue(mKeep.h);
        mView->verticalScrollBar()->setValue(mKeep.v);
        if (mView->currentIndex().isValid()) mView->scrollTo(mView->currentIndex());
    });
    mView->verticalHeader()->hide();
    mView->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
    mNotes = new QLabel;
    mNotes->setWordWrap(true);
    mMessage = new QLabel;
    mMessage->setWordWrap(true);
    mMessage->setStyleSheet(QStringLiteral("color: #e06040"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(mView, 1);
    layout->addWidget(mNotes);
    layout->addWidget(mMessage);
    connect(mModel, &ConstraintTableModel::editRejected, mMessage, &QLabel::setText);
    connect(&mDoc, &ProjectDocument::skillChanged, this, &ConstraintPanel::refreshNotes);
    refreshNotes();
}

QString ConstraintPanel::message() const { return mMessage->text(); }

void ConstraintPanel::refreshNotes()
{
    mMessage->clear();
    auto skill = mDoc.skill();
    QStringList lines;
    if (skill) {
        if (skill->fit)
            for (const auto& n : skill->fit->inferred.notes) lines << QString::fromStdString(n);
        for (const auto& r : skill->redundant) lines << tr("Redundant: %1").arg(QString::fromStdString(r));
        if (skill->nullspace)
            lines << tr("Nullspace: %1, %n DoF", "", skill->nullspace->dof()).arg(QString::fromStdString(skill->nullspace->name()));
    }
    mNotes->setText(lines.join('\n'));
}

} // namespace nss::gui
