#pragma once
// Whole input files into memory, for the decoders (PNG, JPEG) that read from memory.
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace articula::io {

// Every byte of the file at path, through common/input_file.hpp's InputFile: a FIFO, a device,
// a socket or a folder is refused before anything is read, and so is a file over
// kMaxInputFileBytes (1 GiB). Throws FileError("<path>: cannot read <what>: <strerror>") when it
// cannot be opened or read, ("... cannot read <what>: it is a FIFO, not a regular file") for what
// is not a regular file (what names the kind of file: "PNG", "texture").
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path, std::string_view what);

}  // namespace articula::io
