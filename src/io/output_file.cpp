#include "io/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <set>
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
  // Opens the first of name(0), name(1), ... that does not exist: a temporary of that name is
  // another process's, or one that an earlier process with this one's PID left (PID 1 in every
  // container), never one of this process's.
  template <typename Name>
  explicit TemporaryFile(Name name) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      name_ = name();
      fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      error_ = fd_ < 0 ? errno : 0;
      if (error_ != EEXIST) break;
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (owned_ && error_ == 0) ::unlink(name_.c_str());
  }

  int openError() const { return error_; }
  const fs::path& name() const { return name_; }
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

// The PID of a temporary named ".<file>.tmp-<pid>-<n>" for a file in `files`, or nothing.
std::optional<long> temporaryOwner(const std::string& name, const std::set<std::string>& files) {
  const std::size_t at = name.rfind(".tmp-");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2 || !files.contains(name.substr(1, at - 1)))
    return std::nullopt;
  const std::size_t dash = name.find('-', at + 5);
  const std::string pid = name.substr(at + 5, dash == std::string::npos ? std::string::npos : dash - at - 5);
  if (dash == std::string::npos || pid.empty() || pid.size() > 9 || dash + 1 == name.size() ||
      pid.find_first_not_of("0123456789") != std::string::npos ||
      name.find_first_not_of("0123456789", dash + 1) != std::string::npos)
    return std::nullopt;
  return std::stol(pid);
}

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
  TemporaryFile file([&] { return temporaryName(path); });
  const fs::path& temporary = file.name();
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

void InputFiles::add(const fs::path& file) {
  struct stat status {};
  if (::stat(file.c_str(), &status) == 0) files_.push_back({status.st_dev, status.st_ino, file});
}

void InputFiles::refuse(const fs::path& output, std::string_view option) const {
  struct stat status {};
  if (files_.empty() || ::stat(output.c_str(), &status) != 0) return;
  for (const Entry& input : files_)
    if (input.device == status.st_dev && input.inode == status.st_ino)
      throw InputError(std::string(option) + " '" + output.string() + "' is the input '" + input.file.string() +
                       "': articula does not write over what it reads (name another file)");
}

std::size_t removeStaleTemporaries(const fs::path& folder, const std::set<std::string>& files) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::optional<long> pid = temporaryOwner(entry.path().filename().string(), files);
    // kill(pid, 0) fails with ESRCH for a process that does not exist (EPERM: it does).
    if (!pid || (*pid != ::getpid() && !(::kill(static_cast<pid_t>(*pid), 0) != 0 && errno == ESRCH))) continue;
    if (::unlink(entry.path().c_str()) == 0) ++removed;
  }
  return removed;
}

bool isOwnTemporary(const fs::path& file) {
  const std::string name = file.filename().string();
  const std::string mark = temporaryMark();
  const std::size_t at = name.rfind(mark);
  return name.size() > 1 && name[0] == '.' && at != std::string::npos && at > 1 &&
         name.find_first_not_of("0123456789", at + mark.size()) == std::string::npos && name.size() > at + mark.size();
}

}  // namespace articula::io
