#pragma once
// The stamp every rendered frame carries (a PNG tEXt chunk): what the frame is made from besides
// its number, so that a resumed render keeps a frame on disk only if it would come out the same.
#include <filesystem>
#include <string>

#include "io/png.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// The tEXt keyword the stamp is stored under.
inline constexpr const char* kStampKeyword = "articula";

// "articula <version> render <16 hex digits>": a fingerprint (not a defence against forgery) of
// articula's version, the scene file's text (its fingerprint), the meshes as loaded, the render
// and PNG settings (with showFrames, the links whose frames are shown too), and what else a frame
// writes (its passes, their formats, the sidecar; a render of colour alone has the stamp it had
// before passes existed), and `view`: what picks the frame's camera and pose beyond the scene
// (the camera's name, command-line overrides, a still's time and joints; empty for the default
// camera of a one-camera scene, whose renders keep the stamps they had). Equal inputs give equal
// stamps.
std::string renderStamp(const scene::Scene& scene, const Stage& stage, const render::Settings& settings,
                        const io::PngOptions& png, const OutputSettings& outputs = {},
                        const std::string& view = {});

// Whether the PNG at path carries this stamp and is whole (io::isWholePng), i.e. is a frame this
// run would write as it is. False for a missing, unreadable, unstamped or truncated file.
bool isCurrentFrame(const std::filesystem::path& path, const std::string& stamp);

// Whether every file of frame f is in place and made by the render of this stamp: all exist and
// the PNGs among them carry the stamp (the last one written, always an image, among them).
bool isCurrentFrame(const FrameOutputs& outputs, int frame, const std::string& stamp);

}  // namespace articula::pipeline
