// libFuzzer target: project files (.nssproj) as the core reads them.
#include "fuzz_input.h"
#include "nullspace_studio/io/project_format.h"
#include "nullspace_studio/io/skill_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".nssproj");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::ProjectData p = nss::projectFromJson(nss::readJsonFile(path), path);
        if (!p.skill.is_null()) (void)nss::skillFromJson(p.skill, path);
    });
}
