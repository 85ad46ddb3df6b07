// Reading a take of either format; C3D's usual Z-up turned to the Y-up the editor draws.
#include "nullspace_studio/io/take_io.h"

#include "nullspace_studio/io/c3d.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/error.h"

#include <cstring>
#include <fstream>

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
    // Neither C3D nor text: say what it is rather than what a reader choked on.
    {
        std::ifstream in(path, std::ios::binary);
        char head[4096];
        in.read(head, sizeof head);
        const std::streamsize n = in.gcount();
        if (std::memchr(head, 0, size_t(n)) || (n >= 4 && std::memcmp(head, "\x89PNG", 4) == 0)) {
            std::string kind;
            if (n >= 4 && std::memcmp(head, "\x89PNG", 4) == 0) kind = " (a PNG image)";
            else if (n >= 3 && std::memcmp(head, "\xff\xd8\xff", 3) == 0) kind = " (a JPEG image)";
            else if (n >= 4 && std::memcmp(head, "PK\x03\x04", 4) == 0) kind = " (a zip archive)";
            throw InputError(path, 0, "not a take: a binary file" + kind + " that is neither C3D nor Motive CSV text");
        }
    }
    MotiveReadOptions mo;
    mo.zUpToYUp = o.zUpToYUp;
    mo.bodies = o.bodies;
    mo.markers = o.markers;
    mo.memoryBudget = o.memoryBudget;
    return readMotiveCsv(path, mo);
}

} // namespace nss
