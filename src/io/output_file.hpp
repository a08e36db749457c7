#pragma once
// The one way articula writes an output file (PNG frames and sheets, curves, diff images, YAML
// scenes): its folder created if missing, the bytes written under a temporary name in that folder
// and renamed onto the file, so a reader sees the old file or the whole new one and a failure
// leaves nothing behind.
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace articula::io {

struct OutputOptions {
  // How a write error's message starts ("png: cannot write ..."); the folder's is always "output".
  std::string_view subsystem = "output";
  // fsync the temporary file before the rename, so that the file survives a power loss.
  bool sync = false;
  // Test hook: the write fails with ENOSPC ("No space left on device") once this many bytes have
  // reached the temporary file, as on a full disk. Never set outside tests.
  std::optional<std::size_t> failAfterBytesForTesting;
};

// Creates the folder that `file` is in, and its parents, unless it exists.
// Throws EnvironmentError("output: cannot create the folder '<absolute folder>': <reason>").
void createFolderFor(const std::filesystem::path& file);

// Writes bytes to path atomically, its folder created first (createFolderFor): the bytes go to a
// temporary file beside it (".<name>.tmp-<pid>-<n>", the first n not taken, so a stale temporary
// of an earlier process with the same PID is never in the way), which is then renamed onto path. On failure
// the temporary is removed and an existing file at path is left untouched.
// Throws EnvironmentError as createFolderFor, or "<subsystem>: cannot write '<path>': <reason>"
// when the path names no file, the folder is not writable, the disk is full or the rename fails.
void writeOutputFile(const std::filesystem::path& path, std::span<const std::byte> bytes,
                     const OutputOptions& options = {});

// The files a command reads, so that none of its outputs replaces one: `compare a.png b.png
// --diff b.png`, `curves s.yaml -o s.yaml`, `render s.json --reference ref --report s.json`.
// Files are told apart by device and inode, so a symbolic link, a hard link, `./` or `..`
// leading to an input is that input.
class InputFiles {
 public:
  // Remembers file as an input; one that does not exist (yet) is no input and is ignored.
  void add(const std::filesystem::path& file);
  // Throws InputError("<option> '<output>' is the input '<input>': articula does not write over
  // what it reads (name another file)") when output exists and is one of the inputs.
  void refuse(const std::filesystem::path& output, std::string_view option) const;

 private:
  struct Entry {
    dev_t device;
    ino_t inode;
    std::filesystem::path file;
  };
  std::vector<Entry> files_;
};

// Removes the temporaries that writeOutputFile left in folder (".<name>.tmp-<pid>-<n>") for the
// files named in `files` (names, not paths) by a process that is no longer running, or by an
// earlier process with this one's PID (which this process's writes would never collide with
// anyway): what a killed run leaves. Another running process's are left alone. Returns how many
// were removed.
std::size_t removeStaleTemporaries(const std::filesystem::path& folder, const std::set<std::string>& files);

// Whether `file` is a temporary that writeOutputFile in this process has left (a process stopped
// while writing, e.g. by a signal), by its name.
bool isOwnTemporary(const std::filesystem::path& file);

}  // namespace articula::io
