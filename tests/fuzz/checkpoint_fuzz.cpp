// Checkpoint bytes -> read_checkpoint -> the scenario inside it loaded and validated, as a
// resume does. An input that starts with the magic "GRANPIPECKPT" is taken as a whole
// file; any other input is taken as a payload and given a valid header and checksum, so
// that mutations reach the payload's parser instead of stopping at the checksum test.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "run/checkpoint.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"

namespace {

constexpr std::string_view kMagic = "GRANPIPECKPT";

// The checkpoint format's checksum (64-bit FNV-1a of the payload; run/checkpoint.hpp).
std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

template <typename T>
void append(std::string& out, T value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string checkpoint_file(std::string_view input) {
    if (input.starts_with(kMagic)) return std::string(input);
    std::string file(kMagic);
    append(file, granpipe::kCheckpointVersion);
    append(file, static_cast<std::uint64_t>(input.size()));
    file += input;
    append(file, fnv1a(input));
    return file;
}

// read_checkpoint takes a path: one scratch file per process, removed at exit.
struct ScratchFile {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("granpipe-fuzz-" + std::to_string(getpid()) + ".ckpt");
    ~ScratchFile() { std::filesystem::remove(path); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    static const ScratchFile scratch;
    {
        std::ofstream out(scratch.path, std::ios::binary | std::ios::trunc);
        const std::string file = checkpoint_file(fuzz::as_text(data, size));
        out.write(file.data(), static_cast<std::streamsize>(file.size()));
    }
    return fuzz::expect_only_input_errors([&] {
        const Checkpoint ckpt = read_checkpoint(scratch.path);
        validate(load_config_string(ckpt.config_toml, scratch.path.string()), FileChecks::Skip,
                 fuzz::fuzz_memory());
    });
}
