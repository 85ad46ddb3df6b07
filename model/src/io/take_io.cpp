// Reading a take of either format; C3D's usual Z-up turned to the Y-up the editor draws.
#include "nullspace_studio/io/take_io.h"

#include "nullspace_studio/io/c3d.h"
#include "nullspace_studio/io/motive_csv.h"

namespace nss {

Recording readTake(const std::string& path, const TakeReadOptions& o)
{
    if (looksLikeC3d(path)) {
        C3dReadOptions co;
        co.markers = o.markers;
        co.memoryBudget = o.memoryBudget;
        Recording rec = readC3d(path, co);
        const bool zUp = o.zUpToYUp || rec.header["Screen Up"] == "+Z" || rec.header["Screen Up"] == "-Z";
        if (zUp) turnZUpToYUp(rec);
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
