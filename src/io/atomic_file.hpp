// Crash-safe output: every file granpipe writes goes to `<path>.part` first and is
// renamed into place only when complete, so a crash never leaves a truncated file
// under the real name.
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>

namespace granpipe {

/// A file written through a temporary `<target>.part` in the same directory. commit()
/// flushes, fsyncs and renames it onto the target (atomic on POSIX); destroying an
/// uncommitted AtomicFile removes the temporary. Failures to open, write, fsync or
/// rename throw EnvironmentError naming the file and the cause (a full disk, a read-only
/// or missing directory, a directory in the way).
class AtomicFile {
  public:
    /// Opens (truncates) `<target>.part` for writing; the directory must exist.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(AtomicFile&& other) noexcept;
    AtomicFile& operator=(AtomicFile&&) = delete;
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// The stream to write to (binary mode, no newline translation).
    std::ostream& stream() { return out_; }

    /// Makes the content durable under the target name. Call once.
    void commit();

    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temp_path() const { return temp_; }

    /// `<target>.part`: where an AtomicFile for `target` writes.
    static std::filesystem::path temp_path_for(const std::filesystem::path& target);

  private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    std::ofstream out_;
    bool committed_ = false;
};

/// Writes `content` to `path` atomically (AtomicFile + commit).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// fsync()s the file or directory at `path`; throws EnvironmentError on failure.
void sync_path(const std::filesystem::path& path);

/// Throws EnvironmentError "cannot rename 'from' to 'to': <cause>".
[[noreturn]] void throw_rename_error(const std::filesystem::path& from,
                                     const std::filesystem::path& to, const std::error_code& ec);

}  // namespace granpipe
