#include "io/read_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "common/error.hpp"

namespace articula::io {

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path, std::string_view what) {
  std::vector<std::uint8_t> bytes;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fileError(path, "cannot read " + std::string(what) + ": " + std::system_category().message(errno));
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      fileError(path, "cannot read " + std::string(what) + ": " + std::system_category().message(error));
    }
    if (n == 0) break;
    try {
      bytes.insert(bytes.end(), buffer, buffer + n);
    } catch (...) {
      ::close(fd);
      throw;
    }
  }
  ::close(fd);
  return bytes;
}

}  // namespace articula::io
