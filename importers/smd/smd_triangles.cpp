// The `triangles` block: a texture line, then three vertex lines
// `bone x y z nx ny nz u v [links (bone weight)...]`, repeated until `end`.
#include "importers/smd/smd_sections.h"

#include "core/strings.h"

namespace gb::smd {

namespace {

int read_bone(Fields& fields, int bone_count, const char* what) {
  fields.peek();
  const int column = fields.column();
  const int bone = fields.integer(what);
  if (bone < 0 || bone >= bone_count)
    fields.fail(column, "bone index " + std::to_string(bone) + " is not in the nodes block (0.." +
                            std::to_string(bone_count - 1) + ")");
  return bone;
}

// Source-style weight links (Blender Source Tools): a count, then that many bone/weight pairs.
void read_links(Fields& fields, int bone_count, Vertex& vertex) {
  fields.peek();
  const int column = fields.column();
  const int links = fields.integer("the weight link count (or the end of the vertex line)");
  if (links < 0) fields.fail(column, "negative weight link count " + std::to_string(links));
  // Appended pair by pair: a wrong count fails at the end of the line instead of allocating.
  for (int link = 0; link < links; ++link) {
    BoneWeight weight;
    weight.bone = read_bone(fields, bone_count, "the bone index of a weight link");
    weight.weight = fields.number("the weight of a weight link");
    vertex.weights.push_back(weight);
  }
  fields.expect_end("the weight links");
}

Vertex read_vertex(ParseContext& context, int bone_count, int corner) {
  static const char* const what[3] = {"the first vertex line of the triangle",
                                      "the second vertex line of the triangle",
                                      "the third vertex line of the triangle"};
  Line line = next_line_or_fail(context, what[corner]);
  Fields fields(line, context.file);
  Vertex vertex;
  vertex.bone = read_bone(fields, bone_count, what[corner]);
  vertex.position.x = fields.number("the position x");
  vertex.position.y = fields.number("the position y");
  vertex.position.z = fields.number("the position z");
  vertex.normal.x = fields.number("the normal x");
  vertex.normal.y = fields.number("the normal y");
  vertex.normal.z = fields.number("the normal z");
  vertex.uv.x = fields.number("the texture coordinate u");
  vertex.uv.y = fields.number("the texture coordinate v");
  if (!fields.at_end()) read_links(fields, bone_count, vertex);
  return vertex;
}

// The texture line is the whole line (names hold spaces, as in "transparent section.bmp");
// surrounding quotes, which some exporters write, are not part of the name.
std::string_view texture_name(std::string_view line) {
  size_t first = 0;
  while (first < line.size() && is_space(line[first])) ++first;
  line.remove_prefix(first);
  if (line.size() >= 2 && line.front() == '"' && line.back() == '"')
    line = line.substr(1, line.size() - 2);
  return line;
}

// A fourth vertex line where a texture name belongs means the triangle had too many vertices;
// taking it as a texture would shift every later triangle.
bool looks_like_vertex_line(const Line& line, const std::string& file) {
  Fields fields(line, file);
  std::string_view first = fields.peek();
  if (first.empty() || !((first[0] >= '0' && first[0] <= '9') || first[0] == '-')) return false;
  int count = 0;
  while (!fields.at_end()) {
    fields.word("a field");
    ++count;
  }
  return count >= 9;
}

// Materials in order of first use, matched ignoring case as studiomdl matches textures.
int material_index(Scene& scene, std::string_view name, int& last) {
  if (last >= 0 && scene.materials[size_t(last)].name == name) return last;
  for (size_t i = 0; i < scene.materials.size(); ++i)
    if (equals_ignore_case(scene.materials[i].name, name)) return last = int(i);
  Material material;
  material.name = std::string(name);
  scene.materials.push_back(std::move(material));
  return last = int(scene.materials.size()) - 1;
}

} // namespace

void read_triangles(ParseContext& context, std::vector<Triangle>& triangles) {
  const int bone_count = int(context.scene.bones.size());
  int last_material = -1;
  for (;;) {
    Line line = next_line_or_fail(context, "a texture name or 'end' of the triangles block");
    std::string_view name = texture_name(line.text);
    if (is_keyword(name, "end")) return;
    if (looks_like_vertex_line(line, context.file))
      fail_at_line(context.file, line.number, 1,
                   "expected a texture name, found a vertex line (a triangle has 3 vertices)");
    Triangle triangle;
    for (int corner = 0; corner < 3; ++corner)
      triangle.corners[size_t(corner)] = read_vertex(context, bone_count, corner);
    if (name.empty()) {
      // studiomdl skips triangles without a texture; say so instead of doing it silently.
      context.scene.warnings.push_back(context.file + ":" + std::to_string(line.number) +
                                       ": triangle without a texture name skipped");
      continue;
    }
    triangle.material = material_index(context.scene, name, last_material);
    const size_t limit = context.options.max_triangles;
    if (limit > 0 && ++context.triangles_read > limit)
      fail_at_line(context.file, line.number, 1,
                   "more than " + std::to_string(limit) + " triangles, " +
                       context.options.limit_what);
    if (limit == 0) ++context.triangles_read;
    if (!context.options.count_only) triangles.push_back(std::move(triangle));
  }
}

} // namespace gb::smd
