// Shading as the engine's studio renderer does it, simplified: per-vertex light from one
// light plus ambient, flat-shade and fullbright flags, chrome texture coordinates from the
// normal, texels through the texture's palette, masked index 255 cut out, additive added.
#pragma once

#include "exporters/render/render.h"

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gb::render {

// Light reaching a vertex with `normal` (model space) on a texture with `flags`, 0..1.
float vertex_light(const glm::vec3& normal, int32_t flags, const Camera& camera, bool lit);

// Chrome: texture coordinates (texels) of a fixed environment seen along the view, from the
// normal (a sphere map, the engine's chrome rule), on a texture of that size.
glm::vec2 chrome_texels(const glm::vec3& normal, const Camera& camera, const compiled::Texture& t);

// Shades one pixel: the texel at (s, t) (wrapped, nearest, like the software renderer) times
// `light`, written over (or added to, for additive textures) `rgba`. False when nothing is
// drawn (a masked texture's index 255), so the depth buffer keeps what is behind.
bool shade_pixel(const compiled::Texture* texture, float s, float t, float light, uint8_t* rgba);

} // namespace gb::render
