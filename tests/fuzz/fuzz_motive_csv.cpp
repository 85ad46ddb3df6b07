// libFuzzer target: the Motive CSV reader (any bytes: a clear error or a take, never a crash).
#include "fuzz_input.h"
#include "nullspace_studio/io/motive_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".csv");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::Recording r = nss::readMotiveCsv(path);
        for (const auto& b : r.bodies)
            for (size_t i = 0; i < r.frameCount(); ++i)
                if (b.valid(i)) (void)b.pose(i);
    });
}
