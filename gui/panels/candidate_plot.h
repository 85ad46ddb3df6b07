#pragma once
// A bar plot of every candidate model's share of explained poses against the required share: the
// operator sees at a glance why one model was chosen (DESIGN 2c). Its axis reads 0–100%, the bars are
// grouped by DoF (labelled under them), the chosen one is named above it, each bar says what it is
// under the cursor, and a click on one selects that candidate in the table.
#include <QWidget>

#include <vector>

namespace nss::gui {

class CandidatePlot : public QWidget
{
    Q_OBJECT
public:
    struct Bar
    {
        QString name;
        int dof = 0;
        double inlierShare = 0;  // 0..1
        bool accepted = false, chosen = false;
    };
    explicit CandidatePlot(QWidget* parent = nullptr);
    void setBars(std::vector<Bar> bars, double requiredShare);
    const std::vector<Bar>& bars() const { return mBars; }
    QSize sizeHint() const override { return {320, 220}; }
    // The bar under a widget point, -1 for none; and what its tooltip says.
    int barAt(const QPointF& at) const;
    QString describe(int bar) const;

signals:
    void barClicked(int bar);

protected:
    void paintEvent(QPaintEvent*) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    bool event(QEvent* e) override;  // tooltips

private:
    std::vector<Bar> mBars;
    double mRequired = 0.8;
    QRectF plotArea() const;
    QRectF barRect(size_t i) const;
};

} // namespace nss::gui
