// Replays a fuzz corpus without libFuzzer: each file of each directory (or each file) on
// the command line goes once through the harness's LLVMFuzzerTestOneInput, in name order,
// so `ctest` checks in seconds that no input that ever crashed a parser crashes it again.
// An exception that escapes the harness fails the run naming the input; a crash or a
// sanitizer report ends it, as it would under libFuzzer.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_support.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> corpus_files(const std::vector<fs::path>& arguments) {
    std::vector<fs::path> files;
    for (const fs::path& arg : arguments) {
        if (!fs::is_directory(arg)) {
            files.push_back(arg);
            continue;
        }
        std::vector<fs::path> inside;
        for (const auto& entry : fs::directory_iterator(arg))
            if (entry.is_regular_file()) inside.push_back(entry.path());
        std::sort(inside.begin(), inside.end());
        files.insert(files.end(), inside.begin(), inside.end());
    }
    return files;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + file.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<fs::path> files = corpus_files({argv + 1, argv + argc});
    if (files.empty()) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE... (found no input)\n", argv[0]);
        return 2;
    }
    for (const fs::path& file : files) {
        try {
            const std::vector<std::uint8_t> bytes = read_bytes(file);
            LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: escaped the parser: %s\n", file.c_str(), e.what());
            return 1;
        }
    }
    std::printf("replayed %zu inputs\n", files.size());
    return 0;
}
