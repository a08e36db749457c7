#pragma once
// GLSL sources from shaders/, embedded into the library at build time.
#include <string_view>

namespace articula::render {

// The text of shaders/NAME (e.g. "mesh.frag"). Throws std::out_of_range for a name that was not
// embedded: a programmer error, since every name is a literal in render's code.
std::string_view embeddedShader(std::string_view name);

}  // namespace articula::render
