#include "window/wheel_guard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QScrollBar>

namespace nss::gui {
namespace {

// A value widget the wheel would change (scroll bars scroll, which is what the wheel is for).
bool takesValuesByWheel(QObject* o)
{
    return qobject_cast<QAbstractSpinBox*>(o) || qobject_cast<QComboBox*>(o) ||
           (qobject_cast<QAbstractSlider*>(o) && !qobject_cast<QScrollBar*>(o));
}

class WheelGuard : public QObject
{
public:
    using QObject::QObject;
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Polish && takesValuesByWheel(watched)) {
            auto* w = static_cast<QWidget*>(watched);
            if (w->focusPolicy() == Qt::WheelFocus) w->setFocusPolicy(Qt::StrongFocus);  // the wheel gives no focus
        } else if (event->type() == QEvent::Wheel && takesValuesByWheel(watched) && !static_cast<QWidget*>(watched)->hasFocus()) {
            // Not for this widget: ignored, so QApplication hands the wheel to its parent (the scroll area).
            event->ignore();
            return true;
        }
        return false;
    }
};

} // namespace

void guardTheWheel()
{
    static WheelGuard* guard = nullptr;
    if (guard || !qApp) return;
    guard = new WheelGuard(qApp);
    qApp->installEventFilter(guard);
}

} // namespace nss::gui
