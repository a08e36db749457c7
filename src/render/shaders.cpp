#include "render/shaders.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace articula::render {
namespace {

constexpr std::pair<std::string_view, std::string_view> kShaders[] = {
#include "embedded_shaders.inc"
};

}  // namespace

std::string_view embeddedShader(std::string_view name) {
  for (const auto& [file, text] : kShaders)
    if (file == name) return text;
  throw std::out_of_range("render: no embedded shader '" + std::string(name) + "'");
}

}  // namespace articula::render
