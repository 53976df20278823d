// Blender must open every glTF we write (issue #17 §4): the glTF export of every corpus .mdl
// and of every corpus QC compiled by goldbridge is imported by Debian's Blender, run headless
// once for all files (import_all.py), and what Blender built is held against the scene:
// the armature's bone count, one action per sequence x blend, the mesh count and the
// triangle count.
#include "core/file_source.h"
#include "exporters/gltf/gltf_writer.h"
#include "exporters/mdl/mdl_compiler.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "importers/qc/qc_reader.h"
#include "tests/gltf/gltf_read.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

// What Blender should build from one exported file.
struct Expected {
  std::string label; // the corpus file it came from
  size_t bones = 0, actions = 0, meshes = 0, triangles = 0;
  // Of `triangles`, the ones Blender keeps: its mesh validation drops faces whose corners
  // share a vertex and second copies of a face (a double-sided pair uses the same vertices).
  size_t blender_triangles = 0;
};

// Triangles of every mesh node of the written file as Blender keeps them: the primitives of
// a mesh joined (vertex indices offset per primitive), degenerate and repeated faces dropped.
size_t triangles_blender_keeps(const fs::path& file) {
  tinygltf::Model model;
  if (!load_gltf(file, model)) return 0;
  size_t kept = 0;
  for (const tinygltf::Node& node : model.nodes) {
    if (node.mesh < 0) continue;
    std::set<std::array<uint32_t, 3>> faces;
    uint32_t offset = 0;
    for (const tinygltf::Primitive& p : model.meshes[size_t(node.mesh)].primitives) {
      const std::vector<uint32_t> indices = accessor_indices(model, p.indices);
      for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        std::array<uint32_t, 3> face{offset + indices[i], offset + indices[i + 1],
                                     offset + indices[i + 2]};
        std::sort(face.begin(), face.end());
        if (face[0] != face[1] && face[1] != face[2]) faces.insert(face);
      }
      offset += uint32_t(model.accessors[size_t(p.attributes.at("POSITION"))].count);
    }
    kept += faces.size();
  }
  return kept;
}

Expected expected_counts(const Scene& scene, const std::string& label) {
  Expected e{label};
  e.bones = scene.bones.size();
  for (const Sequence& s : scene.game.sequences) e.actions += s.blends.size();
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue; // a submodel without triangles has no glTF mesh
    ++e.meshes;
    e.triangles += mesh.triangles.size();
  }
  return e;
}

// nameT.mdl (textures) and nameNN.mdl (sequence groups) are read with their model.
bool is_companion(const fs::path& file) {
  const std::string stem = file.stem().string();
  const auto main_exists = [&](size_t cut) {
    return fs::exists(file.parent_path() / (stem.substr(0, stem.size() - cut) + ".mdl"));
  };
  if (stem.size() > 1 && std::tolower(static_cast<unsigned char>(stem.back())) == 't' &&
      main_exists(1))
    return true;
  return stem.size() > 2 && std::isdigit(static_cast<unsigned char>(stem.back())) &&
         std::isdigit(static_cast<unsigned char>(stem[stem.size() - 2])) && main_exists(2);
}

// Every GoldSrc model of the corpus (mdl/not-goldsrc holds a model of another game).
std::vector<fs::path> corpus_models(const fs::path& corpus) {
  std::vector<fs::path> files;
  for (const char* folder : {"mdl/assimp-hl1", "mdl/ns", "reference-mdl", "reference-valve"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / folder))
      if (entry.path().extension() == ".mdl" && !is_companion(entry.path()))
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<fs::path> corpus_qcs(const fs::path& corpus) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.path().extension() == ".qc") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string flat_name(const fs::path& file, const fs::path& corpus) {
  std::string name = fs::relative(file, corpus).replace_extension().string();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

// Exports every corpus model and compiled QC; returns the expected counts by output path.
std::map<std::string, Expected> export_corpus(const fs::path& corpus, const fs::path& folder) {
  std::map<std::string, Expected> outputs;
  const DiskFileSource disk;
  const auto export_scene = [&](const Scene& scene, const std::string& name,
                                const std::string& label) {
    const fs::path out = folder / (name + ".glb");
    write_gltf(scene, out, GltfWriteOptions{});
    Expected expected = expected_counts(scene, label);
    expected.blender_triangles = triangles_blender_keeps(out);
    outputs[out.string()] = expected;
  };
  for (const fs::path& file : corpus_models(corpus)) {
    const std::string label = fs::relative(file, corpus).string();
    try {
      export_scene(mdl_to_scene(read_mdl(file, disk)), flat_name(file, corpus), label);
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
    }
  }
  for (const fs::path& qc : corpus_qcs(corpus)) {
    const std::string label = fs::relative(qc, corpus).string() + " (compiled)";
    try {
      const Scene source = read_qc(qc);
      CompileOptions options;
      options.source_name = qc.string();
      const fs::path mdl = folder / (flat_name(qc, corpus) + ".mdl");
      write_model_files(serialize_model(compile_model(source, options)), mdl);
      export_scene(mdl_to_scene(read_mdl(mdl, disk)), flat_name(qc, corpus) + "_compiled", label);
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
    }
  }
  return outputs;
}

// GOLDBRIDGE_BLENDER, else `blender` on the PATH; empty when there is none.
std::string find_blender() {
  if (const char* chosen = std::getenv("GOLDBRIDGE_BLENDER"); chosen && *chosen) return chosen;
  const RunResult which = run_shell("command -v blender");
  if (which.exit_code != 0) return {};
  std::string path = which.output;
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
  return path;
}

bool in_ci() {
  const char* ci = std::getenv("CI");
  return (ci && std::string(ci) == "true") || std::getenv("GOLDBRIDGE_CORPUS");
}

void check_result_line(const std::string& line, std::map<std::string, Expected>& outputs) {
  std::istringstream fields(line);
  std::string path, status;
  std::getline(fields, path, '\t');
  std::getline(fields, status, '\t');
  const auto found = outputs.find(path);
  ASSERT_NE(found, outputs.end()) << "Blender reported a file we did not give it: " << line;
  const Expected want = found->second;
  outputs.erase(found);
  SCOPED_TRACE(want.label);
  if (status != "ok") {
    std::string message;
    std::getline(fields, message);
    ADD_FAILURE() << "Blender could not import " << path << ": " << message;
    return;
  }
  size_t bones = 0, actions = 0, meshes = 0, triangles = 0;
  fields >> bones >> actions >> meshes >> triangles;
  ASSERT_FALSE(fields.fail()) << line;
  EXPECT_EQ(bones, want.bones) << "armature bones";
  EXPECT_EQ(actions, want.actions) << "actions (sequence x blend)";
  EXPECT_EQ(meshes, want.meshes) << "mesh objects";
  EXPECT_EQ(triangles, want.blender_triangles) << "triangles";
  EXPECT_LE(want.triangles - want.blender_triangles, want.triangles / 8)
      << "Blender dropped more than an eighth of the triangles";
  std::printf("%s: Blender imported %zu bones, %zu actions, %zu meshes, %zu triangles (of %zu "
              "written; the others degenerate or repeated)\n",
              want.label.c_str(), bones, actions, meshes, triangles, want.triangles);
}

TEST(BlenderImport, EveryCorpusModelExportOpensInBlender) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string blender = find_blender();
  if (blender.empty()) {
    if (in_ci()) FAIL() << "Blender is needed (scripts/install-deps.sh installs it)";
    GTEST_SKIP() << "no blender on the PATH (scripts/install-deps.sh installs it)";
  }
  const fs::path folder = scratch_dir("blender_import");
  std::map<std::string, Expected> outputs = export_corpus(corpus, folder);
  ASSERT_GE(outputs.size(), 40u);
  const fs::path list = folder / "files.txt", results = folder / "results.txt";
  {
    std::ofstream out(list);
    for (const auto& [path, expected] : outputs) out << path << '\n';
  }
  const fs::path script = source_dir() / "tests" / "blender_import" / "import_all.py";
  const RunResult run = run_shell(
      quoted(blender) + " -b --factory-startup --python-exit-code 1 --python " +
      quoted(script.string()) + " -- " + quoted(list.string()) + " " + quoted(results.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(results);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) check_result_line(line, outputs);
  for (const auto& [path, expected] : outputs)
    ADD_FAILURE() << expected.label << ": Blender gave no result for " << path;
}

} // namespace
} // namespace gb::test
