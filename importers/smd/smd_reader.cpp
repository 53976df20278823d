// Top level of an SMD file: the `version` line, then blocks in any order (nodes first).
#include "importers/smd/smd_reader.h"

#include "importers/smd/smd_sections.h"

#include "core/files.h"
#include "core/strings.h"

namespace gb {

namespace {

void read_version(smd::ParseContext& context) {
  smd::Line line;
  if (!context.lines.next(line))
    fail_at_line(context.file, context.lines.end_line(), context.lines.end_column(),
                 "expected 'version 1', found an empty file");
  smd::Fields fields(line, context.file);
  if (!smd::is_keyword(fields.peek(), "version")) fields.fail_expected("'version 1'");
  fields.word("'version'");
  fields.peek();
  int column = fields.column();
  int version = fields.integer("the version number after 'version'");
  if (version != 1)
    fields.fail(column, "unsupported SMD version " + std::to_string(version) + " (expected 1)");
  fields.expect_end("the version number");
}

// Blocks goldbridge does not use (Source's `vertexanimation`, ...): skipped up to their `end`.
void skip_block(smd::ParseContext& context, const smd::Line& start, std::string_view keyword) {
  context.scene.warnings.push_back(context.file + ":" + std::to_string(start.number) +
                                   ": unknown block '" + smd::shown(keyword) + "' skipped");
  for (;;) {
    smd::Line line = smd::next_line_or_fail(context, "'end' of the unknown block");
    smd::Fields fields(line, context.file);
    if (smd::is_keyword(fields.peek(), "end")) return;
  }
}

bool is_block_name(std::string_view keyword) {
  return smd::is_keyword(keyword, "nodes") || smd::is_keyword(keyword, "skeleton") ||
         smd::is_keyword(keyword, "triangles") || smd::is_keyword(keyword, "vertexanimation");
}

void require_nodes(const smd::ParseContext& context, const smd::Line& line, bool have_nodes) {
  if (!have_nodes)
    fail_at_line(context.file, line.number, 1, "expected a 'nodes' block before this block");
}

Mesh make_mesh(std::vector<Triangle> triangles, const std::string& name, const Scene& scene) {
  Mesh mesh;
  mesh.name = name;
  mesh.triangles = std::move(triangles);
  mesh.bind_pose.reserve(scene.bones.size());
  for (const Bone& bone : scene.bones) mesh.bind_pose.push_back(bone.rest);
  return mesh;
}

} // namespace

smd::Line smd::next_line_or_fail(ParseContext& context, const char* what) {
  Line line;
  if (!context.lines.next(line))
    fail_at_line(context.file, context.lines.end_line(), context.lines.end_column(),
                 std::string("expected ") + what + ", found the end of the file");
  return line;
}

Scene parse_smd(std::string_view text, const std::string& file_name,
                const SmdReadOptions& options) {
  text = without_utf8_bom(text); // written by editors of the studiomdl era
  Scene scene;
  smd::LineCursor lines(text);
  smd::ParseContext context{lines, file_name, scene, options};
  read_version(context);

  bool have_nodes = false;
  smd::Skeleton skeleton;
  bool have_skeleton = false;
  std::vector<Triangle> triangles;
  smd::Line line;
  while (lines.next(line)) {
    smd::Fields fields(line, file_name);
    std::string_view keyword = fields.word("a block name");
    if (is_block_name(keyword)) fields.expect_end(std::string(keyword).c_str());
    if (smd::is_keyword(keyword, "nodes")) {
      if (have_nodes) fail_at_line(file_name, line.number, 1, "second 'nodes' block");
      smd::read_nodes(context);
      have_nodes = true;
    } else if (smd::is_keyword(keyword, "skeleton")) {
      require_nodes(context, line, have_nodes);
      if (have_skeleton) fail_at_line(file_name, line.number, 1, "second 'skeleton' block");
      skeleton.line = line.number;
      smd::read_skeleton(context, skeleton);
      have_skeleton = true;
    } else if (smd::is_keyword(keyword, "triangles")) {
      require_nodes(context, line, have_nodes);
      smd::read_triangles(context, triangles);
    } else if (smd::is_keyword(keyword, "vertexanimation")) {
      skip_block(context, line, keyword);
    } else {
      fail_at_line(file_name, line.number, 1,
                   "expected 'nodes', 'skeleton' or 'triangles', found '" + smd::shown(keyword) +
                       "'");
    }
  }
  if (!have_nodes)
    fail_at_line(file_name, lines.end_line(), lines.end_column(),
                 "expected a 'nodes' block, found the end of the file");

  const std::string name = std::filesystem::path(file_name).stem().string();
  if (!have_skeleton && !scene.bones.empty())
    scene.warnings.push_back(file_name + ": no 'skeleton' block; every bone rests at position 0 "
                                         "rotation 0");
  smd::apply_skeleton(skeleton, file_name, name, scene);
  if (options.triangle_count) *options.triangle_count = context.triangles_read;
  if (context.triangles_read > 0)
    scene.meshes.push_back(make_mesh(std::move(triangles), name, scene));
  return scene;
}

Scene read_smd(const std::filesystem::path& path, const SmdReadOptions& options) {
  return parse_smd(read_file(path), path.string(), options);
}

} // namespace gb
