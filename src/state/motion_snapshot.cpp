#include "state/motion_snapshot.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace granpipe {

void MotionSnapshot::stream_copy(const double* from, const double* to, double* out) {
#if defined(__SSE2__)
    // Streaming stores need 16-byte alignment of the destination; from and out are both
    // at the same offset into arrays of doubles aligned by the allocator, so an odd head
    // element aligns both.
    if ((reinterpret_cast<std::uintptr_t>(out) & 15U) != 0 && from < to) *out++ = *from++;
    if ((reinterpret_cast<std::uintptr_t>(from) & 15U) == 0) {
        for (; from + 2 <= to; from += 2, out += 2) _mm_stream_pd(out, _mm_load_pd(from));
    }
#endif
    std::copy(from, to, out);
}

void MotionSnapshot::stream_fence() {
#if defined(__SSE2__)
    _mm_sfence();  // the streaming stores are seen by any thread that restores
#endif
}

}  // namespace granpipe
