#include "exporters/render/shading.h"

#include "core/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace gb::render {

namespace {

// Light from above and the camera's left, fixed to the view so that every view is lit; the
// ambient share keeps faces turned away readable, as the engine's ambient term does.
constexpr float kAmbient = 0.45f;
constexpr float kFlatShade = 0.8f; // the engine's flat-shade illumination share

int wrap(float coordinate, int size) {
  const int i = int(std::floor(coordinate));
  const int r = i % size;
  return r < 0 ? r + size : r;
}

uint8_t scaled(uint8_t value, float light) {
  return uint8_t(std::min(255.0f, std::round(float(value) * light)));
}

} // namespace

float vertex_light(const glm::vec3& normal, int32_t flags, const Camera& camera, bool lit) {
  if (!lit || (flags & kFullbright)) return 1.0f;
  if (flags & kFlatshade) return kAmbient + (1.0f - kAmbient) * kFlatShade;
  const glm::vec3 to_light = glm::normalize(camera.toward + camera.up * 0.7f - camera.right * 0.4f);
  const float length = glm::length(normal);
  const float lambert = length > 0.0f ? std::max(0.0f, glm::dot(normal, to_light) / length) : 0.0f;
  return kAmbient + (1.0f - kAmbient) * lambert;
}

glm::vec2 chrome_texels(const glm::vec3& normal, const Camera& camera, const compiled::Texture& t) {
  const float length = glm::length(normal);
  const glm::vec3 n = length > 0.0f ? normal / length : glm::vec3(0.0f);
  return glm::vec2((glm::dot(n, camera.right) + 1.0f) * 0.5f * float(t.width),
                   (1.0f - glm::dot(n, camera.up)) * 0.5f * float(t.height));
}

bool shade_pixel(const compiled::Texture* texture, float s, float t, float light, uint8_t* rgba) {
  uint8_t colour[3] = {160, 160, 160}; // no texture (a missing T.mdl): plain grey
  bool additive = false;
  if (texture && texture->width > 0 && texture->height > 0 &&
      texture->pixels.size() == size_t(texture->width) * size_t(texture->height)) {
    const uint8_t index =
        texture->pixels[size_t(wrap(t, texture->height)) * size_t(texture->width) +
                        size_t(wrap(s, texture->width))];
    if ((texture->flags & kMasked) && index == 255) return false;
    for (int c = 0; c < 3; ++c) colour[c] = texture->palette[size_t(index) * 3 + size_t(c)];
    additive = (texture->flags & kAdditive) != 0;
  }
  for (int c = 0; c < 3; ++c) {
    const uint8_t lit = scaled(colour[c], light);
    rgba[c] = additive ? uint8_t(std::min(255, int(rgba[c]) + int(lit))) : lit;
  }
  rgba[3] = 255;
  return true;
}

} // namespace gb::render
