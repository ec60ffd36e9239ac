#include "run/figure_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <system_error>

#include "core/error.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

std::set<std::string> read_manifest(const fs::path& dir) {
    std::set<std::string> names;
    std::ifstream in(dir / FigureDirectory::kManifest);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) names.insert(line);
    return names;
}

void write_manifest(const fs::path& dir, const std::set<std::string>& names) {
    const fs::path file = dir / FigureDirectory::kManifest;
    std::ofstream out(file);
    for (const std::string& n : names) out << n << '\n';
    out.close();
    if (!out) throw EnvironmentError(fmt::format("cannot write {}", file.string()));
}

/// Swaps two directories in one step where the file system can (renameat2); else moves
/// `current` aside first. Returns where the old contents are now.
fs::path swap_into_place(const fs::path& fresh, const fs::path& current) {
    if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, current.c_str(), RENAME_EXCHANGE) == 0)
        return fresh;
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        throw EnvironmentError(fmt::format("cannot put {} in place of {}: {}", fresh.string(),
                                           current.string(), std::strerror(errno)));
    const fs::path aside =
        current.parent_path() / fmt::format(".{}-old-{}", run_files::kFigures, ::getpid());
    std::error_code ec;
    fs::remove_all(aside, ec);
    fs::rename(current, aside, ec);
    if (!ec) fs::rename(fresh, current, ec);
    if (ec)
        throw EnvironmentError(fmt::format("cannot put {} in place of {}: {}", fresh.string(),
                                           current.string(), ec.message()));
    return aside;
}

/// Hidden directories of plots that were killed (their process is gone) are removed;
/// those of a plot still running are left to it.
void remove_abandoned(const fs::path& run_dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
        const std::string name = entry.path().filename().string();
        int pid = 0;
        char kind[4] = {};
        const std::string pattern = fmt::format(".{}-%3[a-z]-%d", run_files::kFigures);
        if (std::sscanf(name.c_str(), pattern.c_str(), kind, &pid) != 2 || pid <= 0) continue;
        if (::kill(pid, 0) != 0 && errno == ESRCH) {
            std::error_code ignored;
            fs::remove_all(entry.path(), ignored);
        }
    }
}

}  // namespace

FigureDirectory::FigureDirectory(const fs::path& run_dir)
    : final_(run_dir / run_files::kFigures),
      staging_(run_dir / fmt::format(".{}-new-{}", run_files::kFigures, ::getpid())) {
    remove_abandoned(run_dir);
    std::error_code ec;
    fs::remove_all(staging_, ec);  // left by a killed process of the same id
    fs::create_directory(staging_, ec);
    if (ec)
        throw EnvironmentError(
            fmt::format("cannot create {}: {}", staging_.string(), ec.message()));
}

std::vector<std::string> FigureDirectory::previous_figures() const {
    const std::set<std::string> names = read_manifest(final_);
    return {names.begin(), names.end()};
}

FigureDirectory::~FigureDirectory() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
}

std::vector<fs::path> FigureDirectory::commit(const std::vector<fs::path>& drawn,
                                              const std::vector<std::string>& keep) {
    std::set<std::string> names;
    for (const fs::path& p : drawn) names.insert(p.filename().string());
    const bool had_old = fs::is_directory(final_);
    // Without a manifest (a directory from before it existed) nothing old counts as ours.
    const std::set<std::string> ours_before =
        had_old ? read_manifest(final_) : std::set<std::string>{};
    std::set<std::string> kept;
    for (const std::string& k : keep)
        if (had_old && !names.count(k) && fs::exists(final_ / k)) kept.insert(k);
    std::set<std::string> manifest = names;
    manifest.insert(kept.begin(), kept.end());
    write_manifest(staging_, manifest);

    if (!had_old) {
        std::error_code ec;
        fs::rename(staging_, final_, ec);
        if (ec)
            throw EnvironmentError(fmt::format("cannot put {} in place of {}: {}",
                                               staging_.string(), final_.string(), ec.message()));
        committed_ = true;
    } else {
        const fs::path old = swap_into_place(staging_, final_);
        committed_ = true;
        // What the old set holds besides stale figures of ours moves across: a user's
        // files, and figures still current.
        bool all_moved = true;
        for (const auto& entry : fs::directory_iterator(old)) {
            const std::string name = entry.path().filename().string();
            if (name == kManifest || names.count(name)) continue;
            if (ours_before.count(name) && !kept.count(name)) continue;
            std::error_code ec;
            fs::rename(entry.path(), final_ / name, ec);
            if (ec) {
                all_moved = false;
                std::fprintf(stderr, "granpipe: warning: %s stays in %s: %s\n", name.c_str(),
                             old.c_str(), ec.message().c_str());
            }
        }
        std::error_code ec;
        if (all_moved) fs::remove_all(old, ec);
    }
    std::vector<fs::path> out;
    for (const fs::path& p : drawn) out.push_back(final_ / p.filename());
    for (const std::string& k : kept) out.push_back(final_ / k);
    return out;
}

}  // namespace granpipe
