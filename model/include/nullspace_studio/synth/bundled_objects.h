#pragma once
// The bundled object library of the paper's objects (meshes and OBJECTS.json), matching the demo takes.
#include <string>

namespace nss {

// Writes table/cup/bottle/tray/spoon/hand meshes (binary STL) and objects.json into dir, with the
// geometries that match the bundled demonstration takes. Throws InputError when a file cannot be written.
void writeBundledObjects(const std::string& dir);

} // namespace nss
