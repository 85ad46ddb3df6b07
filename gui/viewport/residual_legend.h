#pragma once
// The key to the demonstrated poses' colours in the 3D view: green on the nullspace, red at the fit's
// threshold (and beyond), with the thresholds in millimetres and degrees. Shown while a skill is.
#include <QWidget>

namespace nss::gui {

class ResidualLegend : public QWidget
{
    Q_OBJECT
public:
    explicit ResidualLegend(QWidget* parent = nullptr);
    void setThresholds(double translationMm, double rotationDeg);
    QString text() const;  // what it says, for tests and screen readers

protected:
    void paintEvent(QPaintEvent*) override;

private:
    double mMm = 8, mDeg = 5;
};

} // namespace nss::gui
