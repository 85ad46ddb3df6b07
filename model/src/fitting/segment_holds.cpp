// The take's own tracking noise, and the holds it defines: stretches still within that noise.
#include "nullspace_studio/fitting/segments.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nss {
namespace {

// Savitzky-Golay weights of a cubic over 9 frames, for the centre frame; 1 - w0 is the variance share
// of the noise left in the centre's residual.
constexpr std::array<double, 9> kCubic9 = {-21 / 231.0, 14 / 231.0, 39 / 231.0, 54 / 231.0, 59 / 231.0,
                                           54 / 231.0,  39 / 231.0, 14 / 231.0, -21 / 231.0};

double median(std::vector<double>& v)
{
    if (v.empty()) return 0;
    auto mid = v.begin() + long(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

} // namespace

TrackingNoise estimateTrackingNoise(const RelativePoses& rel, double rate)
{
    const size_t n = rel.size();
    // Per frame: the centre's residual of a cubic through nine consecutive tracked frames of one take.
    std::vector<float> et(n, -1), er(n, -1);
    std::vector<double> rt, rr;
    for (size_t i = 4; i + 4 < n; ++i) {
        if (rel.take[i - 4] != rel.take[i + 4] || rel.frame[i + 4] - rel.frame[i - 4] != 8) continue;
        Vec3 ft = Vec3::Zero(), fr = Vec3::Zero();
        const Mat3 Rt = rel.poses[i].R.transpose();
        for (int k = -4; k <= 4; ++k) {
            const Pose& p = rel.poses[size_t(long(i) + k)];
            ft += kCubic9[size_t(k + 4)] * p.t;
            fr += kCubic9[size_t(k + 4)] * logSO3(Rt * p.R);  // the centre's own rotation vector is zero
        }
        const Vec3 dt = rel.poses[i].t - ft, dr = -fr;
        et[i] = float(dt.norm()), er[i] = float(dr.norm());
        for (int a = 0; a < 3; ++a) rt.push_back(std::abs(dt[a])), rr.push_back(std::abs(dr[a]));
    }
    TrackingNoise out;
    out.samples = rt.size() / 3;
    // MAD of a Gaussian residual, back to the noise of one frame (per axis).
    const double scale = 1 / std::sqrt(1 - kCubic9[4]);
    out.translation = 1.4826 * scale * median(rt);
    out.rotation = 1.4826 * scale * median(rr);
    // Locally: the median residual norm (chi with 3 degrees: median 1.538 sigma) over blocks of a quarter
    // second and their neighbours, within each take at its own rate.
    out.localTranslation.assign(n, 0), out.localRotation.assign(n, 0);
    for (size_t s = 0, e = 0; s < n; s = e) {
        while (e < n && rel.take[e] == rel.take[s]) ++e;
        const size_t B = std::max<size_t>(9, size_t(std::lround(0.25 * rel.rate(rel.take[s], rate))));
        const size_t blocks = (e - s + B - 1) / B;
        for (size_t blk = 0; blk < blocks; ++blk) {
            std::vector<double> vt, vr;
            for (size_t i = s + (blk == 0 ? 0 : (blk - 1) * B); i < std::min(e, s + (blk + 2) * B); ++i)
                if (et[i] >= 0) vt.push_back(et[i]), vr.push_back(er[i]);
            if (vt.size() < 9) continue;
            const float t = float(scale * median(vt) / 1.538), r = float(scale * median(vr) / 1.538);
            for (size_t i = s + blk * B; i < std::min(e, s + (blk + 1) * B); ++i) out.localTranslation[i] = t, out.localRotation[i] = r;
        }
    }
    return out;
}

namespace detail {

std::vector<std::pair<size_t, size_t>> markedRuns(const RelativePoses& rel, const std::vector<char>& mark,
                                                  double maxGapS, double frameRate, int64_t maxGapAny)
{
    std::vector<std::pair<size_t, size_t>> out;
    size_t i = 0;
    while (i < rel.size()) {
        if (!mark[i]) { ++i; continue; }
        size_t j = i;
        const int64_t maxGap = std::llround(maxGapS * rel.rate(rel.take[i], frameRate));
        for (size_t k = i + 1; k < rel.size(); ++k) {
            if (rel.take[k] != rel.take[j]) break;
            const int64_t gap = rel.frame[k] - rel.frame[j] - 1;
            if (mark[k] && (k == j + 1 ? gap <= maxGap : gap <= maxGapAny)) { j = k; continue; }
            if (mark[k] || gap > std::max(maxGap, maxGapAny)) break;
        }
        out.push_back({i, j});
        i = j + 1;
    }
    return out;
}

} // namespace detail

std::vector<Hold> findHolds(const RelativePoses& rel, double rate, const TrackingNoise& noise, const SegmentOptions& o)
{
    const size_t n = rel.size();
    // Windows and gaps in frames of the take at hand (pooled takes may have different rates).
    auto windowAt = [&](size_t i) { return std::max<int64_t>(5, std::llround(o.stillWindowS * rel.rate(rel.take[i], rate))); };
    auto maxGapAt = [&](size_t i) { return std::llround(o.maxGapS * rel.rate(rel.take[i], rate)); };
    // A window is still while the mean square spread of its poses stays within stillness^2 times the
    // noise's (three axes each), the noise where it is or, if less, the take's; the sums over windows come
    // from prefix sums, so every window is O(1).
    auto sigmaT = [&](size_t i) { return std::max(noise.translation, i < noise.localTranslation.size() ? double(noise.localTranslation[i]) : 0.0); };
    auto sigmaR = [&](size_t i) { return std::max(noise.rotation, i < noise.localRotation.size() ? double(noise.localRotation[i]) : 0.0); };
    const double c2 = o.stillness * o.stillness * 3;
    std::vector<Vec3> sumT(n + 1, Vec3::Zero());
    std::vector<double> sumT2(n + 1, 0);
    std::vector<Mat3> sumR(n + 1, Mat3::Zero());
    for (size_t i = 0; i < n; ++i) {
        sumT[i + 1] = sumT[i] + rel.poses[i].t;
        sumT2[i + 1] = sumT2[i] + rel.poses[i].t.squaredNorm();
        sumR[i + 1] = sumR[i] + rel.poses[i].R;
    }
    auto spread = [&](size_t a, size_t b) {  // mean squares over [a, b]: translation, rotation angle
        const double m = double(b - a + 1);
        const Vec3 mt = (sumT[b + 1] - sumT[a]) / m;
        const Mat3 MR = (sumR[b + 1] - sumR[a]) / m;
        // sum |R_k - M|_F^2 / m = 3 - |M|_F^2, and |R - M|_F^2 ~ 2 theta^2 for small angles.
        return std::pair<double, double>{std::max(0.0, (sumT2[b + 1] - sumT2[a]) / m - mt.squaredNorm()),
                                         std::max(0.0, (3 - MR.squaredNorm()) / 2)};
    };
    // A window: W tracked frames, across occlusion gaps up to maxGapS (a hold of 0.3 s with a gap in
    // it is still one), or at a take's end at least 60% of W over W frames.
    std::vector<char> covered(n, 0);
    size_t b = 0;
    for (size_t a = 0; a < n; ++a) {
        const int64_t W = windowAt(a), maxGap = maxGapAt(a);
        b = std::max(b, a);
        while (b + 1 < n && rel.take[b + 1] == rel.take[a] && b + 1 - a < size_t(W) && rel.frame[b + 1] - rel.frame[a] < W + maxGap) ++b;
        while (b > a && (rel.take[b] != rel.take[a] || rel.frame[b] - rel.frame[a] >= W + maxGap)) --b;
        const size_t count = b - a + 1;
        if (count < size_t(W) && (double(count) < 0.6 * double(W) || rel.frame[b] - rel.frame[a] < W - 1 - W / 3)) continue;
        auto [st, sr] = spread(a, b);
        const double sT = std::max(sigmaT(a), sigmaT(b)), sR = std::max(sigmaR(a), sigmaR(b));
        if (st <= c2 * sT * sT && sr <= c2 * sR * sR) std::fill(covered.begin() + long(a), covered.begin() + long(b) + 1, 1);
    }
    std::vector<Hold> holds;
    for (auto [a, z] : detail::markedRuns(rel, covered, o.maxGapS, rate)) {
        // A window may reach a few frames into the approach or the retreat; frames at the ends that
        // lie beyond the noise of the hold's mean pose are not the hold.
        const size_t mid = (a + z) / 2;
        const double sT = sigmaT(mid), sR = sigmaR(mid);
        {
            const Vec3 mt = (sumT[z + 1] - sumT[a]) / double(z - a + 1);
            const Mat3 mR = nearestRotation((sumR[z + 1] - sumR[a]) / double(z - a + 1));
            auto beyond = [&](size_t k) {
                const double et = (rel.poses[k].t - mt).norm() / (std::sqrt(3.0) * sT);
                const double er = rotationAngle(rel.poses[k].R, mR) / (std::sqrt(3.0) * sR);
                return std::max(et, er) > 2.0;
            };
            while (z > a && beyond(a)) ++a;
            while (z > a && beyond(z)) --z;
        }
        if (rel.frame[z] - rel.frame[a] + 1 < windowAt(a) / 2) continue;  // what is left is not still for a window's while
        Hold h;
        h.first = a, h.last = z;
        h.seconds = double(rel.frame[z] - rel.frame[a] + 1) / rel.rate(rel.take[a], rate);
        const double m = double(z - a + 1);
        std::vector<Mat3> Rs;
        for (size_t k = a; k <= z; ++k) Rs.push_back(rel.poses[k].R);
        h.mean = {meanRotation(Rs.data(), Rs.size()), (sumT[z + 1] - sumT[a]) / m};
        auto [st, sr] = spread(a, z);
        h.spread = std::sqrt(std::max(st / (c2 * sT * sT), sr / (c2 * sR * sR)));
        holds.push_back(h);
    }
    return holds;
}

} // namespace nss
