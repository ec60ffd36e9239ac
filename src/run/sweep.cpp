#include "run/sweep.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/ensemble.hpp"
#include "run/run_driver.hpp"
#include "run/run_files.hpp"
#include "run/signals.hpp"
#include "run/summary_json.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw EnvironmentError(fmt::format("{}: cannot read", file.string()));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// "line N: 'a' in DIR/sweep.toml, 'b' now" for the first line where a and b differ.
std::string first_difference(const std::string& stored, const std::string& now) {
    std::istringstream a(stored), b(now);
    std::string la, lb;
    for (std::size_t line = 1;; ++line) {
        const bool ha = static_cast<bool>(std::getline(a, la));
        const bool hb = static_cast<bool>(std::getline(b, lb));
        if (!ha && !hb) return "the same lines";
        if (!ha) la = "(end of file)";
        if (!hb) lb = "(end of file)";
        if (!ha || !hb || la != lb)
            return fmt::format("line {}: '{}' there, '{}' in this command's sweep", line, la, lb);
    }
}

/// What a member's directory holds.
enum class MemberState { Missing, Complete, Unanalysed, Interrupted, Unusable };

MemberState member_state(const fs::path& dir) {
    if (!fs::exists(dir)) return MemberState::Missing;
    if (fs::exists(dir / run_files::kSummary)) {
        const RunSummary s = read_run_summary(dir);
        if (s.status == "blew_up") return MemberState::Complete;
        // analysis.json is written whole (atomically) or not at all; the sweep writes it
        // for a run whose own analysis was interrupted, whose summary.json still says so.
        return fs::exists(dir / run_files::kAnalysis) ? MemberState::Complete
                                                      : MemberState::Unanalysed;
    }
    // Every run writes a checkpoint at step 0 before it steps (run/run_in_progress.hpp);
    // without one the run died while it was being made, and starts again.
    return fs::exists(dir / run_files::kCheckpoint) ? MemberState::Interrupted
                                                    : MemberState::Unusable;
}

/// A member that failed: how (its exit status follows) and why.
struct MemberError {
    enum Kind { None, Input, Environment, Other } kind = None;
    std::string what;
};

std::string duration_text(double s) {
    if (s < 60) return fmt::format("{:.0f} s", s);
    if (s < 3600) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
    return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(s, 3600) / 60);
}

}  // namespace

std::string sweep_member_name(const std::string& label, std::size_t point, std::uint64_t seed) {
    if (label.empty()) return fmt::format("seed={}", seed);
    if (label.size() > kLongestMemberLabel) return fmt::format("point-{},seed={}", point, seed);
    return fmt::format("{},seed={}", label, seed);
}

SweepPlan make_sweep_plan(const fs::path& dir, const Config& base, const SweepGrid& grid,
                          const SweepSettings& settings) {
    check_ensemble_seeds(settings.first_seed, settings.seeds);
    if (grid.points() > kMaxSweepMembers / settings.seeds)
        throw InputError(fmt::format("{} grid points times {} seeds: more than {} members",
                                     grid.points(), settings.seeds, kMaxSweepMembers));
    SweepPlan plan;
    plan.directory = dir;
    plan.settings = settings;
    plan.definition = sweep_definition_toml(base, grid, settings);
    for (const SweepAxis& a : grid.axes()) plan.keys.push_back(a.key);
    for (std::size_t p = 0; p < grid.points(); ++p) {
        plan.point_values.push_back(grid.values_at(p));
        const std::string label = grid.label(p);
        for (std::size_t s = 0; s < settings.seeds; ++s) {
            SweepMember m;
            m.point = p;
            m.seed = settings.first_seed + s;
            m.name = sweep_member_name(label, p, m.seed);
            m.config = sweep_member_config(base, grid, p, m.seed);
            plan.members.push_back(std::move(m));
        }
    }
    return plan;
}

void claim_sweep_directory(const SweepPlan& plan) {
    std::set<std::string> names;
    for (const SweepMember& m : plan.members)
        if (!names.insert(m.name).second)
            throw InputError(fmt::format(
                "two members of the sweep would share the directory '{}' (values that differ "
                "only in characters outside [A-Za-z0-9._+=-])",
                m.name));
    const fs::path& dir = plan.directory;
    const fs::path file = dir / kSweepDefinitionFile;
    if (fs::exists(file)) {
        const std::string stored = read_text(file);
        if (stored != plan.definition)
            throw InputError(fmt::format(
                "{} holds a different sweep ({}): {}; give another --out, or remove the "
                "directory to start this sweep there",
                dir.string(), file.string(), first_difference(stored, plan.definition)));
        return;
    }
    if (fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir)))
        throw InputError(
            fmt::format("{} exists and is not a sweep's directory (no {}): give another --out",
                        dir.string(), kSweepDefinitionFile));
    fs::create_directories(dir);
    write_file_atomically(file, plan.definition);
}

bool sweep_member_complete(const fs::path& member_dir) {
    return member_state(member_dir) == MemberState::Complete;
}

SweepProgress run_sweep_members(const SweepPlan& plan, const SweepOptions& o) {
    if (o.jobs < 1) throw InputError("--jobs must be at least 1");
    SweepProgress progress;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < plan.members.size(); ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(o.ranks)) != o.rank) continue;
        ++progress.mine;
        if (sweep_member_complete(plan.directory / plan.members[i].name))
            ++progress.done_before;
        else
            todo.push_back(i);
    }
    const auto start = std::chrono::steady_clock::now();
    const std::size_t jobs = std::min(o.jobs, std::max<std::size_t>(todo.size(), 1));
    // Each member its share of the cores; its bits are the same on any number of threads.
    const int threads_per_member = std::max(1, omp_get_max_threads() / static_cast<int>(jobs));
    std::atomic<std::size_t> next{0};
    std::mutex lock;
    std::size_t finished = 0;
    std::vector<MemberError> errors(todo.size());
    auto report = [&] {  // under `lock`
        if (o.quiet) return;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::size_t done = progress.done_before + finished;
        const std::string eta = finished == 0
                                    ? std::string("?")
                                    : duration_text(elapsed / static_cast<double>(finished) *
                                                    static_cast<double>(todo.size() - finished));
        const std::string who =
            o.ranks > 1 ? fmt::format(" rank {}/{}:", o.rank, o.ranks) : std::string();
        std::fprintf(stderr, "granpipe sweep:%s %zu/%zu members done, elapsed %s, ETA %s\n",
                     who.c_str(), done, progress.mine, duration_text(elapsed).c_str(), eta.c_str());
    };
    auto worker = [&] {
        omp_set_num_threads(threads_per_member);
        for (std::size_t k = next++; k < todo.size(); k = next++) {
            if (pending_stop_signal() != 0) return;
            const SweepMember& m = plan.members[todo[k]];
            const fs::path dir = plan.directory / m.name;
            try {
                RunRequest r;
                r.directory = dir;
                r.quiet = true;
                r.figures = false;
                r.analysis_options = o.analysis;
                const MemberState state = member_state(dir);
                if (state == MemberState::Unanalysed) {
                    write_run_analysis(dir, o.analysis);
                    std::lock_guard guard(lock);
                    ++progress.analysed;
                    ++finished;
                    report();
                    continue;
                }
                if (state == MemberState::Unusable) fs::remove_all(dir);
                r.resume = state == MemberState::Interrupted;
                if (!r.resume) {
                    r.config = m.config;
                    fs::create_directories(dir);
                }
                bool stopped = false;
                try {
                    stopped = execute_run(r).exit_code != 0;
                } catch (const BlowUpError&) {
                    // summary.json records it: a complete member whose regime is a blow-up.
                }
                std::lock_guard guard(lock);
                if (stopped) return;  // a stop signal: resumable, and no more members
                ++(r.resume ? progress.resumed : progress.ran);
                ++finished;
                report();
            } catch (const InputError& e) {
                errors[k] = {MemberError::Input, e.what()};
            } catch (const EnvironmentError& e) {
                errors[k] = {MemberError::Environment, e.what()};
            } catch (const std::exception& e) {
                errors[k] = {MemberError::Other, e.what()};
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    for (std::size_t k = 0; k < todo.size(); ++k) {
        if (errors[k].kind == MemberError::None) continue;
        const std::string what =
            fmt::format("sweep member {}: {}",
                        (plan.directory / plan.members[todo[k]].name).string(), errors[k].what);
        if (errors[k].kind == MemberError::Input) throw InputError(what);
        if (errors[k].kind == MemberError::Environment) throw EnvironmentError(what);
        throw std::runtime_error(what);
    }
    if (const int sig = pending_stop_signal(); sig != 0) progress.exit_code = 128 + sig;
    return progress;
}

}  // namespace granpipe
