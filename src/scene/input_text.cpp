#include "scene/input_text.hpp"

#include <system_error>
#include <utility>

#include "common/input_file.hpp"
#include "scene/diagnostics.hpp"

namespace articula::scene::detail {

std::optional<std::string> readInputText(const std::filesystem::path& file, const std::string& what,
                                         std::string& reason) {
  try {
    return readInputFile(file, what);
  } catch (const FileError& e) {
    reason = e.reason();
    return std::nullopt;
  }
}

std::string readSceneInput(const std::filesystem::path& file, const std::string& what, const std::string& missing) {
  std::string reason;
  std::optional<std::string> text = readInputText(file, what, reason);
  if (text) return std::move(*text);
  std::error_code ec;
  Diagnostic d;
  d.where.file = file.string();
  d.message = std::filesystem::symlink_status(file, ec).type() == std::filesystem::file_type::not_found ? missing : reason;
  throw SceneError({std::move(d)});
}

}  // namespace articula::scene::detail
