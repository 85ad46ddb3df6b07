#pragma once
// Reading and writing OptiTrack Motive CSV exports (formats 1.21-1.24).
#include "nullspace_studio/io/recording.h"

#include <string>
#include <vector>

namespace nss {

struct MotiveReadOptions
{
    // Motive's global frame is Y-up; a take exported Z-up can be remapped to Y-up here.
    bool zUpToYUp = false;
    // Keep only these rigid bodies (empty: all) and, if false, no markers: a fit of two bodies from a take
    // with many assets holds a fraction of it in memory. Every cell is still checked.
    std::vector<std::string> bodies;
    bool markers = true;
    // Refuse a take whose tracks would not fit in this many bytes (0: what the machine has available,
    // within the process's address-space limit), with an InputError saying what it needs.
    size_t memoryBudget = 0;
};

// Reads a take. Throws InputError("FILE", line, what) on anything malformed.
Recording readMotiveCsv(const std::string& path, const MotiveReadOptions& options = {});

struct MotiveWriteOptions
{
    std::string takeName = "Take";
    std::string lengthUnits = "Meters";  // or "Millimeters", "Centimeters"
    bool meanMarkerError = true;         // write the per-body statistic column (1.23 style)
};

// Writes a take in Motive 1.23 layout (CRLF, quoted ids, empty cells for gaps), atomically.
void writeMotiveCsv(const std::string& path, const Recording& rec, const MotiveWriteOptions& options = {});

} // namespace nss
