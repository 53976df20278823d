// Every GoldSrc model of the corpus: read_mdl -> mdl_to_scene -> write_gltf, then read back
// (joints == bones, one animation per sequence blend) and checked by the Khronos validator.
#include "core/file_source.h"
#include "exporters/gltf/gltf_writer.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "tests/gltf/gltf_read.h"
#include "tests/gltf/gltf_validator.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iostream>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

// Companion files (nameT.mdl textures, nameNN.mdl sequence groups) are read with their model.
bool is_companion(const std::filesystem::path& file) {
  std::string stem = file.stem().string();
  if (stem.size() > 1 && (stem.back() == 't' || stem.back() == 'T')) {
    auto main = file.parent_path() / (stem.substr(0, stem.size() - 1) + ".mdl");
    if (std::filesystem::exists(main)) return true;
  }
  if (stem.size() > 2 && std::isdigit(static_cast<unsigned char>(stem.back())) &&
      std::isdigit(static_cast<unsigned char>(stem[stem.size() - 2]))) {
    auto main = file.parent_path() / (stem.substr(0, stem.size() - 2) + ".mdl");
    if (std::filesystem::exists(main)) return true;
  }
  return false;
}

std::vector<std::filesystem::path> goldsrc_models(const std::filesystem::path& corpus) {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"mdl/assimp-hl1", "mdl/ns", "reference-mdl"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus / folder))
      if (entry.path().extension() == ".mdl" && !is_companion(entry.path()))
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

size_t blend_count(const Scene& scene) {
  size_t count = 0;
  for (const Sequence& s : scene.game.sequences) count += s.blends.size();
  return count;
}

std::filesystem::path export_model(const std::filesystem::path& file,
                                   const std::filesystem::path& folder, size_t* bones,
                                   size_t* animations) {
  const Scene scene = mdl_to_scene(read_mdl(file, DiskFileSource()));
  *bones = scene.bones.size();
  *animations = blend_count(scene);
  const std::filesystem::path out = folder / (file.stem().string() + ".glb");
  write_gltf(scene, out, GltfWriteOptions{});
  // The text form once for a model with skin families and external textures.
  if (file.stem() == "man") write_gltf(scene, folder / "man.gltf", GltfWriteOptions{});
  return out;
}

TEST(GltfCorpus, EveryGoldSrcModelExportsAndValidates) {
  GB_REQUIRE_CORPUS(corpus);
  const std::filesystem::path folder = scratch_dir("gltf_corpus");
  std::vector<std::filesystem::path> outputs;
  for (const auto& file : goldsrc_models(corpus)) {
    SCOPED_TRACE(file.string());
    size_t bones = 0, animations = 0;
    std::filesystem::path out;
    try {
      out = export_model(file, folder, &bones, &animations);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << e.what();
      continue;
    }
    tinygltf::Model model;
    if (!load_gltf(out, model)) continue;
    EXPECT_EQ(model.skins.empty() ? 0u : model.skins[0].joints.size(), bones);
    EXPECT_EQ(model.animations.size(), animations);
    outputs.push_back(out);
  }
  EXPECT_GE(outputs.size(), 20u);
  if (std::filesystem::exists(folder / "man.gltf")) outputs.push_back(folder / "man.gltf");
  ValidatorRun run = run_gltf_validator(outputs);
  if (!run.available) {
    if (std::getenv("GOLDBRIDGE_CORPUS")) FAIL() << run.why_not;
    GTEST_SKIP() << run.why_not;
  }
  std::cout << run.output;
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

} // namespace
} // namespace gb::test
