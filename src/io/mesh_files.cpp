#include "io/mesh_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/MemoryIOWrapper.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "common/path_inside.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

std::string errorText(int error) { return std::system_category().message(error); }

// What a file that is not a regular one is, for the message; empty for a regular file.
std::string kindOf(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return {};
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a file";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// Where the file open on fd really is: the kernel's name for it. Without /proc, the canonical
// path, if it is the same file (device and inode) as the one open; else nothing.
std::optional<fs::path> realPathOf(int fd, const std::string& path, const struct stat& opened) {
  std::error_code ec;
  const fs::path link = fs::read_symlink("/proc/self/fd/" + std::to_string(fd), ec);
  if (!ec && link.is_absolute()) return link;
  const fs::path canonical = fs::canonical(path, ec);
  struct stat st {};
  if (ec || ::stat(canonical.c_str(), &st) != 0 || st.st_dev != opened.st_dev || st.st_ino != opened.st_ino)
    return std::nullopt;
  return canonical;
}

// The path as the message names it: absolute, without `.` and `..` (what the kernel opened may
// differ where a `..` follows a symbolic link: the outside message names the real file).
std::string shown(const std::string& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal().string();
}

std::string gib(std::uint64_t bytes) { return std::to_string(bytes >> 30) + " GiB"; }

class DoorIoSystem : public Assimp::IOSystem {
 public:
  explicit DoorIoSystem(MeshFiles& files) : files_(files) {}

  bool Exists(const char* file) const override { return files_.exists(file); }
  char getOsSeparator() const override { return '/'; }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    // assimp's importers only read; nothing is ever written through this door.
    if (mode != nullptr && std::strpbrk(mode, "wa+") != nullptr) return nullptr;
    const MeshFileRead r = files_.read(file);
    if (r.bytes == nullptr) return nullptr;
    return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(r.bytes->data()), r.bytes->size(),
                                      false);
  }

  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  MeshFiles& files_;
};

}  // namespace

MeshFiles::MeshFiles(const std::vector<fs::path>& folders) {
  std::error_code ec;
  for (const fs::path& folder : folders) folders_.push_back(fs::weakly_canonical(fs::absolute(folder, ec), ec));
}

bool MeshFiles::exists(const std::string& path) const {
  struct stat st {};
  return read_.count(path) > 0 || ::stat(path.c_str(), &st) == 0;
}

MeshFileRead MeshFiles::read(const std::string& path) {
  if (const auto it = read_.find(path); it != read_.end()) return it->second;
  MeshFileRead& result = read_[path];
  const auto refuse = [&](std::string clause) {
    result.refused = std::move(clause);
    if (!firstRefusal_) firstRefusal_.emplace(path, *result.refused);
    return result;
  };
  // Not even opened when it is no regular file: opening some devices does something.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    result.notRegular = kindOf(st);
    return refuse(shown(path) + " is " + result.notRegular + ", not a regular file");
  }
  // O_NONBLOCK: a FIFO put there since the stat above opens at once instead of waiting for a writer.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    result.error = errorText(errno);
    return result;
  }
  if (afterOpenForTesting) afterOpenForTesting(path);
  // From here on, the file is the one open on fd, whatever happens to the path.
  if (::fstat(fd.get(), &st) != 0) {
    result.error = errorText(errno);
    return result;
  }
  if (!S_ISREG(st.st_mode)) {
    result.notRegular = kindOf(st);
    return refuse(shown(path) + " is " + result.notRegular + ", not a regular file");
  }
  const std::optional<fs::path> real = realPathOf(fd.get(), path, st);
  if (!real) return refuse(shown(path) + " changed while it was opened");
  if (folders_.empty()) folders_.push_back(real->parent_path());
  if (std::none_of(folders_.begin(), folders_.end(), [&](const fs::path& f) { return isInsideFolder(*real, f); }))
    return refuse(real->string() + " is outside the folders the scene may read; --allow-path " +
                  real->parent_path().string() + " would allow it");
  const auto tooLarge = [&](std::uint64_t size) {
    return refuse(shown(path) + " has " + std::to_string(size) + " bytes, more than the limit of " +
                  gib(kMaxMeshFileBytes) + " for one file of a mesh");
  };
  if (static_cast<std::uint64_t>(st.st_size) > kMaxMeshFileBytes) return tooLarge(static_cast<std::uint64_t>(st.st_size));
  std::string& bytes = bytes_[path];
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      result.error = errorText(errno);
      bytes_.erase(path);
      return result;
    }
    if (n == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > kMaxMeshFileBytes) {  // it grew while being read
      const std::uint64_t size = bytes.size();
      bytes_.erase(path);
      return tooLarge(size);
    }
  }
  result.bytes = &bytes;
  return result;
}

Assimp::IOSystem* MeshFiles::newIoSystem() { return new DoorIoSystem(*this); }

}  // namespace articula::io
