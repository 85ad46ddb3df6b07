#pragma once
// Equal JSON documents, numbers within a tolerance (a rotation goes through a matrix and back on
// reading): for the editor's round-trip and undo checks.
#include "nullspace_studio/io/json_util.h"

#include <cmath>

namespace nss::gui::testing {

inline bool sameJson(const Json& a, const Json& b, double tolerance = 1e-12)
{
    if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) <= tolerance;
    if (a.type() != b.type() || a.size() != b.size()) return false;
    if (a.is_object()) {
        for (auto it = a.begin(); it != a.end(); ++it)
            if (!b.contains(it.key()) || !sameJson(it.value(), b[it.key()], tolerance)) return false;
        return true;
    }
    if (a.is_array()) {
        for (size_t i = 0; i < a.size(); ++i)
            if (!sameJson(a[i], b[i], tolerance)) return false;
        return true;
    }
    return a == b;
}

} // namespace nss::gui::testing
