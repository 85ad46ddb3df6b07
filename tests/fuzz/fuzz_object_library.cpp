// libFuzzer target: object libraries (OBJECTS.json).
#include "fuzz_input.h"
#include "nullspace_studio/constraints/objects.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".json");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::ObjectLibrary lib = nss::readObjectLibrary(path);
        for (const auto& o : lib.objects)
            for (const auto& g : o.geometries) (void)g.frame();
    });
}
