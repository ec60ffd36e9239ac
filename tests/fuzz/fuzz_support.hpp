// What every parser harness shares (docs/verification.md, "Fuzzing"): the libFuzzer entry
// point, the rule that an InputError is the documented answer to bad input, and checks
// whose failure ends the process as a finding. Anything else that leaves the entry point
// (another exception, a crash, a sanitizer report) is a finding too: libFuzzer reports it
// and keeps the input; the replay driver (replay_main.cpp) names the input and fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/error.hpp"
#include "state/memory_budget.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace granpipe::fuzz {

/// The input bytes as text (the readers take any bytes; nothing is assumed about UTF-8).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// Runs one parse; an InputError is a normal outcome, anything else propagates.
template <typename Parse>
int expect_only_input_errors(Parse&& parse) {
    try {
        parse();
    } catch (const InputError&) {
    }
    return 0;
}

/// A fixed memory budget (1 GB) for the readers' and validate()'s memory checks, so an
/// input is judged the same on any machine and within the campaign's -rss_limit_mb.
inline AvailableMemory fuzz_memory() {
    return {std::uint64_t{1} << 30, "the fuzz budget"};
}

/// A property every accepted input must have; a violation aborts (a finding).
inline void require(bool holds, const char* property) {
    if (holds) return;
    std::fprintf(stderr, "granpipe fuzz: property violated: %s\n", property);
    std::abort();
}

}  // namespace granpipe::fuzz
