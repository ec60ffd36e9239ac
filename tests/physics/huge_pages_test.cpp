// state/huge_pages: the advice never changes an array's contents, leaves small arrays
// alone, and, when the kernel says it made an array huge, /proc/self/smaps shows it.
#include "state/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace granpipe {
namespace {

std::vector<double> filled(std::size_t n) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = 0.5 * static_cast<double>(k) + 1.0;
    return v;
}

/// kB of AnonHugePages in the mapping of /proc/self/smaps that holds `address` (-1: none).
long huge_kb_at(const void* address) {
    const auto a = reinterpret_cast<std::uintptr_t>(address);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = lo <= a && a < hi;
            continue;
        }
        if (inside && line.rfind("AnonHugePages:", 0) == 0) {
            return std::stol(line.substr(14));
        }
    }
    return -1;
}

TEST(HugePages, AdviceKeepsTheContents) {
    // Under 4 MiB (left alone), unaligned just over it, and 64 MiB.
    for (const std::size_t n :
         {std::size_t{100000}, std::size_t{(4u << 20) / 8 + 3}, std::size_t{(64u << 20) / 8}}) {
        const std::vector<double> want = filled(n);
        std::vector<double> v = want;
        const bool huge = prefer_huge_pages(v);
        if (n * sizeof(double) < (4u << 20)) {
            EXPECT_FALSE(huge) << n;
        }
        EXPECT_EQ(v, want) << n << " doubles";
    }
}

TEST(HugePages, AnArrayTheKernelMadeHugeIsOnHugePages) {
    const std::vector<double> v = filled((64u << 20) / 8);
    if (!prefer_huge_pages(v)) {
        GTEST_SKIP() << "this kernel makes no huge pages on request (THP off, or before 6.1)";
    }
    // 64 MiB hold at least 31 whole aligned 2 MiB pages.
    const long huge_kb = huge_kb_at(v.data() + v.size() / 2);
    std::printf("AnonHugePages of the 64 MiB array's mapping: %ld kB\n", huge_kb);
    EXPECT_GE(huge_kb, 31 * 2048);
}

}  // namespace
}  // namespace granpipe
