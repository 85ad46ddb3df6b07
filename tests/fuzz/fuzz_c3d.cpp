// libFuzzer target: the C3D reader (any bytes: a clear error or a take, never a crash).
#include "fuzz_input.h"
#include "nullspace_studio/io/c3d.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".c3d");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::Recording r = nss::readC3d(path);
        for (const auto& b : r.bodies)
            for (size_t i = 0; i < r.frameCount(); ++i)
                if (b.valid(i)) (void)b.pose(i);
        for (const auto& m : r.markers)
            for (size_t i = 0; i < r.frameCount(); ++i)
                if (m.valid(i)) (void)m.position(i);
    });
}
