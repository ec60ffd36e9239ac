#include "cli/run_directory.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "core/error.hpp"
#include "run/new_run_directory.hpp"
#include "run/run_files.hpp"
#include "scenario/config_loader.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

fs::path create_run_directory(const std::string& requested, const std::string& scenario_name) {
    if (!requested.empty()) {
        create_new_run_directory(requested, "--out " + requested);
        return requested;
    }
    const std::time_t now = std::time(nullptr);
    const std::string stamp = fmt::format("{:%Y%m%d-%H%M%S}", fmt::gmtime(now));
    const fs::path base = fs::path("runs") / fmt::format("{}-{}", scenario_name, stamp);
    fs::path dir = base;
    for (int k = 2; fs::exists(dir); ++k) dir = base.string() + fmt::format("-{}", k);
    fs::create_directories(dir);
    return dir;
}

namespace {

namespace rf = run_files;

/// The files a run writes, in the order it writes them.
constexpr const char* kRunFiles[] = {rf::kConfig,   rf::kEnergies,   rf::kDensity, rf::kProfile,
                                     rf::kWindows,  rf::kCheckpoint, rf::kFinal,   rf::kFinalData,
                                     rf::kAnalysis, rf::kSummary};
constexpr const char* kRunFolders[] = {rf::kSnapshots, rf::kTrajectory, rf::kFigures};

bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

std::string part_name(const char* name) {
    return std::string(name) + ".part";
}

struct Listing {
    std::vector<std::string> present, unfinished, missing, other;
};

Listing list_run_directory(const fs::path& dir) {
    Listing l;
    std::vector<std::string> known;
    for (const char* name : kRunFiles) {
        known.push_back(name);
        known.push_back(part_name(name));
        if (is_file(dir / name))
            l.present.push_back(name);
        else if (is_file(dir / part_name(name)))
            l.unfinished.push_back(part_name(name));
        else
            l.missing.push_back(name);
    }
    for (const char* folder : kRunFolders) {
        known.push_back(folder);
        std::error_code ec;
        if (!fs::is_directory(dir / folder, ec)) continue;
        const auto entries =
            std::distance(fs::directory_iterator(dir / folder, ec), fs::directory_iterator());
        l.present.push_back(
            fmt::format("{}/ ({} file{})", folder, entries, entries == 1 ? "" : "s"));
    }
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (std::find(known.begin(), known.end(), name) == known.end()) l.other.push_back(name);
    }
    std::sort(l.other.begin(), l.other.end());
    return l;
}

bool has(const std::vector<std::string>& names, const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

/// "checkpoints every N steps" from the run's own config.toml, if it reads.
std::string checkpoint_interval(const fs::path& dir) {
    try {
        const auto steps = load_config_file(dir / rf::kConfig).output.checkpoint_every;
        return steps > 0 ? fmt::format(" (it checkpoints every {} steps)", steps)
                         : std::string(" (it writes no periodic checkpoints)");
    } catch (const std::exception&) {
        return {};
    }
}

/// What state of a run the listing shows, and what to do next.
std::string diagnosis(const fs::path& dir, const Listing& l) {
    const std::string d = dir.string();
    if (has(l.present, rf::kSummary)) return "It holds a complete run.";
    if (!has(l.present, rf::kConfig)) {
        if (has(l.other, "ensemble.json"))
            return fmt::format("It is an ensemble directory: its runs are {}/seed-<S>/.", d);
        return "That is not what a granpipe run writes (a run writes config.toml first).";
    }
    const bool killed = !l.unfinished.empty();
    if (!has(l.present, rf::kCheckpoint))
        return fmt::format(
            "The run stopped before its first checkpoint{}: killed (e.g. SIGKILL), or still "
            "running; nothing to resume from. Start it again with `granpipe run {}/{} --out "
            "NEW_DIR`.",
            checkpoint_interval(dir), d, rf::kConfig);
    if (killed)
        return fmt::format(
            "The run was killed after a checkpoint (the .part tables are unfinished), or is "
            "still running: `granpipe run --resume {}` continues it.",
            d);
    return fmt::format(
        "The run was interrupted (Ctrl-C or SIGTERM): `granpipe run --resume {}` continues it.", d);
}

std::string joined(const std::vector<std::string>& names) {
    return names.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

std::string describe_run_directory(const fs::path& dir) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) return fmt::format("{} does not exist.", dir.string());
    if (!fs::is_directory(dir, ec)) return fmt::format("{} is not a directory.", dir.string());
    if (fs::is_empty(dir, ec)) return fmt::format("{} is empty.", dir.string());
    const Listing l = list_run_directory(dir);
    std::string text = l.present.empty()
                           ? fmt::format("{} holds none of the files a run writes", dir.string())
                           : fmt::format("{} holds {}", dir.string(), joined(l.present));
    if (!l.unfinished.empty()) text += fmt::format("; unfinished: {}", joined(l.unfinished));
    if (!l.other.empty()) text += fmt::format("; other entries: {}", joined(l.other));
    text += fmt::format("; missing: {}. ", joined(l.missing));
    return text + diagnosis(dir, l);
}

void require_run_files(const fs::path& dir, std::string_view use,
                       std::initializer_list<const char*> needed) {
    std::vector<std::string> absent;
    for (const char* name : needed) {
        if (is_file(dir / name)) continue;
        // Something else under the name (a directory, a socket): the machine's state, not
        // the user's command, is wrong.
        std::error_code ec;
        if (fs::exists(dir / name, ec)) {
            throw EnvironmentError(fmt::format(
                "{} {}: {} is {}, not a file", use, dir.string(), name,
                fs::is_directory(dir / name, ec) ? "a directory" : "not a regular file"));
        }
        absent.push_back(name);
    }
    if (absent.empty()) return;
    throw InputError(fmt::format("{} {}: needs {}, which {} not there. {}", use, dir.string(),
                                 joined(absent), absent.size() == 1 ? "is" : "are",
                                 describe_run_directory(dir)));
}

}  // namespace granpipe::cli
