#include "panels/demonstrations_panel.h"
#include "panels/locale_text.h"

#include "document/project_document.h"
#include "undo/document_commands.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace nss::gui {
namespace {

enum Column { TakeColumn, FirstColumn, LastColumn, LengthColumn, ConfidenceColumn, ColumnCount };

QTableWidgetItem* readOnly(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

} // namespace

DemonstrationsPanel::DemonstrationsPanel(ProjectDocument& doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    mTable = new QTableWidget(0, ColumnCount);
    mTable->setHorizontalHeaderLabels({tr("Take"), tr("First"), tr("Last"), tr("Length"), tr("Sure")});
    mTable->horizontalHeaderItem(FirstColumn)->setToolTip(tr("First frame"));
    mTable->horizontalHeaderItem(LastColumn)->setToolTip(tr("Last frame"));
    mTable->horizontalHeaderItem(ConfidenceColumn)->setToolTip(tr("Confidence of the detection (0-1)"));
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->horizontalHeader()->setStretchLastSection(true);
    mTable->verticalHeader()->hide();
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mTable->setToolTip(tr("Type a frame number to move a demonstration's edge"));
    connect(mTable, &QTableWidget::cellChanged, this, &DemonstrationsPanel::cellEdited);

    auto* add = new QPushButton(tr("Add"));
    add->setToolTip(tr("Add a demonstration of one second at the playhead"));
    connect(add, &QPushButton::clicked, this, &DemonstrationsPanel::addRange);
    auto* remove = new QPushButton(tr("Remove"));
    connect(remove, &QPushButton::clicked, this, &DemonstrationsPanel::removeSelected);
    auto* detect = new QPushButton(tr("Detect"));
    detect->setToolTip(tr("Find the demonstrations in the takes (holds, or the stretch a low-DoF model explains)"));
    connect(detect, &QPushButton::clicked, this, &DemonstrationsPanel::detectRequested);
    // Detect, the panel's main action, on a row of its own: the row of three did not fit a narrow dock.
    auto* buttons = new QVBoxLayout;
    auto* editRow = new QHBoxLayout;
    editRow->addWidget(add);
    editRow->addWidget(remove);
    buttons->addWidget(detect);
    buttons->addLayout(editRow);

    mRanges = new QLineEdit;
    mRanges->setPlaceholderText(tr("e.g. 120-190, 420-488, 2:35-97"));
    mRanges->setToolTip(tr("Frame ranges as the command line's --frames takes them (2:A-B for the second take); "
                           "Enter replaces the demonstrations"));
    connect(mRanges, &QLineEdit::returnPressed, this, [this] { applyRanges(mRanges->text()); });
    mMinHold = new QDoubleSpinBox;
    mMinHold->setRange(0.02, 10);
    mMinHold->setDecimals(2);
    mMinHold->setSingleStep(0.05);
    mMinHold->setSuffix(tr(" s"));
    mMinHold->setKeyboardTracking(false);
    mMinHold->setToolTip(tr("Detection: the shortest hold that counts as a demonstration"));
    mMinHold->setValue(mDoc.thresholds().minHoldS);
    connect(mMinHold, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        if (mRefreshing) return;
        Thresholds t = mDoc.thresholds();
        t.minHoldS = v;
        if (t != mDoc.thresholds()) emit thresholdsRequested(t);
    });
    auto* form = new QFormLayout;
    form->addRow(tr("Frames:"), mRanges);
    form->addRow(tr("Shortest hold:"), mMinHold);

    mMessage = new QLabel;
    mMessage->setWordWrap(true);
    mMessage->setTextInteractionFlags(Qt::TextSelectableByMouse);

    // The holds the detection did not take, and why; double-click or Take In makes one a demonstration.
    mLeftOutTitle = new QLabel;
    mLeftOutTitle->setWordWrap(true);
    mLeftOut = new QTableWidget(0, 4);
    mLeftOut->setHorizontalHeaderLabels({tr("Take"), tr("First"), tr("Last"), tr("Why left out")});
    mLeftOut->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mLeftOut->horizontalHeader()->setStretchLastSection(true);
    mLeftOut->verticalHeader()->hide();
    mLeftOut->setSelectionBehavior(QAbstractItemView::SelectRows);
    mLeftOut->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mLeftOut->setToolTip(tr("Holds the detection did not take as demonstrations; double-click one to take it in"));
    connect(mLeftOut, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        mLeftOut->selectRow(row);
        takeInSelected();
    });
    mTakeIn = new QPushButton(tr("Take In"));
    mTakeIn->setToolTip(tr("Make the selected holds demonstrations"));
    connect(mTakeIn, &QPushButton::clicked, this, &DemonstrationsPanel::takeInSelected);
    auto* leftOutButtons = new QHBoxLayout;
    leftOutButtons->addWidget(mLeftOutTitle, 1);
    leftOutButtons->addWidget(mTakeIn);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(mTable, 2);
    layout->addLayout(buttons);
    layout->addLayout(leftOutButtons);
    layout->addWidget(mLeftOut, 1);
    layout->addLayout(form);
    layout->addWidget(mMessage);
    for (auto sig : {&ProjectDocument::segmentsChanged, &ProjectDocument::takesChanged, &ProjectDocument::skillChanged,
                     &ProjectDocument::thresholdsChanged})
        connect(&mDoc, sig, this, &DemonstrationsPanel::refresh);
    refresh();
}

void DemonstrationsPanel::refresh()
{
    mRefreshing = true;
    const auto& segs = mDoc.segments();
    // Confidences of a detection (Detect, or a fit without demonstrations) whose ranges these still are.
    auto sameRanges = [&segs](const std::vector<FrameRange>& o) {
        if (o.size() != segs.size()) return false;
        for (size_t i = 0; i < segs.size(); ++i)
            if (o[i].take != segs[i].take || o[i].first != segs[i].first || o[i].last != segs[i].last) return false;
        return true;
    };
    std::vector<double> confidence;
    if (auto s = mDoc.skill(); s && s->fit && s->fit->segmentMode != "given" && sameRanges(s->fit->segments))
        confidence = s->fit->detection.confidence;
    else if (sameRanges(mDetection.ranges))
        confidence = mDetection.confidence;
    mTable->setRowCount(int(segs.size()));
    mTable->setColumnHidden(TakeColumn, mDoc.takes().size() < 2 && std::all_of(segs.begin(), segs.end(), [](const FrameRange& r) {
                                            return r.take == 0;
                                        }));
    for (size_t i = 0; i < segs.size(); ++i) {
        const FrameRange& r = segs[i];
        const int row = int(i);
        auto* take = new QTableWidgetItem(QString::number(r.take + 1));
        if (mDoc.takes().size() < 2) take->setFlags(take->flags() & ~Qt::ItemIsEditable);
        mTable->setItem(row, TakeColumn, take);
        mTable->setItem(row, FirstColumn, new QTableWidgetItem(QString::number(r.first)));
        mTable->setItem(row, LastColumn, new QTableWidgetItem(QString::number(r.last)));
        const double rate = r.take < int(mDoc.takes().size()) ? mDoc.takes()[size_t(r.take)].recording->frameRate : 0;
        const int64_t n = r.last - r.first + 1;
        auto* length = readOnly(rate > 0 ? tr("%1 s").arg(decimal(double(n) / rate, 2)) : tr("%1 frames").arg(n));
        length->setToolTip(tr("%1 frames").arg(n));
        mTable->setItem(row, LengthColumn, length);
        mTable->setItem(row, ConfidenceColumn,
                        readOnly(i < confidence.size() ? decimal(confidence[i], 2) : QStringLiteral("–")));
    }
    mMinHold->setValue(mDoc.thresholds().minHoldS);
    refreshLeftOut();
    mRefreshing = false;
}

void DemonstrationsPanel::refreshLeftOut()
{
    // The detection's left-out holds that are not demonstrations now (one taken in is not listed).
    mShownLeftOut.clear();
    for (const LeftOutHold& h : mDoc.leftOut()) {
        bool in = false;
        for (const FrameRange& r : mDoc.segments()) in |= r.take == h.range.take && r.first <= h.range.last && h.range.first <= r.last;
        if (!in) mShownLeftOut.push_back(h);
    }
    mLeftOut->setRowCount(int(mShownLeftOut.size()));
    mLeftOut->setColumnHidden(0, mDoc.takes().size() < 2);
    for (size_t i = 0; i < mShownLeftOut.size(); ++i) {
        const LeftOutHold& h = mShownLeftOut[i];
        const int row = int(i);
        mLeftOut->setItem(row, 0, readOnly(QString::number(h.range.take + 1)));
        mLeftOut->setItem(row, 1, readOnly(QString::number(h.range.first)));
        mLeftOut->setItem(row, 2, readOnly(QString::number(h.range.last)));
        auto* why = readOnly(QString::fromStdString(h.why));
        why->setToolTip(why->text());
        mLeftOut->setItem(row, 3, why);
    }
    mLeftOutTitle->setText(mShownLeftOut.empty() ? tr("Left out: none") : tr("Left out: %n hold(s)", nullptr, int(mShownLeftOut.size())));
    // Nothing left out: the title says so, and the list takes no room.
    mLeftOut->setVisible(!mShownLeftOut.empty());
    mTakeIn->setVisible(!mShownLeftOut.empty());
}

void DemonstrationsPanel::takeInSelected()
{
    std::set<int> rows;
    for (const auto& index : mLeftOut->selectionModel()->selectedRows()) rows.insert(index.row());
    if (rows.empty() && mLeftOut->currentRow() >= 0) rows.insert(mLeftOut->currentRow());
    if (rows.empty()) return;
    std::vector<FrameRange> segs = mDoc.segments();
    for (int row : rows)
        if (row >= 0 && size_t(row) < mShownLeftOut.size()) segs.push_back(mShownLeftOut[size_t(row)].range);
    push(std::move(segs), rows.size() == 1 ? tr("Take In Hold") : tr("Take In Holds"));
}

void DemonstrationsPanel::setDetection(const Segmentation& detection)
{
    mDetection = detection;
    mMessage->setText(tr("Detected: %1").arg(QString::fromStdString(detection.seen)));
    refresh();
}

bool DemonstrationsPanel::push(std::vector<FrameRange> segments, const QString& text, const std::vector<LeftOutHold>* leftOut)
{
    for (const auto& r : segments) {
        if (r.take < 0 || r.take >= int(mDoc.takes().size())) {
            mMessage->setText(tr("There is no take %1 (the project has %2).").arg(r.take + 1).arg(mDoc.takes().size()));
            return false;
        }
        const Recording& rec = *mDoc.takes()[size_t(r.take)].recording;
        if (r.first > r.last) {
            mMessage->setText(tr("The first frame (%1) comes after the last (%2).").arg(r.first).arg(r.last));
            return false;
        }
        if (rec.frames.empty() || r.first < rec.frames.front() || r.last > rec.frames.back()) {
            mMessage->setText(tr("Frames %1-%2 are not all in take %3 (frames %4-%5).")
                                  .arg(r.first).arg(r.last).arg(r.take + 1)
                                  .arg(rec.frames.empty() ? 0 : rec.frames.front())
                                  .arg(rec.frames.empty() ? 0 : rec.frames.back()));
            return false;
        }
    }
    std::sort(segments.begin(), segments.end(), [](const FrameRange& a, const FrameRange& b) {
        return a.take != b.take ? a.take < b.take : a.first < b.first;
    });
    mMessage->clear();
    mDoc.undoStack()->push(leftOut ? setDemonstrationsCommand(mDoc, std::move(segments), *leftOut, text)
                                   : setSegmentsCommand(mDoc, std::move(segments), text));
    return true;
}

bool DemonstrationsPanel::applyRanges(const QString& text)
{
    std::vector<FrameRange> segments;
    try {
        QString compact = text;
        compact.remove(QRegularExpression(QStringLiteral("\\s")));  // "A-B, C-D" as pasted from a note
        segments = parseFrameRanges(compact.toStdString());
    } catch (const std::exception& e) {
        mMessage->setText(tr("Not frame ranges: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    if (!push(std::move(segments), tr("Type Demonstrations"))) return false;
    mRanges->clear();
    return true;
}

void DemonstrationsPanel::addRange()
{
    if (mDoc.takes().empty()) return;
    if (mDoc.takes().front().recording->frames.empty()) return;
    std::vector<FrameRange> segs = mDoc.segments();
    segs.push_back(mDoc.secondAround(mDoc.currentRow()));
    push(std::move(segs), tr("Add Demonstration"));
}

void DemonstrationsPanel::removeSelected()
{
    std::set<int> rows;
    for (const auto& index : mTable->selectionModel()->selectedRows()) rows.insert(index.row());
    if (rows.empty() && mTable->currentRow() >= 0) rows.insert(mTable->currentRow());
    if (rows.empty()) return;
    std::vector<FrameRange> segs;
    std::vector<LeftOutHold> out = mDoc.leftOut();
    for (size_t i = 0; i < mDoc.segments().size(); ++i) {
        if (!rows.count(int(i))) segs.push_back(mDoc.segments()[i]);
        else if (std::none_of(out.begin(), out.end(), [&](const LeftOutHold& h) {
                     const FrameRange& r = mDoc.segments()[i];
                     return h.range.take == r.take && h.range.first == r.first && h.range.last == r.last;
                 }))
            out.push_back({mDoc.segments()[i], tr("taken out by hand").toStdString()});
    }
    // Listed as left out, so that one click takes it back in; undoing the removal undoes both.
    push(std::move(segs), tr("Remove Demonstration"), &out);
}

void DemonstrationsPanel::cellEdited(int row, int column)
{
    if (mRefreshing || row < 0 || size_t(row) >= mDoc.segments().size()) return;
    bool ok = false;
    const qlonglong v = mTable->item(row, column)->text().trimmed().toLongLong(&ok);
    std::vector<FrameRange> segs = mDoc.segments();
    FrameRange& r = segs[size_t(row)];
    if (!ok) {
        mMessage->setText(tr("'%1' is not a frame number.").arg(mTable->item(row, column)->text()));
        return refresh();
    }
    if (column == TakeColumn) r.take = int(v) - 1;
    else if (column == FirstColumn) r.first = v;
    else if (column == LastColumn) r.last = v;
    else return;
    if (!push(std::move(segs), tr("Edit Demonstration"))) refresh();
}

} // namespace nss::gui
