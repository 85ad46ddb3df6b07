// libFuzzer target: task sequences (SEQUENCE.json with its skills and scene) and scenes (SCENE.json):
// each input is read as both.
#include "fuzz_input.h"
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/skills/task_sequence.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = nss::fuzz::writeInput(data, size, ".json");
    nss::fuzz::expectOnlyOurErrors([&] { (void)nss::readTaskSequence(path); });
    return nss::fuzz::expectOnlyOurErrors([&] { (void)nss::readScene(path); });
}
