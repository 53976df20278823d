// Root motion (issue #17 §1): the Blender walker (fixtures/blender/walker.glb/.fbx, made by
// make_fixtures.py `-- walker`) walks 1.2 m forward over walk_forward, which otherwise loops,
// and jumps 0.8 m forward landing crouched. The walk converts to a looping sequence with its
// travel as linear movement (LX LY); the jump keeps its travel and does not loop.
#include "cli/compile_command.h"
#include "cli/convert_command.h"
#include "core/file_source.h"
#include "core/files.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/pose.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/convert_to_hl/convert_support.h"
#include "tests/support/test_support.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

constexpr float kWalkTravel = 1.2f / 0.0254f; // fixture: metres along Blender -Y, in units
constexpr float kJumpTravel = 0.8f / 0.0254f;

fs::path walker(const char* ext) {
  return source_dir() / "fixtures" / "blender" / (std::string("walker") + ext);
}

// Blender's FBX export prefixes take names with the armature's ("walker_rig|walk_forward").
bool names(const std::string& full, const std::string& name) {
  return full == name || full.ends_with("_" + name) || full.ends_with("|" + name);
}

int sequence_named(const compiled::Model& model, const std::string& name) {
  for (size_t s = 0; s < model.sequences.size(); ++s)
    if (names(model.sequences[s].name, name)) return int(s);
  return -1;
}

int bone_named(const compiled::Model& model, const std::string& name) {
  for (size_t b = 0; b < model.bones.size(); ++b)
    if (model.bones[b].name == name) return int(b);
  return -1;
}

// The source's hips at `frame`, in engine axes (the compiler's turn: (x, y, z) -> (-y, x, z)).
glm::vec3 source_root(const Scene& source, const std::string& animation, int frame) {
  for (const Animation& a : source.animations)
    if (names(a.name, animation)) {
      const glm::vec3 p = a.pose(frame, find_bone(source, "hips")).position;
      return {-p.y, p.x, p.z};
    }
  ADD_FAILURE() << "no animation " << animation;
  return {};
}

// Largest distance between the compiled root plus linear_movement * frame / (frames - 1) and
// the source's root, over every frame.
float largest_root_error(const Conversion& c, const std::string& name) {
  const int s = sequence_named(c.model, name), hips = bone_named(c.model, "hips");
  EXPECT_GE(s, 0);
  EXPECT_GE(hips, 0);
  if (s < 0 || hips < 0) return 1e9f;
  const compiled::Sequence& sequence = c.model.sequences[size_t(s)];
  const int frames = sequence.frame_count;
  const std::vector<BonePose> poses = mdl::sequence_frames(c.model, s, 0);
  float largest = 0.0f;
  for (int f = 0; f < frames; ++f) {
    const glm::vec3 moved = poses[size_t(f) * c.model.bones.size() + size_t(hips)].position +
                            sequence.linear_movement * (float(f) / float(frames - 1));
    largest = std::max(largest, glm::distance(moved, source_root(c.source, name, f)));
  }
  return largest;
}

void expect_walk_extracted_and_jump_kept(const Conversion& c) {
  const int walk = sequence_named(c.model, "walk_forward"), jump = sequence_named(c.model, "jump");
  ASSERT_GE(walk, 0);
  ASSERT_GE(jump, 0);
  const compiled::Sequence& w = c.model.sequences[size_t(walk)];
  EXPECT_TRUE(w.flags & mdl::kSequenceLooping);
  EXPECT_EQ(w.motion_type & (kMotionLX | kMotionLY), kMotionLX | kMotionLY);
  EXPECT_NEAR(w.linear_movement.x, kWalkTravel, 0.05f); // Blender -Y is the engine's +X
  EXPECT_NEAR(w.linear_movement.y, 0.0f, 0.05f);
  EXPECT_NEAR(w.linear_movement.z, 0.0f, 1e-4f); // the bob ends where it starts: no LZ
  const float walk_error = largest_root_error(c, "walk_forward");
  EXPECT_LT(walk_error, 0.05f);

  const compiled::Sequence& j = c.model.sequences[size_t(jump)];
  EXPECT_FALSE(j.flags & mdl::kSequenceLooping);
  EXPECT_EQ(j.motion_type & (kMotionLX | kMotionLY | kMotionLZ), 0u);
  EXPECT_EQ(j.linear_movement, glm::vec3(0.0f));
  const float jump_error = largest_root_error(c, "jump"); // travel kept in the frames
  EXPECT_LT(jump_error, 0.05f);
  const int hips = bone_named(c.model, "hips");
  const glm::vec3 jump_travel =
      mdl::sequence_pose(c.model, jump, 0, j.frame_count - 1)[size_t(hips)].position -
      mdl::sequence_pose(c.model, jump, 0, 0)[size_t(hips)].position;
  EXPECT_NEAR(jump_travel.x, kJumpTravel, 0.1f);
  std::printf("%s: walk_forward linear movement (%.3f %.3f %.3f) units, largest root error "
              "%.4f; jump travel kept %.3f units, largest root error %.4f\n",
              c.mdl.filename().string().c_str(), w.linear_movement.x, w.linear_movement.y,
              w.linear_movement.z, walk_error, jump_travel.x, jump_error);
}

TEST(RootMotion, GltfWalkTravelBecomesLinearMovementAndTheJumpKeepsItsTravel) {
  const Conversion c = convert_to_mdl(walker(".glb"), scratch_dir("root_motion_glb"));
  expect_walk_extracted_and_jump_kept(c);
  bool reported = false;
  for (const std::string& line : c.report.lines)
    reported |= line.starts_with("sequence \"walk_forward\": travel 47.2 units along +X "
                                 "extracted as LX LY (47.2 units/s)");
  EXPECT_TRUE(reported);
}

TEST(RootMotion, FbxWalkTravelBecomesLinearMovementAndTheJumpKeepsItsTravel) {
  expect_walk_extracted_and_jump_kept(
      convert_to_mdl(walker(".fbx"), scratch_dir("root_motion_fbx")));
}

TEST(RootMotion, DecompiledWalkShowsLxLyAndRecompilesEqual) {
  const fs::path out = scratch_dir("root_motion_decompile");
  const Conversion c = convert_to_mdl(walker(".glb"), out / "mdl");
  const fs::path qc = cli::run_decompile(c.mdl, out / "src", false);
  std::ifstream in(qc);
  std::stringstream text;
  text << in.rdbuf();
  // The decompiled QC writes `$sequence "walk_forward" {` and its options one a line.
  const std::string qc_text = text.str();
  const size_t block = qc_text.find("$sequence \"walk_forward\"");
  ASSERT_NE(block, std::string::npos) << qc_text;
  const std::string options = qc_text.substr(block, qc_text.find('}', block) - block);
  const bool lx_ly =
      options.find("LX") != std::string::npos && options.find("LY") != std::string::npos;
  EXPECT_TRUE(lx_ly) << options;
  cli::CompileRequest request;
  request.qc = qc;
  request.output = out / "again.mdl";
  request.quiet = true;
  cli::run_compile(request);
  DiskFileSource disk;
  const compiled::Model again = read_mdl(out / "again.mdl", disk);
  ASSERT_EQ(again.sequences.size(), c.model.sequences.size());
  for (size_t s = 0; s < again.sequences.size(); ++s) {
    SCOPED_TRACE(again.sequences[s].name);
    EXPECT_EQ(again.sequences[s].flags, c.model.sequences[s].flags);
    EXPECT_EQ(again.sequences[s].motion_type, c.model.sequences[s].motion_type);
    EXPECT_EQ(again.sequences[s].frame_count, c.model.sequences[s].frame_count);
    EXPECT_LT(
        glm::distance(again.sequences[s].linear_movement, c.model.sequences[s].linear_movement),
        0.05f);
  }
}

TEST(RootMotion, KeepLeavesTheTravelInTheFramesWithoutLoop) {
  GoldsrcOptions options;
  options.motion = MotionMode::Keep;
  const Conversion c = convert_to_mdl(walker(".glb"), scratch_dir("root_motion_keep"), options);
  const compiled::Sequence& w = c.model.sequences[size_t(sequence_named(c.model, "walk_forward"))];
  EXPECT_FALSE(w.flags & mdl::kSequenceLooping); // a loop would snap the last frame back
  EXPECT_EQ(w.motion_type, 0u);
  EXPECT_LT(largest_root_error(c, "walk_forward"), 0.05f); // every frame where the source is
}

TEST(RootMotion, NoneRemovesTheTravelAndLoops) {
  GoldsrcOptions options;
  options.motion = MotionMode::None;
  const Conversion c = convert_to_mdl(walker(".glb"), scratch_dir("root_motion_none"), options);
  const int walk = sequence_named(c.model, "walk_forward"), hips = bone_named(c.model, "hips");
  const compiled::Sequence& w = c.model.sequences[size_t(walk)];
  EXPECT_TRUE(w.flags & mdl::kSequenceLooping);
  EXPECT_EQ(w.motion_type, 0u);
  EXPECT_EQ(w.linear_movement, glm::vec3(0.0f));
  const glm::vec3 first = mdl::sequence_pose(c.model, walk, 0, 0)[size_t(hips)].position;
  const glm::vec3 middle =
      mdl::sequence_pose(c.model, walk, 0, w.frame_count / 2)[size_t(hips)].position;
  EXPECT_LT(std::abs(middle.x - first.x), 0.5f); // walks in place
  bool reported = false;
  for (const std::string& line : c.report.lines)
    reported |= line.find("removed (--motion none)") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(RootMotion, QcFragmentFlagsOverrideTheExtraction) {
  const fs::path out = scratch_dir("root_motion_qci");
  write_file_atomic(out / "walker.qci", std::string("$sequence walk_forward walk_forward LX\n"));
  cli::ConvertRequest request;
  request.input = walker(".glb");
  request.output = out / "walker.mdl";
  request.qc_fragment = out / "walker.qci";
  std::vector<std::string> messages;
  request.messages = &messages;
  cli::run_convert(request);
  DiskFileSource disk;
  const compiled::Model model = read_mdl(out / "walker.mdl", disk);
  const compiled::Sequence& w = model.sequences[size_t(sequence_named(model, "walk_forward"))];
  EXPECT_EQ(w.motion_type & (kMotionLX | kMotionLY | kMotionLZ), kMotionLX);
  EXPECT_NEAR(w.linear_movement.x, kWalkTravel, 0.05f);
}

} // namespace
} // namespace gb::test
