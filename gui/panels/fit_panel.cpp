#include "panels/fit_panel.h"
#include "panels/locale_text.h"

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
    // Typing "0.5" is one change when it is done (Enter or leaving the box), not three re-fits.
    for (auto* box : {mTranslation, mRotation, mInliers}) box->setKeyboardTracking(false);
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
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->horizontalHeader()->setStretchLastSection(true);
    mTable->verticalHeader()->hide();
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    // Six candidates in view, so that the chosen one is seen with its neighbours.
    mTable->setMinimumHeight(mTable->horizontalHeader()->sizeHint().height() + 6 * mTable->verticalHeader()->defaultSectionSize() + 4);
    mPlot = new CandidatePlot;
    connect(mPlot, &CandidatePlot::barClicked, this, [this](int bar) {
        if (bar < 0 || bar >= mTable->rowCount()) return;
        mTable->selectRow(bar);
        mTable->scrollToItem(mTable->item(bar, 0));
    });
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
    Thresholds t = mDoc.thresholds();
    t.translationMm = mTranslation->value();
    t.rotationDeg = mRotation->value();
    t.minInliers = mInliers->value() / 100;
    if (t == mDoc.thresholds()) return;
    emit thresholdsRequested(t);
}

namespace {

// One row of the candidate table, from a live fit or from a skill file's fit report.
struct CandidateRow
{
    QString name;
    int dof = 0;
    double inliers = 0, rmsT = 0, rmsR = 0;
    bool accepted = false;
};

std::vector<CandidateRow> rowsOf(const SkillState& skill, int& chosen)
{
    std::vector<CandidateRow> rows;
    chosen = -1;
    if (skill.fit) {
        const auto& sel = skill.fit->selection;
        for (const auto& c : sel.candidates)
            rows.push_back({QString::fromStdString(c.model->name()), c.model->dof(), c.inlierFraction, c.rmsTranslation,
                            c.rmsRotation, c.accepted});
        chosen = sel.chosen;
        return rows;
    }
    // A skill from a file: its report lists the candidates in selection order; the first accepted won.
    try {
        for (const auto& c : skill.fitReport.value("candidates", Json::array())) {
            rows.push_back({QString::fromStdString(c.at("model").get<std::string>()), c.at("dof").get<int>(),
                            c.at("inlier_fraction").get<double>(), c.at("rms_translation_m").get<double>(),
                            c.at("rms_rotation_rad").get<double>(), c.at("accepted").get<bool>()});
            if (chosen < 0 && rows.back().accepted) chosen = int(rows.size()) - 1;
        }
    } catch (const Json::exception&) {
        rows.clear();  // a report written by another tool: show no candidates rather than wrong ones
        chosen = -1;
    }
    return rows;
}

} // namespace

void FitPanel::refreshCandidates()
{
    auto skill = mDoc.skill();
    mTable->setRowCount(0);
    std::vector<CandidatePlot::Bar> bars;
    int chosen = -1;
    const std::vector<CandidateRow> rows = skill ? rowsOf(*skill, chosen) : std::vector<CandidateRow>{};
    if (rows.empty()) {
        mSummary->setText(skill ? tr("Skill loaded from a file: fit again to see the candidates.") : QString());
        mPlot->setBars({}, mDoc.thresholds().minInliers);
        return;
    }
    mTable->setRowCount(int(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i) {
        const CandidateRow& c = rows[i];
        const bool isChosen = int(i) == chosen;
        const QStringList cells = {c.name, QString::number(c.dof), percent(c.inliers, 1),
                                   decimal(1000 * c.rmsT, 2), decimal(c.rmsR * 180 / M_PI, 2)};
        for (int k = 0; k < cells.size(); ++k) {
            auto* item = new QTableWidgetItem(cells[k]);
            if (isChosen) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
                item->setBackground(QColor(70, 140, 255, 90));
            } else if (!c.accepted) {
                item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
            }
            mTable->setItem(int(i), k, item);
        }
        bars.push_back({c.name, c.dof, c.inliers, c.accepted, isChosen});
    }
    mPlot->setBars(std::move(bars), mDoc.thresholds().minInliers);
    const size_t poses = skill->fit ? skill->fit->used.size() : skill->fitReport.value("samples", size_t(0));
    mSummary->setText(chosen >= 0 ? tr("%1 (%2 DoF): %3 of %4 poses within the limits")
                                        .arg(rows[size_t(chosen)].name)
                                        .arg(rows[size_t(chosen)].dof)
                                        .arg(percent(rows[size_t(chosen)].inliers, 1))
                                        .arg(poses)
                                  : tr("No model explains enough poses: raise the error limits or lower the explained share."));
    if (chosen >= 0) mTable->scrollToItem(mTable->item(chosen, 0));
}

} // namespace nss::gui
