#pragma once
// The one way articula writes an output file (PNG frames and their passes, EXR depth, JSON
// sidecars): the bytes written under a temporary name in the file's folder and renamed onto the
// file, so a reader sees the old file or the whole new one and a failure leaves nothing behind.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

namespace articula::io {

struct OutputOptions {
  // How a write error's message starts ("png: cannot write ...").
  std::string_view subsystem = "output";
  // fsync the temporary file before the rename, so that the file survives a power loss.
  bool sync = false;
  // Test hook: the write fails with ENOSPC ("No space left on device") once this many bytes have
  // reached the temporary file, as on a full disk. Never set outside tests.
  std::optional<std::size_t> failAfterBytesForTesting;
};

// Writes bytes to path atomically: the bytes go to a temporary file beside it
// (".<name>.tmp-<pid>-<n>"), which is then renamed onto path. On failure the temporary is removed
// and an existing file at path is left untouched.
// Throws EnvironmentError("<subsystem>: cannot write '<path>': <reason>") when the path names no
// file, the folder is missing or not writable, the disk is full or the rename fails.
void writeOutputFile(const std::filesystem::path& path, std::span<const std::byte> bytes,
                     const OutputOptions& options = {});

}  // namespace articula::io
