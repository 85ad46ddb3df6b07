#pragma once
// One way in for every take: Motive CSV or C3D (told by the content), with the same options.
#include "nullspace_studio/io/recording.h"

#include <string>
#include <vector>

namespace nss {

struct TakeReadOptions
{
    bool zUpToYUp = false;            // remap a Z-up take to Y-up (C3D files saying +Z up are remapped anyway)
    std::vector<std::string> bodies;  // Motive CSV: keep only these rigid bodies (empty: all)
    bool markers = true;              // false: no markers (a fit of two rigid bodies)
    size_t memoryBudget = 0;          // refuse a take whose tracks would not fit (0: what is available)
};

// Reads a take; throws InputError naming the file (with its line, or byte or parameter for C3D).
Recording readTake(const std::string& path, const TakeReadOptions& options = {});

} // namespace nss
