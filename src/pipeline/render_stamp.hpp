#pragma once
// The stamp every rendered frame carries (a PNG tEXt chunk): what the frame is made from besides
// its number, so that a resumed render keeps a frame on disk only if it would come out the same.
#include <filesystem>
#include <string>

#include "io/png.hpp"
#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// The tEXt keyword the stamp is stored under.
inline constexpr const char* kStampKeyword = "articula";

// "articula <version> render <16 hex digits>": a fingerprint (not a defence against forgery) of
// articula's version, the scene file's text (its fingerprint), the meshes as loaded, and the render and PNG
// settings (with showFrames, the links whose frames are shown too). Equal inputs give equal stamps.
std::string renderStamp(const scene::Scene& scene, const Stage& stage, const render::Settings& settings,
                        const io::PngOptions& png);

// Whether the PNG at path carries this stamp, i.e. is a frame this run would write as it is.
// False for a missing, unreadable or unstamped file.
bool isCurrentFrame(const std::filesystem::path& path, const std::string& stamp);

}  // namespace articula::pipeline
