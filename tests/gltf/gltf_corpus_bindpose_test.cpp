// The glTF export's skinned bind pose against the MDL's own bind pose, for every GoldSrc model
// of the corpus and every model our compiler makes from the corpus QCs: read_mdl ->
// mdl_to_scene -> write_gltf (.glb), read back with tinygltf, then
//  - joints == bones, animations == sum over sequences of their blends;
//  - every primitive vertex skinned with its one joint (world(joint) * IBM(joint) * position,
//    the world matrices from the nodes' rest TRS) lies within 0.001 m of a vertex of the same
//    submodel posed by formats/mdl/pose.h in the default pose (SMD frame, coordinates.md §5:
//    (x, y, z) -> (x, z, -y) * 0.0254), and every such MDL vertex is reached by one of them.
// Validation by the Khronos validator is gltf_corpus_test.cpp's business.
#include "core/file_source.h"
#include "core/strings.h"
#include "exporters/gltf/gltf_writer.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/pose.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "importers/qc/qc_reader.h"
#include "tests/gltf/gltf_read.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

constexpr float kMetresPerUnit = 0.0254f;
constexpr float kTolerance = 0.001f; // metres

bool is_sequence_group_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::string(magic, 4) == "IDSQ";
}

// Companion files (nameT.mdl textures, nameNN.mdl sequence groups) are read with their model.
bool is_companion(const fs::path& file) {
  if (is_sequence_group_file(file)) return true;
  const std::string stem = file.stem().string();
  if (stem.size() > 1 && (stem.back() == 't' || stem.back() == 'T') &&
      fs::exists(file.parent_path() / (stem.substr(0, stem.size() - 1) + ".mdl")))
    return true;
  if (stem.size() > 2 && std::isdigit(static_cast<unsigned char>(stem.back())) &&
      std::isdigit(static_cast<unsigned char>(stem[stem.size() - 2])) &&
      fs::exists(file.parent_path() / (stem.substr(0, stem.size() - 2) + ".mdl")))
    return true;
  return false;
}

std::vector<fs::path> goldsrc_models(const fs::path& corpus) {
  std::vector<fs::path> files;
  for (const char* folder : {"mdl/assimp-hl1", "mdl/ns", "reference-mdl"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / folder))
      if (entry.is_regular_file() && entry.path().extension() == ".mdl" &&
          !is_companion(entry.path()))
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<fs::path> corpus_qcs(const fs::path& corpus) {
  std::vector<fs::path> qcs;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.is_regular_file() && equals_ignore_case(entry.path().extension().string(), ".qc"))
      qcs.push_back(entry.path());
  std::sort(qcs.begin(), qcs.end());
  return qcs;
}

glm::vec3 smd_to_gltf(const glm::vec3& p) {
  return glm::vec3(p.x, p.z, -p.y) * kMetresPerUnit;
}

// One submodel's bind-pose vertices in glTF metres, and which of them a glTF vertex reached.
struct PosedSubModel {
  std::vector<glm::vec3> vertices;
  std::vector<bool> used;
};

int extra_int(const tinygltf::Node& node, const char* key) {
  if (!node.extras.IsObject() || !node.extras.Has(key)) return -1;
  const tinygltf::Value& v = node.extras.Get(key);
  return v.IsNumber() ? v.GetNumberAsInt() : -1;
}

// Plain (unskinned) positions of a mesh node, for models without bones.
std::vector<glm::vec3> plain_positions(const tinygltf::Model& model, const tinygltf::Node& node) {
  std::vector<glm::vec3> result;
  for (const tinygltf::Primitive& p : model.meshes.at(size_t(node.mesh)).primitives) {
    const std::vector<float> positions = accessor_floats(model, p.attributes.at("POSITION"));
    for (size_t v = 0; v + 2 < positions.size(); v += 3)
      result.emplace_back(positions[v], positions[v + 1], positions[v + 2]);
  }
  return result;
}

// Distance to the nearest vertex of `targets`; marks every target within the tolerance as used.
float match(const glm::vec3& p, std::vector<PosedSubModel*>& targets) {
  float best = std::numeric_limits<float>::infinity();
  for (PosedSubModel* t : targets)
    for (size_t i = 0; i < t->vertices.size(); ++i) {
      const float d = glm::distance(p, t->vertices[i]);
      best = std::min(best, d);
      if (d <= kTolerance) t->used[i] = true;
    }
  return best;
}

void check_model(const compiled::Model& mdl, const std::string& label, const fs::path& folder) {
  SCOPED_TRACE(label);
  size_t blends = 0;
  for (const compiled::Sequence& s : mdl.sequences) blends += s.blends.size();

  std::string file_name = label;
  std::replace(file_name.begin(), file_name.end(), '/', '_');
  const fs::path out = folder / (file_name + ".glb");
  try {
    write_gltf(mdl_to_scene(mdl), out, GltfWriteOptions{});
  } catch (const std::exception& e) {
    ADD_FAILURE() << "export: " << e.what();
    return;
  }
  tinygltf::Model gltf;
  if (!load_gltf(out, gltf)) return;
  EXPECT_EQ(gltf.skins.empty() ? size_t(0) : gltf.skins[0].joints.size(), mdl.bones.size());
  EXPECT_EQ(gltf.animations.size(), blends);

  // The MDL's own bind pose.
  std::vector<std::vector<PosedSubModel>> posed(mdl.body_parts.size());
  size_t mdl_vertices = 0;
  try {
    const std::vector<glm::mat4> matrices = mdl::bone_matrices(mdl, mdl::default_pose(mdl));
    for (size_t p = 0; p < mdl.body_parts.size(); ++p)
      for (const compiled::SubModel& sub : mdl.body_parts[p].models) {
        PosedSubModel s;
        for (const glm::vec3& v : mdl::posed_vertices(sub, matrices))
          s.vertices.push_back(smd_to_gltf(v));
        s.used.assign(s.vertices.size(), false);
        mdl_vertices += s.vertices.size();
        posed[p].push_back(std::move(s));
      }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "posing: " << e.what();
    return;
  }
  std::vector<PosedSubModel*> all;
  for (auto& part : posed)
    for (PosedSubModel& s : part) all.push_back(&s);

  size_t gltf_vertices = 0, unassigned_nodes = 0;
  float max_error = 0.0f;
  for (const tinygltf::Node& node : gltf.nodes) {
    if (node.mesh < 0) continue;
    const int part = extra_int(node, "bodypart");
    const int index = extra_int(node, "index");
    std::vector<PosedSubModel*> targets;
    if (part >= 0 && size_t(part) < posed.size() && index >= 0 &&
        size_t(index) < posed[size_t(part)].size())
      targets.push_back(&posed[size_t(part)][size_t(index)]);
    else {
      targets = all; // a mesh no body part names: match against every submodel
      ++unassigned_nodes;
    }
    const std::vector<glm::vec3> positions =
        node.skin >= 0 ? skinned_positions(gltf, node) : plain_positions(gltf, node);
    size_t far = 0;
    for (const glm::vec3& p : positions) {
      const float error = match(p, targets);
      max_error = std::max(max_error, error);
      if (!(error <= kTolerance) && ++far <= 3)
        ADD_FAILURE() << node.name << ": vertex (" << p.x << ", " << p.y << ", " << p.z << ") is "
                      << error << " m from the nearest MDL vertex";
    }
    if (far > 3) ADD_FAILURE() << node.name << ": " << far << " vertices beyond " << kTolerance;
    gltf_vertices += positions.size();
  }
  EXPECT_LE(max_error, kTolerance);
  EXPECT_EQ(unassigned_nodes, 0u) << "mesh nodes without bodypart/index extras";

  size_t unused = 0;
  for (size_t p = 0; p < posed.size(); ++p)
    for (size_t m = 0; m < posed[p].size(); ++m) {
      size_t missing = size_t(std::count(posed[p][m].used.begin(), posed[p][m].used.end(), false));
      if (missing)
        ADD_FAILURE() << mdl.body_parts[p].name << "/" << mdl.body_parts[p].models[m].name << ": "
                      << missing << " of " << posed[p][m].vertices.size()
                      << " MDL vertices have no glTF vertex within " << kTolerance << " m";
      unused += missing;
    }
  std::printf("%-72s %6zu MDL vertices %6zu glTF vertices  max error %.2e m  unused %zu\n",
              label.c_str(), mdl_vertices, gltf_vertices, double(max_error), unused);
}

TEST(GltfCorpusBindPose, EveryGoldSrcModelSkinsToItsMdlBindPose) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path folder = scratch_dir("gltf_corpus_bindpose");
  DiskFileSource disk;
  size_t checked = 0;
  for (const fs::path& file : goldsrc_models(corpus)) {
    const std::string label = fs::relative(file, corpus).generic_string();
    compiled::Model mdl;
    try {
      mdl = read_mdl(file, disk);
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
      continue;
    }
    check_model(mdl, label, folder);
    ++checked;
  }
  EXPECT_GE(checked, 20u);
}

TEST(GltfCorpusBindPose, EveryModelCompiledFromTheCorpusQcsSkinsToItsMdlBindPose) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path folder = scratch_dir("gltf_corpus_bindpose_compiled");
  DiskFileSource disk;
  size_t checked = 0;
  for (const fs::path& qc : corpus_qcs(corpus)) {
    const std::string label = "compiled/" + qc.stem().string();
    compiled::Model mdl;
    try {
      CompileOptions options;
      options.source_name = qc.string();
      const fs::path mdl_path = folder / qc.stem() / (qc.stem().string() + ".mdl");
      write_model_files(serialize_model(compile_model(read_qc(qc), options)), mdl_path);
      mdl = read_mdl(mdl_path, disk);
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
      continue;
    }
    check_model(mdl, label, folder);
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

} // namespace
} // namespace gb::test
