#include "state/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

#ifndef MADV_COLLAPSE
#define MADV_COLLAPSE 25  // Linux 6.1; older kernels answer EINVAL, which is ignored
#endif

namespace granpipe {

bool prefer_huge_pages(const void* data, std::size_t bytes, std::size_t populated) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (data == nullptr || bytes < 2 * kHuge) return false;
    const auto start = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1);
    auto end_of = [&](std::size_t n) { return (start + n) & ~(kHuge - 1); };
    if (end_of(bytes) <= begin) return false;
    // Advice only: a refusal (no THP in this kernel, "never") leaves 4 KiB pages.
    madvise(reinterpret_cast<void*>(begin), end_of(bytes) - begin, MADV_HUGEPAGE);
    if (end_of(populated) <= begin) return false;
    return madvise(reinterpret_cast<void*>(begin), end_of(populated) - begin, MADV_COLLAPSE) == 0;
}

}  // namespace granpipe
