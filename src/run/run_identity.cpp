#include "run/run_identity.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/provenance.hpp"
#include "run/run_files.hpp"

namespace granpipe {

RunIdentity new_run_identity(const Config& config) {
    // The id names a run, it does not seed anything: the machine's entropy, not the
    // scenario's generator (which would give two runs of one seed the same id).
    std::random_device entropy;
    std::string id;
    for (int k = 0; k < 4; ++k) id += fmt::format("{:08x}", entropy());
    return {id, config.scenario.name, config.scenario.seed};
}

void write_run_identity(const std::filesystem::path& dir, const RunIdentity& identity) {
    nlohmann::json j;
    j["run_id"] = identity.run_id;
    j["scenario"] = identity.scenario;
    j["seed"] = identity.seed;
    j["granpipe_version"] = GRANPIPE_VERSION;
    j["created_utc"] = utc_iso8601(std::chrono::system_clock::now());
    write_file_atomically(dir / run_files::kRun, j.dump(2) + "\n");
}

RunIdentity read_run_identity(const std::filesystem::path& dir) {
    const std::filesystem::path path = dir / run_files::kRun;
    std::ifstream in(path);
    if (!in)
        throw InputError(fmt::format(
            "{}: missing: the directory does not say which run it holds, so its checkpoint "
            "cannot be checked (a directory of a granpipe without run ids, or not a run "
            "directory)",
            path.string()));
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    const bool ok = j.is_object() && j.contains("run_id") && j["run_id"].is_string() &&
                    j.contains("scenario") && j["scenario"].is_string() && j.contains("seed") &&
                    j["seed"].is_number_unsigned();
    if (!ok)
        throw InputError(fmt::format(
            "{}: not a run identity (expected \"run_id\", \"scenario\", \"seed\")", path.string()));
    return {j["run_id"].get<std::string>(), j["scenario"].get<std::string>(),
            j["seed"].get<std::uint64_t>()};
}

std::string describe(const RunIdentity& identity) {
    return fmt::format("run {} (scenario '{}', seed {})", identity.run_id, identity.scenario,
                       identity.seed);
}

}  // namespace granpipe
