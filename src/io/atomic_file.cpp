// AtomicFile: write to <target>.part, fsync, rename.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace granpipe {
namespace {

[[noreturn]] void throw_errno(const std::string& what, const std::filesystem::path& path,
                              int error) {
    throw EnvironmentError(what + " '" + path.string() + "': " + std::strerror(error));
}

}  // namespace

void throw_rename_error(const std::filesystem::path& from, const std::filesystem::path& to,
                        const std::error_code& ec) {
    throw EnvironmentError("cannot rename '" + from.string() + "' to '" + to.string() +
                           "': " + ec.message());
}

std::filesystem::path AtomicFile::temp_path_for(const std::filesystem::path& target) {
    std::filesystem::path temp = target;
    temp += ".part";
    return temp;
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temp_(temp_path_for(target_)) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw_errno("cannot write", temp_, errno);
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)),
      temp_(std::move(other.temp_)),
      out_(std::move(other.out_)),
      committed_(other.committed_) {
    other.committed_ = true;  // the moved-from object owns nothing to clean up
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
}

void sync_path(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw_errno("cannot open for fsync", path, errno);
    // fsync works on the inode, so a second descriptor flushes what the stream wrote.
    const int rc = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // Some file systems refuse fsync on directories; the rename is still atomic.
    if (rc != 0 && error != EINVAL && error != EROFS) throw_errno("cannot fsync", path, error);
}

void AtomicFile::commit() {
    if (committed_) return;
    out_.flush();
    if (!out_) throw_errno("cannot write", temp_, errno ? errno : EIO);
    out_.close();
    if (out_.fail()) throw_errno("cannot close", temp_, errno ? errno : EIO);
    sync_path(temp_);
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    if (ec) throw_rename_error(temp_, target_, ec);
    committed_ = true;
    const std::filesystem::path dir =
        target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
    sync_path(dir);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
    AtomicFile file(path);
    file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
    file.commit();
}

}  // namespace granpipe
