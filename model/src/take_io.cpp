// Reading a take of either format; C3D's usual Z-up turned to the Y-up the editor draws.
#include "nss/take_io.h"

#include "nss/c3d.h"
#include "nss/motive_csv.h"

namespace nss {
namespace {

// (x, y, z) Z-up -> (x, z, -y) Y-up: a rotation of -90 deg about X, as for Motive takes exported Z-up.
void zUpToYUp(Recording& rec)
{
    const Quat fix(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));
    for (auto& m : rec.markers)
        for (size_t i = 0; i + 2 < m.xyz.size(); i += 3) {
            const double y = m.xyz[i + 1];
            m.xyz[i + 1] = m.xyz[i + 2], m.xyz[i + 2] = -y;
        }
    for (auto& b : rec.bodies)
        for (size_t i = 0; i < b.frameCountOf(); ++i) {
            if (!b.valid(i)) continue;
            double* d = &b.data[7 * i];
            const Quat q = fix * Quat(d[3], d[0], d[1], d[2]);
            const Vec3 t = fix * Vec3(d[4], d[5], d[6]);
            d[0] = q.x(), d[1] = q.y(), d[2] = q.z(), d[3] = q.w(), d[4] = t.x(), d[5] = t.y(), d[6] = t.z();
        }
    rec.header["Up Axis"] = "Z (turned to Y)";
}

} // namespace

Recording readTake(const std::string& path, const TakeReadOptions& o)
{
    if (looksLikeC3d(path)) {
        C3dReadOptions co;
        co.markers = o.markers;
        co.memoryBudget = o.memoryBudget;
        Recording rec = readC3d(path, co);
        const bool zUp = o.zUpToYUp || rec.header["Screen Up"] == "+Z" || rec.header["Screen Up"] == "-Z";
        if (zUp) zUpToYUp(rec);
        return rec;
    }
    MotiveReadOptions mo;
    mo.zUpToYUp = o.zUpToYUp;
    mo.bodies = o.bodies;
    mo.markers = o.markers;
    mo.memoryBudget = o.memoryBudget;
    return readMotiveCsv(path, mo);
}

} // namespace nss
