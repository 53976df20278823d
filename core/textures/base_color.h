// Textures for materials that have none: Half-Life draws every triangle with a texture.
#pragma once

#include "core/scene.h"

#include <string>

#include <glm/vec4.hpp>

namespace gb {

// Side of the texture base_color_image makes (the smallest power-of-two size we emit).
constexpr int kBaseColorSize = 8;

// A kBaseColorSize square Rgba8 texture of one colour: the linear RGBA factor (glTF
// baseColorFactor, OBJ Kd) encoded as sRGB 8-bit, alpha as a plain byte; clamped to [0, 1].
Image base_color_image(const glm::vec4& linear_rgba, const std::string& name);

// `rgba` with every texel multiplied by the linear RGBA factor, in linear light.
Image multiply_base_color(const Image& rgba, const glm::vec4& linear_rgba);

} // namespace gb
