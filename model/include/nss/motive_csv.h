#pragma once
// Reading and writing OptiTrack Motive CSV exports (formats 1.21-1.24).
#include "nss/recording.h"

#include <string>

namespace nss {

struct MotiveReadOptions
{
    // Motive's global frame is Y-up; a take exported Z-up can be remapped to Y-up here.
    bool zUpToYUp = false;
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
