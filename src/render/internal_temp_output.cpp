#include "render/internal_temp_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <system_error>

namespace granpipe::render::internal {

namespace {
std::atomic<unsigned> temp_counter{0};
}

TempOutput::TempOutput(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
    const std::string name = fmt::format(".{}.tmp-{}-{}{}", final_path_.stem().string(), ::getpid(),
                                         temp_counter++, final_path_.extension().string());
    temp_path_ = final_path_.parent_path() / name;
}

TempOutput::~TempOutput() {
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temp_path_, ignored);
    }
}

void TempOutput::commit() {
    std::error_code ec;
    std::filesystem::rename(temp_path_, final_path_, ec);
    if (ec) {
        throw std::runtime_error(fmt::format("cannot move {} into place as {}: {}",
                                             temp_path_.string(), final_path_.string(),
                                             ec.message()));
    }
    committed_ = true;
}

}  // namespace granpipe::render::internal
