// Transparent huge pages for the large arrays. A store of millions of grains spans
// gigabytes: with 4 KiB pages, the page walks of the slabs a wavefront block keeps in
// flight contend for the caches, and two threads lose to it (docs/performance.md,
// "Memory"). Where the kernel's transparent huge pages are set to "madvise" (Debian's and
// Ubuntu's default), only memory asked for gets 2 MiB pages; this asks. A request the
// kernel cannot grant changes nothing but speed.
#pragma once

#include <cstddef>
#include <vector>

namespace granpipe {

/// Asks for 2 MiB pages over the whole 2 MiB-aligned pages inside [data, data + bytes):
/// the pages faulted in from now on, and the first `populated` bytes already there (made
/// huge at once, where the kernel can: Linux 6.1 and later). Ranges under 4 MiB are left
/// alone. Returns true when the kernel made the populated part huge; the contents never
/// change.
bool prefer_huge_pages(const void* data, std::size_t bytes, std::size_t populated);

/// The same for a vector's buffer: its capacity from now on, its size at once.
template <typename T>
bool prefer_huge_pages(const std::vector<T>& v) {
    return prefer_huge_pages(v.data(), v.capacity() * sizeof(T), v.size() * sizeof(T));
}

}  // namespace granpipe
