#include "state/memory_budget.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/error.hpp"

namespace granpipe {

namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

/// The value (in kB) of `key:` in a /proc file such as /proc/meminfo, as bytes.
std::optional<std::uint64_t> proc_kb(const char* path, std::string_view key) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.starts_with(key) || line.size() <= key.size() || line[key.size()] != ':')
            continue;
        std::istringstream fields(line.substr(key.size() + 1));
        std::uint64_t kb = 0;
        if (fields >> kb) return kb * 1024;
    }
    return {};
}

/// A number in a one-line file (cgroup v2), or nothing ("max", absent).
std::optional<std::uint64_t> file_number(const char* path) {
    std::ifstream in(path);
    std::uint64_t v = 0;
    if (in >> v) return v;
    return {};
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > kUnlimited - b ? kUnlimited : a + b;
}

std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
    return b != 0 && a > kUnlimited / b ? kUnlimited : a * b;
}

}  // namespace

AvailableMemory available_memory() {
    AvailableMemory m{kUnlimited, "no limit found"};
    const auto consider = [&](std::optional<std::uint64_t> bytes, const char* source) {
        if (bytes && *bytes < m.bytes) m = {*bytes, source};
    };
    consider(proc_kb("/proc/meminfo", "MemAvailable"), "MemAvailable");
    if (const auto max = file_number("/sys/fs/cgroup/memory.max")) {
        const std::uint64_t used = file_number("/sys/fs/cgroup/memory.current").value_or(0);
        consider(*max > used ? *max - used : 0, "cgroup memory.max");
    }
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
        const std::uint64_t mapped = proc_kb("/proc/self/status", "VmSize").value_or(0);
        const auto limit = static_cast<std::uint64_t>(as.rlim_cur);
        consider(limit > mapped ? limit - mapped : 0, "RLIMIT_AS");
    }
    return m;
}

std::uint64_t estimated_run_bytes(std::uint64_t grains, std::uint64_t walls,
                                  std::uint64_t state_rows) {
    std::uint64_t bytes = kBaseBytes;
    bytes = saturating_add(bytes, saturating_mul(grains, kBytesPerGrain));
    bytes = saturating_add(bytes, saturating_mul(walls, kBytesPerWallGrain));
    return saturating_add(bytes, saturating_mul(state_rows, kBytesPerStateRow));
}

std::string human_bytes(std::uint64_t bytes) {
    const double b = static_cast<double>(bytes);
    if (b >= 1e12) return fmt::format("{:.3g} TB", b / 1e12);
    if (b >= 1e9) return fmt::format("{:.3g} GB", b / 1e9);
    if (b >= 1e6) return fmt::format("{:.3g} MB", b / 1e6);
    return fmt::format("{:.3g} kB", b / 1e3);
}

void check_run_memory(const std::string& what, std::uint64_t grains, std::uint64_t walls,
                      std::uint64_t state_rows, const AvailableMemory& available) {
    // Particles (with their periodic images) are indexed by 32-bit integers.
    const std::uint64_t index_limit = std::numeric_limits<std::uint32_t>::max() / 2;
    if (saturating_add(grains, walls) > index_limit) {
        throw InputError(
            fmt::format("{}: {} grains and {} wall grains, more than the {} "
                        "particles a run can index",
                        what, grains, walls, index_limit));
    }
    const std::uint64_t need = estimated_run_bytes(grains, walls, state_rows);
    if (need <= available.bytes) return;
    throw InputError(fmt::format(
        "{} needs about {} bytes ({}: {} grains, {} wall grains), more than the {} bytes ({}) "
        "this machine has available ({})",
        what, need, human_bytes(need), grains, walls, available.bytes, human_bytes(available.bytes),
        available.source));
}

std::uint64_t most_state_rows(const AvailableMemory& available) {
    if (available.bytes <= kBaseBytes) return 0;
    return (available.bytes - kBaseBytes) / (kBytesPerGrain + kBytesPerStateRow);
}

}  // namespace granpipe
