#pragma once
// Whole input files into memory, for the decoders (PNG, JPEG) that read from memory.
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace articula::io {

// Every byte of the file at path. Throws InputError("<path>: cannot read <what>: <strerror>")
// when it cannot be opened or read (what names the kind of file: "PNG", "texture").
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path, std::string_view what);

}  // namespace articula::io
