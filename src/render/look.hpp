#pragma once
// The look of every frame, in one place (docs/look.md): the lights, the surfaces' shininess, the
// ground's and background's colours. Radiances and albedos are linear RGB; background colours
// are sRGB. The lights' directions are the camera's (geometry::keyLightDirection,
// fillLightDirection); the tone curve is image::toneMap.
#include <Eigen/Core>
#include <array>

#include "image/color.hpp"

namespace articula::render {

struct Look {
  Eigen::Vector3f keyRadiance = 1.45f * Eigen::Vector3f(1.0f, 0.96f, 0.90f);  // warm, casts the shadow
  Eigen::Vector3f fillRadiance = 0.40f * Eigen::Vector3f(0.82f, 0.90f, 1.0f);  // cool, no shadow
  Eigen::Vector3f skyAmbient = 0.40f * Eigen::Vector3f(0.88f, 0.94f, 1.0f);    // on faces up ...
  Eigen::Vector3f groundAmbient = 0.14f * Eigen::Vector3f(1.0f, 0.96f, 0.90f); // ... and down
  // The lit ground comes out close to the background's lower colour, so that it fades into it.
  Eigen::Vector3f groundAlbedo = Eigen::Vector3f::Constant(0.54f);
  Eigen::Vector3f backgroundTop = Eigen::Vector3f(0.945f, 0.948f, 0.952f);
  Eigen::Vector3f backgroundBottom = Eigen::Vector3f(0.855f, 0.858f, 0.865f);
  Eigen::Vector3f gridLineAlbedo = Eigen::Vector3f::Constant(0.30f);
  std::array<Eigen::Vector3f, 3> axisColors = {image::linearFromSrgb8(235, 45, 35), image::linearFromSrgb8(40, 190, 50),
                                               image::linearFromSrgb8(35, 90, 240)};
  Eigen::Vector3f jointAxisColor = image::linearFromSrgb8(255, 200, 20);
};

// The surface of a part without glTF metallic-roughness factors (shaders/mesh.frag passes the
// same numbers to shade()): a dielectric, like painted metal or plastic, with a normalised
// Blinn-Phong highlight of this exponent and Schlick's Fresnel from this reflectance.
inline constexpr float kShininess = 48.0f, kDielectricF0 = 0.04f;

}  // namespace articula::render
