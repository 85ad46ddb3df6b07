#pragma once
// Reading C3D files from any vendor (the format's specification, one pass over the file): Intel, DEC
// and SGI/MIPS processors, integer or floating data, labelled 3D points as markers, and the
// non-standard ROTATION group (markerless systems) as rigid bodies.
#include "nullspace_studio/io/recording.h"

#include <string>

namespace nss {

struct C3dReadOptions
{
    bool markers = true;      // false: only the ROTATION group's bodies are kept (every sample is still read)
    size_t memoryBudget = 0;  // refuse a take whose tracks would not fit (0: what the machine has available)
};

// Reads a C3D file. Throws InputError("FILE", 0, "byte N: what" or "parameter GROUP:NAME: what") on
// anything malformed; a file shorter than its header claims is read to its end with a warning.
Recording readC3d(const std::string& path, const C3dReadOptions& options = {});

// Whether the file starts as a C3D file does (its second byte is the 0x50 key).
bool looksLikeC3d(const std::string& path);

} // namespace nss
