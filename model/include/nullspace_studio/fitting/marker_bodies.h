#pragma once
// Rigid bodies built from markers (an object of the library naming three or more): per frame the
// least-squares fit (Kabsch) of the marker template to the markers seen, checked by its residual.
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/io/recording.h"

#include <string>
#include <vector>

namespace nss {

struct MarkerBodyOptions
{
    // A fit whose RMS residual is larger is a swapped or lost marker: with four or more seen the worst
    // is left out and the fit tried again; otherwise the frame is missing, never a wrong pose. (With
    // three seen, a swap shows only where the template's triangle is not close to isosceles: give
    // bodies four markers, or an asymmetric three.)
    double maxResidual = 0.001;  // metres (markers are tracked to a few tenths of a millimetre)
};

struct MarkerBodyReport
{
    std::string body;
    size_t fitted = 0;       // frames with a pose
    size_t tooFew = 0;       // frames with fewer than three of its markers seen
    size_t rejected = 0;     // frames whose fit failed the residual check
    size_t leftOut = 0;      // frames fitted after leaving one marker out
};

// Adds (or replaces, with a warning) a body per marker object of the library. Throws InputError
// naming the library when a marker is not in the take, or when the template is degenerate.
std::vector<MarkerBodyReport> addMarkerBodies(Recording& rec, const ObjectLibrary& objects,
                                              const MarkerBodyOptions& options = {});

// Whether any object of the library is built from markers (the take's markers must then be read).
bool hasMarkerBodies(const ObjectLibrary& objects);

// Adds an object NAME (body NAME) built from these markers to the library file at `path` (created
// when missing), after checking that the take builds it: the name is free, the markers are in the
// take and seen together in some frame. The file is written atomically with its other content kept.
// Throws InputError naming the file (or std::invalid_argument for a bad name) and writes nothing then.
void addMarkerObject(const std::string& path, const std::string& name, const std::vector<std::string>& markers,
                     const Recording& take);

} // namespace nss
