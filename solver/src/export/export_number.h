#pragma once
// Numbers in the export files (URDF, TSR JSON, MoveIt YAML): every digit a double holds, never "-0".
#include <cstdio>
#include <string>

namespace nss::detail {

inline std::string exportNumber(double v)
{
    if (v == 0) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

} // namespace nss::detail
