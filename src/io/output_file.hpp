#pragma once
// The one way articula writes an output file (PNG frames and sheets, curves, diff images, YAML
// scenes): its folder created if missing, the bytes written under a temporary name in that folder
// and renamed onto the file, so a reader sees the old file or the whole new one and a failure
// leaves nothing behind.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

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
// temporary file beside it (".<name>.tmp-<pid>-<n>"), which is then renamed onto path. On failure
// the temporary is removed and an existing file at path is left untouched.
// Throws EnvironmentError as createFolderFor, or "<subsystem>: cannot write '<path>': <reason>"
// when the path names no file, the folder is not writable, the disk is full or the rename fails.
void writeOutputFile(const std::filesystem::path& path, std::span<const std::byte> bytes,
                     const OutputOptions& options = {});

// Whether `file` is a temporary that writeOutputFile in this process has left (a process stopped
// while writing, e.g. by a signal), by its name.
bool isOwnTemporary(const std::filesystem::path& file);

}  // namespace articula::io
