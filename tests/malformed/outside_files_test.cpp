// References that leave the model's folder (issue #12): a glTF image uri of ../secret/x.png,
// an OBJ mtllib or map_Kd pointing outside, were read and quantised into the output; a buffer
// uri climbing out (../../etc/passwd) was opened. Now each is refused with a warning naming it
// (the texture falls back to the base colour, said in one line), a buffer outside fails the
// file, and --allow-outside-files reads them. A missing texture is said in one line too.
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <iterator>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;
using nlohmann::json;

const fs::path kBlender = source_dir() / "fixtures/blender";

RunResult convert(const fs::path& input, const fs::path& output, const std::string& options = "") {
  return run_shell("timeout -k 5 60 " + quoted(cli_path().string()) + " convert " +
                   quoted(input.string()) + " " + quoted(output.string()) + " " + options);
}

// in/model/character.gltf with its .bin beside it, the image uri set to `image_uri`; the PNG
// itself lies in in/secret/.
fs::path character_gltf(const CaseDirs& dirs, const std::string& image_uri,
                        const std::string& buffer_uri = "character_separate.bin") {
  fs::create_directories(dirs.in / "model");
  fs::create_directories(dirs.in / "secret");
  fs::copy_file(kBlender / "character_separate.bin", dirs.in / "model/character_separate.bin");
  fs::copy_file(kBlender / "character_skin.png", dirs.in / "secret/character_skin.png");
  json document = json::parse(std::ifstream(kBlender / "character_separate.gltf"));
  document["images"][0]["uri"] = image_uri;
  document["buffers"][0]["uri"] = buffer_uri;
  const fs::path gltf = dirs.in / "model/character.gltf";
  write_bytes(gltf, document.dump());
  return gltf;
}

bool has_line_with(const std::string& output, const std::string& a, const std::string& b) {
  size_t start = 0;
  while (start < output.size()) {
    size_t end = output.find('\n', start);
    if (end == std::string::npos) end = output.size();
    const std::string line = output.substr(start, end - start);
    if (line.find(a) != std::string::npos && line.find(b) != std::string::npos) return true;
    start = end + 1;
  }
  return false;
}

void expect_image_refused(const std::string& label, const std::string& image_uri,
                          const std::function<void(const CaseDirs&)>& prepare = {}) {
  SCOPED_TRACE(label);
  const CaseDirs dirs = case_dirs("outside/" + label);
  const fs::path gltf = character_gltf(dirs, image_uri);
  if (prepare) prepare(dirs);
  const RunResult refused = convert(gltf, dirs.out / "c.mdl");
  EXPECT_EQ(refused.exit_code, 0) << refused.output;
  EXPECT_TRUE(
      has_line_with(refused.output, "'" + image_uri + "'", "lies outside the input's folder"))
      << refused.output;
  EXPECT_TRUE(has_line_with(refused.output, "image 0", "base colour")) << refused.output;
  const RunResult allowed = convert(gltf, dirs.out / "allowed.mdl", "--allow-outside-files");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_EQ(allowed.output.find("lies outside"), std::string::npos) << allowed.output;
  EXPECT_EQ(allowed.output.find("base colour"), std::string::npos) << allowed.output;
  // The secret texture made it into the allowed model only: its texture data differs.
  EXPECT_NE(gb::test::run_shell("cmp -s " + quoted((dirs.out / "c.mdl").string()) + " " +
                                quoted((dirs.out / "allowed.mdl").string()))
                .exit_code,
            0);
}

TEST(OutsideFiles, GltfImageOutsideTheFolderIsNotRead) {
  expect_image_refused("dotdot", "../secret/character_skin.png");
  expect_image_refused("dotdot_inside", "./../model/../secret/character_skin.png");
}

// tinygltf joins every uri to the folder (or to "."), so an absolute one is never found; it
// must still be said, and the texture fall back.
TEST(OutsideFiles, GltfImageWithAnAbsoluteUriIsNotRead) {
  const CaseDirs dirs = case_dirs("outside/absolute");
  const std::string uri = fs::absolute(dirs.in / "secret/character_skin.png").string();
  const RunResult run = convert(character_gltf(dirs, uri), dirs.out / "c.mdl");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "image 0", "base colour")) << run.output;
}

TEST(OutsideFiles, GltfImageLinkPointingOutsideCountsAsOutside) {
  expect_image_refused("link", "character_skin.png", [](const CaseDirs& dirs) {
    fs::create_symlink(fs::absolute(dirs.in / "secret/character_skin.png"),
                       dirs.in / "model/character_skin.png");
  });
}

TEST(OutsideFiles, GltfBufferOutsideTheFolderFailsTheFile) {
  const CaseDirs dirs = case_dirs("outside/buffer");
  fs::copy_file(kBlender / "character_separate.bin", dirs.in / "secret.bin");
  const std::string uri = "../secret.bin";
  const fs::path gltf = character_gltf(dirs, "../secret/character_skin.png", uri);
  const RunResult run = convert(gltf, dirs.out / "c.mdl");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "character.gltf", "'" + uri + "' lies outside"))
      << run.output;
  EXPECT_TRUE(fs::is_empty(dirs.out));
}

TEST(OutsideFiles, MissingGltfTextureIsSaidInOneLine) {
  const CaseDirs dirs = case_dirs("outside/missing_texture");
  const fs::path gltf = character_gltf(dirs, "missing.png");
  const RunResult run = convert(gltf, dirs.out / "c.mdl");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "image 0 (missing.png)", "base colour")) << run.output;
}

// in/model/prop.obj whose mtllib and map_Kd are rewritten by `edit`.
fs::path prop_obj(const CaseDirs& dirs, const std::string& mtllib, const std::string& map_kd) {
  fs::create_directories(dirs.in / "model");
  fs::create_directories(dirs.in / "secret");
  for (const char* folder : {"model", "secret"}) {
    fs::copy_file(kBlender / "prop_wood.png", dirs.in / folder / "prop_wood.png");
    std::ifstream in(kBlender / "prop.mtl");
    std::string mtl((std::istreambuf_iterator<char>(in)), {});
    mtl.replace(mtl.find("map_Kd prop_wood.png"), 20, "map_Kd " + map_kd);
    write_bytes(dirs.in / folder / "prop.mtl", mtl);
  }
  std::ifstream in(kBlender / "prop.obj");
  std::string obj((std::istreambuf_iterator<char>(in)), {});
  obj.replace(obj.find("mtllib prop.mtl"), 15, "mtllib " + mtllib);
  write_bytes(dirs.in / "model/prop.obj", obj);
  return dirs.in / "model/prop.obj";
}

TEST(OutsideFiles, ObjMaterialLibraryOutsideTheFolderIsNotRead) {
  const CaseDirs dirs = case_dirs("outside/obj_mtllib");
  const fs::path obj = prop_obj(dirs, "../secret/prop.mtl", "prop_wood.png");
  const RunResult run = convert(obj, dirs.out / "p.mdl");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "'../secret/prop.mtl'", "lies outside")) << run.output;
  const RunResult allowed = convert(obj, dirs.out / "a.mdl", "--allow-outside-files");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_EQ(allowed.output.find("lies outside"), std::string::npos) << allowed.output;
}

TEST(OutsideFiles, ObjTextureOutsideTheFolderIsNotRead) {
  const CaseDirs dirs = case_dirs("outside/obj_map_kd");
  const fs::path obj = prop_obj(dirs, "prop.mtl", "../secret/prop_wood.png");
  fs::remove(dirs.in / "model/prop_wood.png"); // the bare-name fallback finds nothing either
  const RunResult run = convert(obj, dirs.out / "p.mdl");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "'../secret/prop_wood.png'", "lies outside")) << run.output;
  EXPECT_TRUE(has_line_with(run.output, "prop_wood.png", "diffuse colour")) << run.output;
  const RunResult allowed = convert(obj, dirs.out / "a.mdl", "--allow-outside-files");
  EXPECT_EQ(allowed.output.find("lies outside"), std::string::npos) << allowed.output;
}

} // namespace
