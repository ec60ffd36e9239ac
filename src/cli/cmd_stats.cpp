// `granpipe stats powerlaw FILE [--xmax X] [--xmin X] [--bootstrap N] [--min-tail N]
// [--seed S]`: the Clauset-Shalizi-Newman assessment of FILE (one number per line; '#'
// comments and blank lines skipped; "-" reads stdin), printed as JSON on stdout.
#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/log_histogram.hpp"
#include "analysis/power_law_analysis.hpp"
#include "cli/commands.hpp"
#include "cli/number_flags.hpp"
#include "core/error.hpp"

namespace granpipe::cli {

namespace {

struct StatsOptions {
    std::string file;
    double xmax = 0.0;
    double xmin = 0.0;
    std::size_t bootstrap = 1000;
    std::size_t min_tail = 50;
    std::uint64_t seed = 20090661;
};

std::vector<double> read_numbers(std::istream& in, const std::string& name) {
    std::vector<double> v;
    std::string line;
    for (std::size_t n = 1; std::getline(in, line); ++n) {
        const auto b = line.find_first_not_of(" \t\r");
        if (b == std::string::npos || line[b] == '#') continue;
        const auto e = line.find_last_not_of(" \t\r");
        const std::string field = line.substr(b, e - b + 1);
        double x = 0.0;
        const auto r = std::from_chars(field.data(), field.data() + field.size(), x);
        if (r.ec != std::errc() || r.ptr != field.data() + field.size()) {
            throw InputError(
                fmt::format("{}:{}: '{}' is not a number (one number per line)", name, n, field));
        }
        v.push_back(x);
    }
    return v;
}

int powerlaw(const StatsOptions& o) {
    std::vector<double> data;
    if (o.file == "-") {
        data = read_numbers(std::cin, "<stdin>");
    } else {
        std::ifstream in(o.file);
        if (!in) throw InputError(fmt::format("{}: cannot open", o.file));
        data = read_numbers(in, o.file);
    }
    std::size_t positive = 0;
    for (double x : data) positive += x > 0.0 ? 1 : 0;
    if (positive < o.min_tail) {
        throw InputError(fmt::format("{}: {} positive values, fewer than --min-tail {}", o.file,
                                     positive, o.min_tail));
    }
    analysis::PowerLawAnalysisParams p;
    p.fit.min_tail = o.min_tail;
    p.fit.fixed_xmin = o.xmin;
    p.gof.n_bootstrap = o.bootstrap;
    p.gof.seed = o.seed;
    p.xmax = o.xmax;
    nlohmann::json j = analysis::analyze_power_law(data, p);
    j["file"] = o.file;
    j["n_values"] = data.size();
    j["n_positive"] = positive;
    j["log_histogram"] = analysis::log_histogram(data);
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
}

}  // namespace

void add_stats_command(CLI::App& app, Action& action) {
    auto* stats = app.add_subcommand("stats", "Statistics on a file of numbers");
    stats->require_subcommand(1);
    auto opt = std::make_shared<StatsOptions>();
    auto* cmd = stats->add_subcommand("powerlaw",
                                      "Power-law fit (CSN: MLE, x_min by KS, bootstrap p, LR "
                                      "tests, truncated power law) as JSON");
    cmd->add_option("file", opt->file, "one number per line ('-': stdin)")->required();
    cmd->add_option("--xmax", opt->xmax,
                    "upper bound of the truncated power law (default: largest value)")
        ->check(non_negative_real());
    cmd->add_option("--xmin", opt->xmin, "fix x_min instead of the KS scan")
        ->check(non_negative_real());
    cmd->add_option("--bootstrap", opt->bootstrap, "bootstrap replicates")
        ->capture_default_str()
        ->check(integer_in(1, 1000000));
    cmd->add_option("--min-tail", opt->min_tail, "smallest tail size")
        ->capture_default_str()
        ->check(integer_in(2, 100000000));
    cmd->add_option("--seed", opt->seed, "bootstrap seed")
        ->capture_default_str()
        ->check(seed_number());
    cmd->callback([&action, opt] { action = [opt] { return powerlaw(*opt); }; });
}

}  // namespace granpipe::cli
