#include "nullspace_studio/fitting/relative_poses.h"

#include "nullspace_studio/error.h"

#include <charconv>
#include <stdexcept>

namespace nss {

void RelativePoses::append(const RelativePoses& o)
{
    poses.insert(poses.end(), o.poses.begin(), o.poses.end());
    take.insert(take.end(), o.take.begin(), o.take.end());
    frame.insert(frame.end(), o.frame.begin(), o.frame.end());
    if (rates.size() < o.rates.size()) rates.resize(o.rates.size(), 0);
    for (size_t t = 0; t < o.rates.size(); ++t)
        if (o.rates[t] > 0) rates[t] = o.rates[t];
}

double RelativePoses::rate(int t, double fallback) const
{
    return t >= 0 && size_t(t) < rates.size() && rates[size_t(t)] > 0 ? rates[size_t(t)] : fallback;
}

RelativePoses RelativePoses::subset(const std::vector<char>& keep) const
{
    RelativePoses r;
    r.rates = rates;
    for (size_t i = 0; i < size(); ++i)
        if (keep[i]) {
            r.poses.push_back(poses[i]);
            r.take.push_back(take[i]);
            r.frame.push_back(frame[i]);
        }
    return r;
}

static std::string bodyList(const Recording& rec)
{
    std::string s;
    for (const auto& b : rec.bodies) s += (s.empty() ? "" : ", ") + ("'" + b.name + "'");
    return s.empty() ? "none" : s;
}

RelativePoses relativePoses(const Recording& rec, int takeIndex, const std::string& fixedBody,
                            const std::string& constrainedBody, const std::vector<FrameRange>& ranges,
                            const Pose& fixedOffset, const Pose& constrainedOffset)
{
    const BodyTrack* f = rec.body(fixedBody);
    const BodyTrack* c = rec.body(constrainedBody);
    for (auto [b, name] : {std::pair{f, &fixedBody}, std::pair{c, &constrainedBody}})
        if (!b) throw InputError(rec.file, 0, "no rigid body '" + *name + "' in the take (bodies: " + bodyList(rec) + ")");
    std::vector<char> use(rec.frameCount(), 0);
    bool any = false;
    for (const auto& r : ranges) {
        if (r.take != takeIndex) continue;
        any = true;
        if (r.last < r.first) throw InputError(rec.file, 0, "frame range " + std::to_string(r.first) + "-" +
                                                                 std::to_string(r.last) + " is empty");
        bool hit = false;
        for (size_t i = 0; i < rec.frameCount(); ++i)
            if (rec.frames[i] >= r.first && rec.frames[i] <= r.last) use[i] = 1, hit = true;
        if (!hit)
            throw InputError(rec.file, 0, "frame range " + std::to_string(r.first) + "-" + std::to_string(r.last) +
                                              " is outside the take (frames " + std::to_string(rec.frames.front()) +
                                              "-" + std::to_string(rec.frames.back()) + ")");
    }
    if (!any) use.assign(rec.frameCount(), 1);
    RelativePoses out;
    if (takeIndex >= 0 && rec.frameRate > 0) out.rates.assign(size_t(takeIndex) + 1, 0), out.rates.back() = rec.frameRate;
    const Pose fixedInverse = fixedOffset.inverse();
    for (size_t i = 0; i < rec.frameCount(); ++i) {
        if (!use[i] || !f->valid(i) || !c->valid(i)) continue;
        out.poses.push_back(fixedInverse * f->pose(i).inverse() * c->pose(i) * constrainedOffset);
        out.take.push_back(takeIndex);
        out.frame.push_back(rec.frames[i]);
    }
    return out;
}

std::vector<FrameRange> parseFrameRanges(const std::string& text)
{
    std::vector<FrameRange> out;
    size_t pos = 0;
    auto number = [&](const std::string& s, int64_t& v) {
        auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw std::invalid_argument("'" + s + "' is not a frame number");
    };
    while (pos <= text.size()) {
        size_t end = text.find(',', pos);
        std::string item = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        FrameRange r;
        size_t colon = item.find(':');
        if (colon != std::string::npos) {
            int64_t t;
            number(item.substr(0, colon), t);
            if (t < 1) throw std::invalid_argument("take numbers start at 1: '" + item + "'");
            r.take = int(t - 1);
            item = item.substr(colon + 1);
        }
        size_t dash = item.find('-', 1);
        if (dash == std::string::npos) throw std::invalid_argument("expected a range A-B, got '" + item + "'");
        number(item.substr(0, dash), r.first);
        number(item.substr(dash + 1), r.last);
        if (r.last < r.first) throw std::invalid_argument("range '" + item + "' ends before it starts");
        out.push_back(r);
        if (end == std::string::npos) break;
        pos = end + 1;
    }
    return out;
}

} // namespace nss
