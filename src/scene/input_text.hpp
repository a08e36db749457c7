#pragma once
// Internal to the scene module: the text of a file a scene reads (the scene itself, a URDF, a
// trajectory), through common/input_file.hpp: a FIFO, a device (/dev/zero), a socket or a folder
// is refused before anything is read, and nothing over kMaxInputFileBytes is read.
#include <filesystem>
#include <optional>
#include <string>

namespace articula::scene::detail {

// The file's text, or nothing with `reason` set: "cannot read <what>: <strerror>" or "cannot read
// <what>: it is a FIFO, not a regular file" (a folder, a character device, ...).
std::optional<std::string> readInputText(const std::filesystem::path& file, const std::string& what,
                                         std::string& reason);

// The text of a file given on the command line. Throws SceneError with one diagnostic for the
// file: `missing` when there is no such file, else readInputText's reason.
std::string readSceneInput(const std::filesystem::path& file, const std::string& what, const std::string& missing);

}  // namespace articula::scene::detail
