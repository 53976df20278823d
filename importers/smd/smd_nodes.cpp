// The `nodes` block: `<index> "<name>" <parent>` per bone, then `end`.
#include "importers/smd/smd_sections.h"

namespace gb::smd {

namespace {

void check_parent(Fields& fields, int column, int parent, int index, std::string_view name) {
  if (parent == -1 || (parent >= 0 && parent < index)) return;
  if (parent < -1)
    fields.fail(column, "parent " + std::to_string(parent) + " of bone '" + std::string(name) +
                            "' is neither -1 (root) nor a bone index");
  // studiomdl would silently make such a bone a root (quirk 11); the scene needs parents
  // first, and a wrong hierarchy is better reported than guessed.
  fields.fail(column, "parent " + std::to_string(parent) + " of bone " + std::to_string(index) +
                          " '" + std::string(name) +
                          "' is not listed before it (parents must precede children)");
}

void warn_duplicate_name(ParseContext& context, int line, const std::string& name) {
  for (size_t i = 0; i + 1 < context.scene.bones.size(); ++i)
    if (context.scene.bones[i].name == name) {
      context.scene.warnings.push_back(context.file + ":" + std::to_string(line) + ": bone name '" +
                                       name + "' is used twice (bones " + std::to_string(i) +
                                       " and " + std::to_string(context.scene.bones.size() - 1) +
                                       ")");
      return;
    }
}

} // namespace

void read_nodes(ParseContext& context) {
  std::vector<Bone>& bones = context.scene.bones;
  for (;;) {
    Line line = next_line_or_fail(context, "a bone line or 'end' of the nodes block");
    Fields fields(line, context.file);
    if (is_keyword(fields.peek(), "end")) {
      fields.word("'end'");
      fields.expect_end("'end'");
      return;
    }
    const int index_column = fields.column();
    const int index = fields.integer("a bone index or 'end' of the nodes block");
    const int expected = int(bones.size());
    if (index != expected)
      fields.fail(index_column, "expected bone index " + std::to_string(expected) + ", found " +
                                    std::to_string(index) + " (indices count up from 0)");
    std::string_view name = fields.name("the bone name");
    fields.peek();
    const int parent_column = fields.column();
    const int parent = fields.integer("the parent bone index");
    check_parent(fields, parent_column, parent, index, name);
    fields.expect_end("the parent bone index");
    Bone bone;
    bone.name = std::string(name);
    bone.parent = parent;
    bones.push_back(std::move(bone));
    warn_duplicate_name(context, line.number, bones.back().name);
  }
}

} // namespace gb::smd
