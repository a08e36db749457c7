#include "io/read_file.hpp"

#include "common/input_file.hpp"

namespace articula::io {

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path, std::string_view what) {
  return InputFile(path, std::string(what)).readAll<std::vector<std::uint8_t>>();
}

}  // namespace articula::io
