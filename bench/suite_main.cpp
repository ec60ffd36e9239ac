// Stand-alone driver of run_bench_suite (the table of `granpipe bench`), for A/B timing
// without the CLI. Usage:
//   granpipe_bench_suite [--quick] [--threads 1,2] [--sizes 6000,60000] [--steps N]
//                        [--rounds N] [--no-paper] [--no-history-law] [--warmup N]
//                        [--block-steps N]
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "bench/bench_suite.hpp"

namespace {

std::vector<long long> parse_list(const std::string& s) {
    std::vector<long long> v;
    std::size_t pos = 0;
    while (pos < s.size()) {
        const std::size_t comma = s.find(',', pos);
        v.push_back(std::stoll(s.substr(pos, comma - pos)));
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    granpipe::BenchOptions options;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        const std::string value = a + 1 < argc ? argv[a + 1] : "";
        if (arg == "--quick") {
            options.quick = true;
        } else if (arg == "--no-paper") {
            options.paper_row = false;
        } else if (arg == "--no-history-law") {
            options.history_law = false;
        } else if (arg == "--threads") {
            options.threads.clear();
            for (long long t : parse_list(value)) options.threads.push_back(static_cast<int>(t));
            ++a;
        } else if (arg == "--sizes") {
            options.sizes.clear();
            for (long long n : parse_list(value)) options.sizes.push_back(n);
            ++a;
        } else if (arg == "--steps") {
            options.steps = std::stoll(value);
            ++a;
        } else if (arg == "--rounds") {
            options.rounds = std::stoi(value);
            ++a;
        } else if (arg == "--block-steps") {
            options.block_steps = static_cast<std::size_t>(std::stoull(value));
            ++a;
        } else if (arg == "--warmup") {
            options.warmup_steps = std::stoll(value);
            ++a;
        } else {
            std::cerr << "unknown option " << arg << "\n";
            return 2;
        }
    }
    granpipe::run_bench_suite(options, std::cout);
    return 0;
}
