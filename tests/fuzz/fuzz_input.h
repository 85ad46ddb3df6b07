#pragma once
// Shared by the fuzz targets: our readers take file paths (their errors name them), so each input
// is written to a file in memory-backed /dev/shm first. Only our documented errors may come out.
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/json_util.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace nss::fuzz {

inline std::string writeInput(const uint8_t* data, size_t size, const char* suffix)
{
    static const std::string path = "/dev/shm/nss-fuzz-" + std::to_string(getpid()) + suffix;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

// Runs a reader; InputError and JobError are answers, not findings. Anything else escapes and
// libFuzzer reports it (as it does crashes and sanitizer findings).
template <class F>
int expectOnlyOurErrors(F read)
{
    try {
        read();
    } catch (const InputError&) {
    } catch (const JobError&) {
    }
    return 0;
}

} // namespace nss::fuzz
