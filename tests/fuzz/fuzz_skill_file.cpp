// libFuzzer target: skill files, and the way back from their constraints to a nullspace.
#include "fuzz_input.h"
#include "nullspace_studio/io/skill_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".json");
    return nss::fuzz::expectOnlyOurErrors([&] {
        nss::Skill s = nss::readSkillFile(path);
        nss::Rng rng(1);
        for (int i = 0; i < 3; ++i) (void)s.nullspace->sample(rng);
        if (!s.constraints.empty()) (void)s.nullspaceFromConstraints();
    });
}
