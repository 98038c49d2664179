// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): which instruction-set variants of its loops are compiled.
#pragma once

// Some loops (the overlap test, the integrator's passes) are compiled for several instruction sets and picked at
// load time (GCC function multi-versioning through an ifunc; x86-64 ELF only). The default clone is plain x86-64
// (SSE2), so the binary stays portable; the results are identical in every clone. GOUGE_DEM_NO_CLONES, defined by
// the CMake option GOUGE_DEM_CLONES=OFF (dem/CMakeLists.txt), builds the portable loops only.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && !defined(GOUGE_DEM_NO_CLONES)
#define GOUGE_DEM_CLONES __attribute__((target_clones("avx2", "default")))
#define GOUGE_DEM_AVX2 1  // hand-written AVX2 forms of some loops, chosen at run time (pair/kernel.cpp, integrator.cpp)
#else
#define GOUGE_DEM_CLONES
#define GOUGE_DEM_AVX2 0
#endif
