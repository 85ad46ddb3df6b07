#include "panels/fit_panel.h"

#include "document/project_document.h"
#include "panels/candidate_plot.h"
#include "undo/document_commands.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace nss::gui {

FitPanel::FitPanel(ProjectDocument& doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    auto* form = new QFormLayout;
    mFixed = new QComboBox;
    mConstrained = new QComboBox;
    for (auto* box : {mFixed, mConstrained}) box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    mTranslation = new QDoubleSpinBox;
    mTranslation->setRange(0.1, 200);
    mTranslation->setDecimals(1);
    mTranslation->setSuffix(tr(" mm"));
    mRotation = new QDoubleSpinBox;
    mRotation->setRange(0.1, 90);
    mRotation->setDecimals(1);
    mRotation->setSuffix(tr(" °"));
    mInliers = new QDoubleSpinBox;
    mInliers->setRange(1, 100);
    mInliers->setDecimals(0);
    mInliers->setSuffix(tr(" %"));
    form->addRow(tr("Fixed frame"), mFixed);
    form->addRow(tr("Constrained frame"), mConstrained);
    form->addRow(tr("Position error"), mTranslation);
    form->addRow(tr("Rotation error"), mRotation);
    form->addRow(tr("Explained poses"), mInliers);
    mFit = new QPushButton(tr("Fit"));
    mFit->setToolTip(tr("Fit every candidate model to the relative poses and choose one (Ctrl+F)"));
    mSummary = new QLabel;
    mSummary->setWordWrap(true);
    mTable = new QTableWidget(0, 5);
    mTable->setHorizontalHeaderLabels({tr("Model"), tr("DoF"), tr("Explained"), tr("RMS mm"), tr("RMS °")});
    mTable->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    mTable->verticalHeader()->hide();
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mPlot = new CandidatePlot;
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(mFit);
    layout->addWidget(mSummary);
    layout->addWidget(mPlot);
    layout->addWidget(mTable, 1);

    connect(mFit, &QPushButton::clicked, this, &FitPanel::fitRequested);
    connect(mFixed, QOverload<int>::of(&QComboBox::activated), this, &FitPanel::framesEdited);
    connect(mConstrained, QOverload<int>::of(&QComboBox::activated), this, &FitPanel::framesEdited);
    for (auto* box : {mTranslation, mRotation, mInliers})
        connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &FitPanel::thresholdsEdited);
    connect(&mDoc, &ProjectDocument::takesChanged, this, &FitPanel::refreshChoices);
    connect(&mDoc, &ProjectDocument::objectsChanged, this, &FitPanel::refreshChoices);
    connect(&mDoc, &ProjectDocument::framesChanged, this, &FitPanel::refreshChoices);
    connect(&mDoc, &ProjectDocument::thresholdsChanged, this, &FitPanel::refreshThresholds);
    connect(&mDoc, &ProjectDocument::skillChanged, this, &FitPanel::refreshCandidates);
    refreshChoices();
    refreshThresholds();
    refreshCandidates();
}

void FitPanel::refreshChoices()
{
    mUpdating = true;
    const QStringList choices = mDoc.frameChoices();
    for (auto [box, value] : {std::pair{mFixed, mDoc.fixedFrame()}, std::pair{mConstrained, mDoc.constrainedFrame()}}) {
        box->clear();
        box->addItems(choices);
        if (!value.isEmpty() && !choices.contains(value)) box->addItem(value);
        box->setCurrentIndex(value.isEmpty() ? -1 : box->findText(value));
    }
    mFit->setEnabled(!mDoc.takes().empty());
    mUpdating = false;
}

void FitPanel::refreshThresholds()
{
    mUpdating = true;
    const Thresholds t = mDoc.thresholds();
    mTranslation->setValue(t.translationMm);
    mRotation->setValue(t.rotationDeg);
    mInliers->setValue(100 * t.minInliers);
    mUpdating = false;
}

void FitPanel::framesEdited()
{
    if (mUpdating) return;
    if (mFixed->currentText() == mDoc.fixedFrame() && mConstrained->currentText() == mDoc.constrainedFrame()) return;
    mDoc.undoStack()->push(setFramesCommand(mDoc, mFixed->currentText(), mConstrained->currentText()));
}

void FitPanel::thresholdsEdited()
{
    if (mUpdating) return;
    Thresholds t{mTranslation->value(), mRotation->value(), mInliers->value() / 100};
    if (t == mDoc.thresholds()) return;
    mDoc.undoStack()->push(setThresholdsCommand(mDoc, t));
    emit thresholdsEditedByUser();
}

void FitPanel::refreshCandidates()
{
    auto skill = mDoc.skill();
    mTable->setRowCount(0);
    std::vector<CandidatePlot::Bar> bars;
    if (!skill || !skill->fit) {
        mSummary->setText(skill ? tr("Skill loaded from a file: fit again to see the candidates.") : QString());
        mPlot->setBars({}, mDoc.thresholds().minInliers);
        return;
    }
    const auto& sel = skill->fit->selection;
    mTable->setRowCount(int(sel.candidates.size()));
    for (size_t i = 0; i < sel.candidates.size(); ++i) {
        const CandidateFit& c = sel.candidates[i];
        const bool chosen = int(i) == sel.chosen;
        const QString name = QString::fromStdString(c.model->name());
        const QStringList cells = {name, QString::number(c.model->dof()),
                                   QString::number(100 * c.inlierFraction, 'f', 1) + "%",
                                   QString::number(1000 * c.rmsTranslation, 'f', 2),
                                   QString::number(c.rmsRotation * 180 / M_PI, 'f', 2)};
        for (int k = 0; k < cells.size(); ++k) {
            auto* item = new QTableWidgetItem(cells[k]);
            if (chosen) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
                item->setBackground(QColor(70, 140, 255, 90));
            } else if (!c.accepted) {
                item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
            }
            mTable->setItem(int(i), k, item);
        }
        bars.push_back({name, c.model->dof(), c.inlierFraction, c.accepted, chosen});
    }
    mPlot->setBars(std::move(bars), mDoc.thresholds().minInliers);
    const CandidateFit* best = sel.best();
    mSummary->setText(best ? tr("%1 (%2 DoF): %3% of %4 poses within the limits")
                                 .arg(QString::fromStdString(best->model->name()))
                                 .arg(best->model->dof())
                                 .arg(100 * best->inlierFraction, 0, 'f', 1)
                                 .arg(skill->fit->used.size())
                           : tr("No model explains enough poses: raise the error limits or lower the explained share."));
    if (sel.chosen >= 0) mTable->scrollToItem(mTable->item(sel.chosen, 0));
}

} // namespace nss::gui
