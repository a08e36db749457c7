#pragma once
// Reading a file the user named, whole, without hanging or running out of memory on what is not
// a file: it is opened without blocking (a FIFO with no writer would block the open), the opened
// descriptor is checked to be a regular file (a FIFO, a device such as /dev/zero, a socket or a
// folder is refused before a byte is read), and at most kMaxInputFileBytes are read from it.
// Header-only, so that every module that reads files (scene, io) shares it without a dependency.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "common/error.hpp"

namespace articula {

// The most bytes articula reads of one input file into memory (1 GiB): more than any scene,
// URDF, trajectory or image it can use, less than a 64-bit machine's memory. A file that grows
// past it while it is read is refused the same way. The bounds on what may be in a file (scene
// size, image pixels) are the readers' own, and smaller.
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t{1} << 30;

// What a file that is not regular is, for messages: "a FIFO", "a character device", "a folder".
inline std::string fileKindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// An input file open for reading: a regular file, checked on the descriptor itself (what was
// opened is what is read, whatever the path names a moment later).
class InputFile {
 public:
  // Opens path. Throws FileError(path, "cannot read <what>: <strerror>") if it cannot be opened,
  // FileError(path, "cannot read <what>: it is a FIFO, not a regular file") (a folder, a
  // character device, ...) if it is not a regular file.
  InputFile(const std::filesystem::path& path, const std::string& what) : path_(path), what_(what) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) fail(std::system_category().message(errno));
    struct stat status {};
    if (::fstat(fd_, &status) != 0) {
      const int error = errno;
      ::close(fd_);
      fail(std::system_category().message(error));
    }
    if (!S_ISREG(status.st_mode)) {
      ::close(fd_);
      fail("it is " + fileKindOf(status.st_mode) + ", not a regular file");
    }
    size_ = static_cast<std::uint64_t>(status.st_size);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() { ::close(fd_); }

  int descriptor() const { return fd_; }

  // Every byte of the file, appended to a string or byte vector. Throws FileError(path, "cannot
  // read <what>: <strerror>") on a read error and ("cannot read <what>: it is larger than the
  // 1 GiB articula reads of a file") past kMaxInputFileBytes.
  template <typename Bytes>
  Bytes readAll() {
    Bytes bytes;
    if (size_ > kMaxInputFileBytes) tooLarge();
    bytes.reserve(static_cast<std::size_t>(size_));
    char buffer[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail(std::system_category().message(errno));
      }
      if (n == 0) break;
      if (bytes.size() + static_cast<std::size_t>(n) > kMaxInputFileBytes) tooLarge();
      bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { fileError(path_, "cannot read " + what_ + ": " + reason); }
  [[noreturn]] void tooLarge() const { fail("it is larger than the 1 GiB articula reads of a file"); }

  std::filesystem::path path_;
  std::string what_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// Every byte of the input file at path, as InputFile reads it.
inline std::string readInputFile(const std::filesystem::path& path, const std::string& what) {
  return InputFile(path, what).readAll<std::string>();
}

}  // namespace articula
