#pragma once
// The libraries' one ABI whatever a consumer's compile flags: Eigen's layout and allocator otherwise
// follow each file's SIMD flags (-march=native aligns Eigen's types to 32-64 bytes and frees their
// memory through Eigen's own aligned allocator; Debian's Eigen does the same under -fsanitize=address),
// so a VectorXd the library allocated and a consumer built otherwise freed crashed. Fixed here, for the
// libraries and everything built against them: EIGEN_MAX_ALIGN_BYTES=16 (the alignment every x86-64
// build has: the same layout whatever the SIMD flags, and no Eigen code assumes more of a pointer) and
// EIGEN_MALLOC_ALREADY_ALIGNED=1 (malloc's 16-byte alignment is enough, so every allocation is plain
// malloc/free). The CMake targets (NullspaceStudio::model, ::solver) and the pkg-config file set both;
// a file that includes Eigen without them stops here with this message instead of crashing at run time.
#if !defined(EIGEN_MAX_ALIGN_BYTES) || EIGEN_MAX_ALIGN_BYTES != 16 || !defined(EIGEN_MALLOC_ALREADY_ALIGNED) || \
    EIGEN_MALLOC_ALREADY_ALIGNED != 1
#error "Nullspace Studio's headers need -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1 before Eigen is included (find_package(NullspaceStudio) and pkg-config --cflags nullspace-studio add them): see nullspace_studio/eigen_abi.h"
#endif
#include <Eigen/Core>
