#pragma once
// Depth as OpenEXR files (through the OpenEXR library): one 32-bit float channel "Z" in metres.
// Written atomically, as PNGs are; no OpenEXR type or exception leaves exr.cpp.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "image/raster.hpp"

namespace articula::io {

struct ExrOptions {
  // String attributes in the header, (name, value), in this order: the render stamp, what the
  // channel holds.
  std::vector<std::pair<std::string, std::string>> attributes;
  bool sync = false;  // as PngOptions::sync
};

// An EXR file's bytes: depth (1 channel) as the FLOAT channel "Z", scan lines top-down
// (INCREASING_Y), lossless ZIP compression, the data window (0, 0)-(width-1, height-1).
// Throws EnvironmentError("exr: ...") if OpenEXR fails, std::invalid_argument for an empty image
// or one of more than one channel.
std::vector<std::uint8_t> encodeExrDepth(const image::DepthImage& depth, const ExrOptions& options = {});

// The same written to path atomically (io/output_file.hpp). Throws EnvironmentError("exr: cannot
// write '<path>': <reason>") as writePng does.
void writeExrDepth(const image::DepthImage& depth, const std::filesystem::path& path, const ExrOptions& options = {});

// Reads the "Z" channel of the EXR file at path as floats. Throws InputError("<path>: not a valid
// EXR depth file: <reason>") if it is missing, corrupt or has no Z channel.
image::DepthImage readExrDepth(const std::filesystem::path& path);

}  // namespace articula::io
