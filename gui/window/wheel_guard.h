#pragma once
// Keeps the mouse wheel for scrolling: a spin box, combo box or slider takes the wheel only once it has
// the keyboard focus (a click or Tab), so scrolling a dock over them scrolls the dock instead of
// changing thresholds and pose counts on the way.
#include <QObject>

namespace nss::gui {

// Installs the guard on the application once (every widget, also those made later).
void guardTheWheel();

} // namespace nss::gui
