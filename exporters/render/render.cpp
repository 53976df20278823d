// One picture: pose, project, shade the corners, rasterize (opaque and masked textures first,
// additive ones over them, as the engine's additive meshes do not hide what is behind).
#include "exporters/render/render.h"

#include "core/scene.h"
#include "exporters/render/posing.h"
#include "exporters/render/raster.h"
#include "exporters/render/shading.h"

#include <limits>

#include <glm/geometric.hpp>

namespace gb::render {

namespace {

ScreenTriangle project(const PosedTriangle& tri, const compiled::Texture* texture,
                       const Camera& camera, bool lit) {
  ScreenTriangle screen;
  screen.texture = texture;
  const int32_t flags = texture ? texture->flags : 0;
  for (size_t k = 0; k < 3; ++k) {
    const glm::vec3 p = tri.positions[k] - camera.centre;
    ScreenCorner& c = screen.corners[k];
    c.x = to_fixed(float(camera.width) * 0.5f + glm::dot(p, camera.right) * camera.pixels_per_unit);
    c.y = to_fixed(float(camera.height) * 0.5f - glm::dot(p, camera.up) * camera.pixels_per_unit);
    c.depth = glm::dot(p, camera.toward);
    glm::vec2 st = tri.texels[k];
    if (texture && (flags & kChrome)) st = chrome_texels(tri.normals[k], camera, *texture);
    c.s = st.x, c.t = st.y;
    c.light = vertex_light(tri.normals[k], flags, camera, lit);
  }
  return screen;
}

} // namespace

RgbaImage render_model(const compiled::Model& model, const PoseChoice& pose, const Camera& camera,
                       const Style& style) {
  Target target;
  target.image.width = camera.width;
  target.image.height = camera.height;
  target.image.pixels.resize(size_t(camera.width) * size_t(camera.height) * 4);
  for (size_t i = 0; i < target.image.pixels.size(); i += 4)
    for (size_t c = 0; c < 4; ++c) target.image.pixels[i + c] = style.background[c];
  target.depth.assign(size_t(camera.width) * size_t(camera.height),
                      -std::numeric_limits<float>::infinity());
  const std::vector<PosedTriangle> triangles = posed_triangles(model, pose);
  for (bool additive_pass : {false, true})
    for (const PosedTriangle& tri : triangles) {
      const compiled::Texture* texture =
          tri.texture >= 0 ? &model.textures[size_t(tri.texture)] : nullptr;
      if (((texture && (texture->flags & kAdditive)) != 0) != additive_pass) continue;
      draw_triangle(project(tri, texture, camera, style.lit), target);
    }
  return std::move(target.image);
}

} // namespace gb::render
