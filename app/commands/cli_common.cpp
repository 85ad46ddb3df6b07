#include "cli_common.h"

#include "nullspace_studio/io/atomic_file.h"

#include <charconv>
#include <iostream>
#include <cmath>
#include <stdexcept>

namespace nss::cli {

std::vector<double> parseNumbers(const std::string& text, size_t n, const std::string& what)
{
    std::vector<double> v;
    size_t pos = 0;
    while (pos <= text.size()) {
        size_t end = text.find(',', pos);
        if (end == std::string::npos) end = text.size();
        double x;
        auto r = std::from_chars(text.data() + pos, text.data() + end, x);
        if (r.ec != std::errc() || r.ptr != text.data() + end || !std::isfinite(x))
            throw std::invalid_argument(what + ": '" + text + "' must be " + std::to_string(n) + " comma-separated numbers");
        v.push_back(x);
        pos = end + 1;
    }
    if (v.size() != n)
        throw std::invalid_argument(what + ": '" + text + "' must be " + std::to_string(n) + " comma-separated numbers");
    return v;
}

Pose parsePose(const std::string& text, const std::string& what)
{
    auto v = parseNumbers(text, 7, what);
    Quat q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > 1e-3) throw std::invalid_argument(what + ": the quaternion qx,qy,qz,qw must be unit");
    return Pose::fromQuat(q, Vec3(v[0], v[1], v[2]));
}

void emit(const std::string& output, const std::string& text)
{
    if (output.empty()) std::cout << text;
    else writeFileAtomically(output, text);
}

std::string formatNumber(double v)
{
    if (v == 0) v = 0;  // no "-0"
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

} // namespace nss::cli
