#pragma once
// Writing output files so that a reader never sees a half-written file: temp file + rename.
#include <string>

namespace nss {

// Writes content to path atomically (a temporary beside it, then rename). Throws InputError on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

} // namespace nss
