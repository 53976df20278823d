// compile_model end to end on the hand-built cube: header fields, all steps run, the bind pose
// puts every vertex back where the scene has it, limits stop the compile.
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/pose.h"
#include "tests/compile/cube_scene.h"

#include "core/error.h"

#include <cstring>
#include <gtest/gtest.h>

namespace gb {
namespace {

TEST(CompileModel, FillsHeaderFieldsAndRunsEveryStep) {
  Scene scene = test::cube_scene();
  scene.game.eye_position = {1.0f, 2.0f, 3.0f};
  scene.game.bbox_min = {-1, -2, -3};
  scene.game.cbox_max = {4, 5, 6};
  scene.game.flags = 768;
  scene.game.model_name = "models/cube.qc";
  const compiled::Model model = compile_model(scene, {});
  EXPECT_EQ(model.name, "models/cube.mdl");
  EXPECT_EQ(model.eye_position, glm::vec3(-2.0f, 1.0f, 3.0f));
  EXPECT_EQ(model.min, glm::vec3(-1, -2, -3));
  EXPECT_EQ(model.bbmax, glm::vec3(4, 5, 6));
  EXPECT_EQ(model.flags, 768);
  ASSERT_EQ(model.bones.size(), 2u);
  ASSERT_EQ(model.sequences.size(), 1u);
  EXPECT_EQ(model.sequences[0].name, "idle");
  EXPECT_EQ(model.sequences[0].frame_count, 3);
  ASSERT_EQ(model.body_parts.size(), 1u);
  EXPECT_EQ(model.body_parts[0].models[0].vertices.size(), 8u);
  EXPECT_FALSE(model.sequence_groups.empty());
}

TEST(CompileModel, BindPoseGivesBackTheSceneVertices) {
  const Scene scene = test::cube_scene();
  const compiled::Model model = compile_model(scene, {});
  const auto matrices = mdl::bone_matrices(model, mdl::default_pose(model));
  const auto posed = mdl::posed_vertices(model.body_parts[0].models[0], matrices);
  for (const Triangle& tri : scene.meshes[0].triangles)
    for (const Vertex& v : tri.corners) {
      float best = 1e9f;
      for (const glm::vec3& p : posed) best = std::min(best, glm::length(p - v.position));
      EXPECT_LT(best, 0.05f);
    }
}

TEST(CompileModel, SerialisesTwiceIdentically) {
  const Scene scene = test::cube_scene();
  const MdlFiles a = serialize_model(compile_model(scene, {}));
  const MdlFiles b = serialize_model(compile_model(scene, {}));
  EXPECT_EQ(a.main, b.main);
  mdl::Header h;
  std::memcpy(&h, a.main.data(), sizeof h);
  EXPECT_EQ(size_t(h.length), a.main.size());
  EXPECT_EQ(h.numseq, 1);
}

TEST(CompileModel, VertexLimitStopsTheCompile) {
  Scene scene = test::cube_scene();
  Mesh& mesh = scene.meshes[0];
  mesh.triangles.clear();
  for (int i = 0; i < 700; ++i) {
    const float x = float(i) * 3.0f;
    mesh.triangles.push_back({0,
                              {test::corner({x, 0, 0}, {0, 0, 1}, {0, 0}),
                               test::corner({x + 1, 0, 0}, {0, 0, 1}, {1, 0}),
                               test::corner({x, 1, 0}, {0, 0, 1}, {0, 1})}});
  }
  CompileOptions options;
  options.source_name = "cube.qc";
  try {
    compile_model(scene, options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cube.qc"), std::string::npos) << what;
    EXPECT_NE(what.find("cube_ref"), std::string::npos) << what;
    EXPECT_NE(what.find("2100"), std::string::npos) << what;
  }
}

TEST(CompileModel, TooLongModelNameLosesFoldersThenIsAnError) {
  Scene scene = test::cube_scene();
  scene.game.model_name = "../../" + std::string(60, 'd') + "/cube.mdl";
  std::vector<std::string> messages;
  EXPECT_EQ(compile_model(scene, {}, &messages).name, "cube.mdl");
  EXPECT_EQ(messages.size(), 1u);
  scene.game.model_name = std::string(70, 'm') + ".mdl";
  EXPECT_THROW(compile_model(scene, {}), Error);
}

} // namespace
} // namespace gb
