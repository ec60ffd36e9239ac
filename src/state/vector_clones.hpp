// (In state/, the lowest layer, so that every layer of the engine can use it.)
// GRANPIPE_VECTOR_CLONES: compile an element-wise loop also for AVX2 and AVX-512 and let
// the loader pick the widest the CPU has (GCC function multi-versioning, x86-64 only).
// Only for loops of IEEE additions, multiplications, comparisons and copies, which round
// the same at any vector width: every clone gives the bits of the SSE2 baseline. No FMA
// (-ffp-contract=off holds in every clone). The baseline build stays portable.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GRANPIPE_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GRANPIPE_VECTOR_CLONES
#endif
