#pragma once
// A bar plot of every candidate model's share of explained poses against the required share: the
// operator sees at a glance why one model was chosen (DESIGN 2c).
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

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<Bar> mBars;
    double mRequired = 0.8;
};

} // namespace nss::gui
