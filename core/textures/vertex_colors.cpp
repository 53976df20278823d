#include "core/textures/vertex_colors.h"

#include "core/textures/srgb.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <string>

namespace gb {
namespace {

using Rgba = std::array<uint8_t, 4>;

Rgba encode(const glm::vec4& linear) {
  return {linear_to_srgb(linear.r), linear_to_srgb(linear.g), linear_to_srgb(linear.b),
          unit_to_byte(linear.a)};
}

// The one colour GoldSrc can show for the triangle: the majority of its corners, else the mean.
Rgba triangle_color(const Triangle& t) {
  const Rgba a = encode(t.corners[0].color), b = encode(t.corners[1].color),
             c = encode(t.corners[2].color);
  if (a == b || a == c) return a;
  if (b == c) return b;
  Rgba mean;
  for (size_t i = 0; i < 4; ++i) mean[i] = uint8_t((int(a[i]) + int(b[i]) + int(c[i]) + 1) / 3);
  return mean;
}

struct Use {
  std::vector<Triangle*> colored;
  bool plain = false; // also used by triangles without colours
};

// Colours of the triangles (first-seen order), at most 256 after merging; `slot` gets each
// triangle's entry.
std::vector<Rgba> palette_of(const std::vector<Rgba>& colors, std::vector<int>& slot,
                             size_t* distinct) {
  for (int dropped = 0; dropped <= 8; ++dropped) {
    std::map<Rgba, int> index;
    std::vector<Rgba> palette;
    slot.clear();
    for (const Rgba& color : colors) {
      Rgba key = color;
      for (uint8_t& channel : key) channel = uint8_t(channel >> dropped);
      auto [it, fresh] = index.try_emplace(key, int(palette.size()));
      if (fresh) palette.push_back(color);
      slot.push_back(it->second);
    }
    if (dropped == 0) *distinct = palette.size();
    if (palette.size() <= 256) return palette;
  }
  return {}; // unreachable: 8 dropped bits leave one colour
}

int power_of_two_at_least(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

std::string bake_palette(Scene& scene, int material, const std::vector<Triangle*>& triangles) {
  std::vector<Rgba> colors;
  for (const Triangle* t : triangles) colors.push_back(triangle_color(*t));
  std::vector<int> slot;
  size_t distinct = 0;
  const std::vector<Rgba> palette = palette_of(colors, slot, &distinct);
  int columns = power_of_two_at_least(int(palette.size()));
  int rows = 1;
  while (columns > rows * 2) columns /= 2, rows *= 2; // square or twice as wide
  Image image;
  image.name = scene.materials[size_t(material)].name + "_colors.png";
  image.format = PixelFormat::Rgba8;
  image.palette_colors = 0;
  image.width = columns * kVertexColorBlock;
  image.height = rows * kVertexColorBlock;
  image.pixels.assign(size_t(image.width) * size_t(image.height) * 4, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const size_t entry = size_t(y / kVertexColorBlock * columns + x / kVertexColorBlock);
      const Rgba& texel = palette[std::min(entry, palette.size() - 1)]; // spare blocks repeat
      std::copy(texel.begin(), texel.end(), &image.pixels[(size_t(y) * image.width + x) * 4]);
    }
  for (size_t i = 0; i < triangles.size(); ++i) {
    const int column = slot[i] % columns, row = slot[i] / columns;
    const glm::vec2 centre((column + 0.5f) / float(columns), 1.0f - (row + 0.5f) / float(rows));
    for (Vertex& corner : triangles[i]->corners) corner.uv = centre;
  }
  scene.materials[size_t(material)].image = int(scene.images.size());
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  scene.images.push_back(std::move(image));
  std::string line = std::to_string(triangles.size()) + " vertex-coloured triangles baked into a " +
                     size + " palette texture of " + std::to_string(palette.size()) +
                     " colours (one " + std::to_string(kVertexColorBlock) + "x" +
                     std::to_string(kVertexColorBlock) + " block each";
  if (distinct > palette.size()) line += ", " + std::to_string(distinct) + " distinct merged";
  return line + "; a triangle takes its corners' majority colour, else their mean)";
}

glm::vec4 interpolated(const Triangle& t, const glm::vec3& weights) {
  return t.corners[0].color * weights.x + t.corners[1].color * weights.y +
         t.corners[2].color * weights.z;
}

// Calls visit(x, y, barycentric weights, on_edge) for every texel whose centre lies in the
// triangle's uvs; on_edge when it lies on one of its edges (shared with a neighbour).
template <typename Visit>
void for_each_texel(const Triangle& t, int width, int height, Visit visit) {
  glm::vec2 p[3];
  for (int c = 0; c < 3; ++c)
    p[c] = {t.corners[size_t(c)].uv.x * float(width),
            (1.0f - t.corners[size_t(c)].uv.y) * float(height)};
  const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
  if (area == 0.0f) return;
  const int x0 = std::max(0, int(std::min({p[0].x, p[1].x, p[2].x}))),
            x1 = std::min(width - 1, int(std::max({p[0].x, p[1].x, p[2].x}))),
            y0 = std::max(0, int(std::min({p[0].y, p[1].y, p[2].y}))),
            y1 = std::min(height - 1, int(std::max({p[0].y, p[1].y, p[2].y})));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
      const float w1 =
          ((q.x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (q.y - p[0].y)) / area;
      const float w2 =
          ((p[1].x - p[0].x) * (q.y - p[0].y) - (q.x - p[0].x) * (p[1].y - p[0].y)) / area;
      const float w0 = 1.0f - w1 - w2;
      constexpr float kEdge = 1e-5f; // centres on a shared edge belong to both triangles
      if (w0 >= -kEdge && w1 >= -kEdge && w2 >= -kEdge)
        visit(x, y, glm::vec3(w0, w1, w2), std::min({w0, w1, w2}) <= kEdge);
    }
}

bool uvs_in_unit_square(const std::vector<Triangle*>& triangles) {
  for (const Triangle* t : triangles)
    for (const Vertex& v : t->corners)
      if (!(v.uv.x >= 0.0f && v.uv.x <= 1.0f && v.uv.y >= 0.0f && v.uv.y <= 1.0f)) return false;
  return true;
}

// Texels the triangles' uv boxes hold. Triangles that do not overlap hold the texture about
// once (boxes of slanted ones about twice); far more means overlap, and rasterising it all
// could take a hostile file's triangle count times its texture size.
bool uv_boxes_fit(const std::vector<Triangle*>& triangles, int width, int height) {
  const double texels = double(width) * double(height), budget = 8.0 * texels + 4e6;
  double total = 0.0;
  for (const Triangle* t : triangles) {
    glm::vec2 low(1.0f), high(0.0f);
    for (const Vertex& v : t->corners) low = glm::min(low, v.uv), high = glm::max(high, v.uv);
    total += (double(high.x - low.x) * width + 2.0) * (double(high.y - low.y) * height + 2.0);
    if (total > budget) return false;
  }
  return true;
}

std::string bake_into_texture(Scene& scene, int material, const std::vector<Triangle*>& triangles) {
  const Image& source = scene.images[size_t(scene.materials[size_t(material)].image)];
  const std::string name = scene.materials[size_t(material)].name;
  if (source.format != PixelFormat::Rgba8 || source.width <= 0 || source.height <= 0)
    return "vertex colours not baked: its texture '" + source.name + "' is already 8-bit; kept";
  if (!uvs_in_unit_square(triangles))
    return "vertex colours not baked: texture coordinates leave [0, 1] (the texture tiles), so "
           "one texel serves several triangles; texture '" +
           source.name + "' kept as it is";
  if (!uv_boxes_fit(triangles, source.width, source.height))
    return "vertex colours not baked: the triangles' texture coordinates cover the texture many "
           "times over (overlapping texture coordinates); texture '" +
           source.name + "' kept as it is";
  // The colour each texel gets, and how many texels two triangles disagree on (a texel on
  // the edge two differently coloured faces share is no overlap: it takes the first).
  enum : uint8_t { kFree, kEdgeHit, kInside };
  std::vector<Rgba> texel_color(size_t(source.width) * size_t(source.height));
  std::vector<uint8_t> covered(texel_color.size(), kFree);
  size_t conflicts = 0;
  for (const Triangle* t : triangles)
    for_each_texel(*t, source.width, source.height,
                   [&](int x, int y, const glm::vec3& w, bool edge) {
                     const size_t i = size_t(y) * size_t(source.width) + size_t(x);
                     const Rgba color = encode(interpolated(*t, w));
                     if (covered[i] != kFree) {
                       const bool both_edges = edge && covered[i] == kEdgeHit;
                       for (size_t c = 0; c < 4 && !both_edges; ++c)
                         if (std::abs(int(color[c]) - int(texel_color[i][c])) > 2) {
                           ++conflicts;
                           break;
                         }
                       return;
                     }
                     covered[i] = edge ? kEdgeHit : kInside;
                     texel_color[i] = color;
                   });
  if (conflicts > 0)
    return "vertex colours not baked: " + std::to_string(conflicts) +
           " texels are shared by triangles of different colours (overlapping texture "
           "coordinates); texture '" +
           source.name + "' kept as it is";
  Image copy = source;
  copy.name = name + "_colored.png";
  for (size_t i = 0; i < covered.size(); ++i) {
    if (covered[i] == kFree) continue;
    uint8_t* texel = &copy.pixels[i * 4];
    for (size_t c = 0; c < 3; ++c)
      texel[c] = linear_to_srgb(srgb_to_linear(texel[c]) * srgb_to_linear(texel_color[i][c]));
    texel[3] = uint8_t((int(texel[3]) * int(texel_color[i][3]) + 127) / 255);
  }
  const std::string line = std::to_string(triangles.size()) +
                           " vertex-coloured triangles: colours multiplied into a copy of "
                           "texture '" +
                           source.name + "'";
  scene.materials[size_t(material)].image = int(scene.images.size());
  scene.images.push_back(std::move(copy)); // `source` dangles from here on
  return line;
}

} // namespace

void bake_vertex_colors(Scene& scene, std::vector<std::string>* report) {
  std::map<int, Use> uses;
  for (Mesh& mesh : scene.meshes)
    for (Triangle& t : mesh.triangles) {
      if (t.material < 0 || size_t(t.material) >= scene.materials.size()) continue;
      Use& use = uses[t.material];
      if (t.vertex_colored)
        use.colored.push_back(&t);
      else
        use.plain = true;
    }
  for (auto& [original, use] : uses) {
    if (use.colored.empty()) continue;
    int material = original;
    if (use.plain) { // the uncoloured triangles keep the material as it was
      material = int(scene.materials.size());
      Material copy = scene.materials[size_t(original)];
      copy.name += "_vc";
      scene.materials.push_back(copy);
      for (Triangle* t : use.colored) t->material = material;
    }
    const Material& m = scene.materials[size_t(material)];
    const bool textured = m.image >= 0 && size_t(m.image) < scene.images.size();
    const std::string name = m.name;
    const std::string line = textured ? bake_into_texture(scene, material, use.colored)
                                      : bake_palette(scene, material, use.colored);
    if (report) report->push_back("material '" + name + "': " + line);
    for (Triangle* t : use.colored) t->vertex_colored = false;
  }
}

} // namespace gb
