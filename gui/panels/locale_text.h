#pragma once
// Numbers as the operator's language writes them (QLocale: "25,0" and "100,0%" in German), one place
// for every panel and message, so that no text mixes "25,0" with "100.0%".
#include <QLocale>
#include <QString>

namespace nss::gui {

inline QString decimal(double v, int digits) { return QLocale().toString(v, 'f', digits); }
// A share 0..1 as a percentage.
inline QString percent(double share, int digits) { return QLocale().toString(100 * share, 'f', digits) + QLocale().percent(); }

} // namespace nss::gui
