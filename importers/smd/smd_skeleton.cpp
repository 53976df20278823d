// The `skeleton` block: `time <t>` lines, each followed by `<bone> x y z rx ry rz` lines.
#include "importers/smd/smd_sections.h"

namespace gb::smd {

namespace {

void read_time(Fields& fields, const Line& line, Skeleton& skeleton) {
  fields.word("'time'");
  TimeBlock block;
  block.time = fields.integer("a frame number after 'time'");
  fields.expect_end("the frame number");
  block.line = line.number;
  block.first_entry = skeleton.entries.size();
  skeleton.blocks.push_back(block);
}

void read_pose(Fields& fields, int bone_count, Skeleton& skeleton) {
  const int column = fields.column();
  PoseEntry entry;
  entry.bone = fields.integer("a bone index, 'time' or 'end' of the skeleton block");
  if (entry.bone < 0 || entry.bone >= bone_count)
    fields.fail(column, "bone index " + std::to_string(entry.bone) +
                            " is not in the nodes block (0.." + std::to_string(bone_count - 1) +
                            ")");
  if (skeleton.blocks.empty()) fields.fail(column, "expected 'time <frame>' before the first pose");
  entry.pose.position.x = fields.number("the position x");
  entry.pose.position.y = fields.number("the position y");
  entry.pose.position.z = fields.number("the position z");
  entry.pose.rotation.x = fields.number("the rotation x (radians)");
  entry.pose.rotation.y = fields.number("the rotation y (radians)");
  entry.pose.rotation.z = fields.number("the rotation z (radians)");
  fields.expect_end("the rotation z");
  skeleton.entries.push_back(entry);
}

} // namespace

void read_skeleton(ParseContext& context, Skeleton& skeleton) {
  const int bone_count = int(context.scene.bones.size());
  for (;;) {
    Line line = next_line_or_fail(context, "'time', a bone pose or 'end' of the skeleton block");
    Fields fields(line, context.file);
    std::string_view first = fields.peek();
    if (is_keyword(first, "end")) {
      fields.word("'end'");
      fields.expect_end("'end'");
      return;
    }
    if (is_keyword(first, "time"))
      read_time(fields, line, skeleton);
    else
      read_pose(fields, bone_count, skeleton);
  }
}

} // namespace gb::smd
