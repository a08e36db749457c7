#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "common/error.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

std::string errnoText(int error) {
  return std::system_category().message(error);
}

// Owns a file descriptor and, until released, the temporary file's name: destruction closes the
// descriptor and removes the temporary, so no failure path can leave either behind.
class TemporaryFile {
 public:
  explicit TemporaryFile(fs::path name) : name_(std::move(name)) {
    fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) error_ = errno;
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (owned_ && error_ == 0) ::unlink(name_.c_str());
  }

  int openError() const { return error_; }
  // Returns 0 or an errno value.
  int write(const std::byte* data, std::size_t size, std::optional<std::size_t> failAfter) {
    std::size_t written = 0;
    while (written < size) {
      std::size_t chunk = size - written;
      if (failAfter) {
        if (written >= *failAfter) return ENOSPC;
        chunk = std::min(chunk, *failAfter - written);
      }
      const ssize_t n = ::write(fd_, data + written, chunk);
      if (n < 0) {
        if (errno == EINTR) continue;
        return errno;
      }
      written += static_cast<std::size_t>(n);
    }
    return 0;
  }
  int sync() { return ::fsync(fd_) == 0 ? 0 : errno; }
  // close() can report a deferred write error (NFS, quota), so it is checked, not left to the
  // destructor.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }
  void release() { owned_ = false; }

 private:
  fs::path name_;
  int fd_ = -1;
  int error_ = 0;
  bool owned_ = true;
};

std::atomic<unsigned> temporaryCounter{0};

// ".tmp-<pid>-": what every temporary of this process has after its file's name.
std::string temporaryMark() {
  return ".tmp-" + std::to_string(::getpid()) + "-";
}

fs::path temporaryName(const fs::path& path) {
  // Appended piece by piece: g++ 12 gives a false -Wrestrict for "." + std::string.
  std::string name(".");
  name += path.filename().string();
  name += temporaryMark();
  name += std::to_string(temporaryCounter.fetch_add(1));
  return path.parent_path() / name;
}

}  // namespace

void createFolderFor(const fs::path& file) {
  const fs::path folder = fs::absolute(file).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw EnvironmentError("output: cannot create the folder '" + folder.string() + "': " + ec.message());
}

void writeOutputFile(const fs::path& path, std::span<const std::byte> bytes, const OutputOptions& options) {
  const auto fail = [&](const std::string& reason) {
    throw EnvironmentError(std::string(options.subsystem) + ": cannot write '" + path.string() + "': " + reason);
  };
  if (path.filename().empty()) fail("the path names no file");
  // rename(2) would replace a device or a FIFO with a regular file: as root, `-o /dev/null` would
  // destroy /dev/null. A folder in the file's place fails at the rename, as before.
  std::error_code statusError;
  const fs::file_status status = fs::status(path, statusError);
  if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
    const char* kind = fs::is_character_file(status) ? "a character device"
                       : fs::is_block_file(status)   ? "a block device"
                       : fs::is_fifo(status)         ? "a FIFO"
                       : fs::is_socket(status)       ? "a socket"
                                                     : "not a regular file";
    throw InputError(std::string(options.subsystem) + ": '" + path.string() + "' is " + kind +
                     ", not a file articula writes: refusing to replace it (name a new or a regular file)");
  }
  createFolderFor(path);
  const fs::path temporary = temporaryName(path);
  TemporaryFile file(temporary);
  if (file.openError() != 0) fail(errnoText(file.openError()));
  if (const int e = file.write(bytes.data(), bytes.size(), options.failAfterBytesForTesting)) fail(errnoText(e));
  if (options.sync) {
    if (const int e = file.sync()) fail(errnoText(e));
  }
  if (const int e = file.close()) fail(errnoText(e));
  // rename(2) replaces path atomically: readers see the old file or the whole new one.
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) fail(ec.message());
  file.release();
}

bool isOwnTemporary(const fs::path& file) {
  const std::string name = file.filename().string();
  const std::string mark = temporaryMark();
  const std::size_t at = name.rfind(mark);
  return name.size() > 1 && name[0] == '.' && at != std::string::npos && at > 1 &&
         name.find_first_not_of("0123456789", at + mark.size()) == std::string::npos && name.size() > at + mark.size();
}

}  // namespace articula::io
