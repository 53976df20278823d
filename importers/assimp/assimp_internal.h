// The steps of read_assimp and the plain data passed between them.
#pragma once

#include "core/scene.h"
#include "importers/assimp/assimp_reader.h"

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace gb::assimp_in {

// Where messages go and what the importer may read.
struct Context {
  std::string file;             // as messages name it
  std::filesystem::path folder; // the model's folder; empty when reading from memory
  bool external_files = false;  // .mtl and texture files may be looked up in `folder`
  bool allow_outside = false;   // ... and outside it (core/outside_files.h)
  // Companions refused for lying outside `folder`, filled during the (const) import.
  mutable std::set<std::string> refused_outside;
  std::vector<std::string> warnings;
  std::set<std::string> warned; // keys of once-per-file warnings
  uint64_t max_pixels = 0;      // AssimpReadOptions::max_pixels
  uint64_t texture_pixels = 0;  // what the textures decoded so far hold
  void warn(const std::string& text);
  // Only the first warning of each `key` is kept.
  void warn_once(const std::string& key, const std::string& text);
  [[noreturn]] void fail(const std::string& what) const;
};

// ---- assimp_load.cpp ----
// Runs Assimp (triangulate, sort by primitive type, smooth normals where missing, validate)
// on `bytes` named `name`; the importer owns the scene. Assimp's failures become gb::Error.
const aiScene* load_scene(Assimp::Importer& importer, std::string bytes, const std::string& name,
                          Context& ctx);
// Assimp's own read of `bytes` (the steps above), with companions through `ctx`; null when
// Assimp refuses the file (its error string says why). Nothing checked before, nothing after.
const aiScene* read_with_assimp(Assimp::Importer& importer, const std::string& bytes,
                                const std::string& name, const Context& ctx);
// UTF-16 text with a byte order mark as UTF-8 (Assimp's OBJ reader sees no lines otherwise);
// anything else unchanged.
std::string utf8_from_utf16(std::string bytes);

// ---- assimp_guard.cpp ----
// Runs read_with_assimp in a child process (goldbridge's hidden command) when a guard program
// is known; a crash, a hang or a refusal there is ctx.fail with Assimp's message or how the
// child ended. Returns when the child read the file (or nothing could guard it).
void check_assimp_reads_it(const std::string& bytes, const std::string& name, const Context& ctx);

// ---- assimp_frame.cpp ----
// The change from the file's axes and units to the scene's (Y up, +Z front, metres):
// scene = scale * axes * file.
struct Frame {
  glm::dmat3 axes{1.0};
  double scale = 1.0;
  bool mirrored = false; // a left-handed file: windings turn
};
Frame file_frame(Context& ctx, const aiScene& scene);
// A model-space matrix of the file's frame in the scene's frame (axes conjugated, translation
// scaled, so that it maps scene-frame points like the original maps file points).
glm::dmat4 to_scene(const Frame& frame, const glm::dmat4& file_matrix);
glm::dmat4 matrix_of(const aiMatrix4x4& m);

// ---- assimp_nodes.cpp ----
struct NodeTree {
  std::vector<const aiNode*> nodes;   // parents before children (depth first, child order)
  std::vector<int> parent;            // -1 = Assimp's root
  std::vector<glm::dmat4> rest;       // local transform of every node
  std::map<std::string, int> by_name; // first node of each name
};
NodeTree build_tree(const aiScene& scene);
std::vector<glm::dmat4> world_matrices(const NodeTree& tree, const std::vector<glm::dmat4>& locals);

// ---- assimp_skeleton.cpp ----
struct Skeleton {
  std::vector<int> bone_of_node; // -1 = no bone
  std::vector<int> node_of_bone;
  std::vector<int> bind_bone_of_node; // bone the node's rigid vertices follow (-1 = none)
};
Skeleton choose_bones(Context& ctx, const aiScene& scene, const NodeTree& tree);
std::vector<Bone> make_bones(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                             const Frame& frame);
// Local poses of the bones for model-space matrices (file frame) of every bone: each bone
// keeps its scene-frame position and orientation, scale is dropped (warned once).
std::vector<BonePose> rigid_poses(Context& ctx, const std::vector<Bone>& bones,
                                  const std::vector<glm::dmat4>& bone_worlds, const Frame& frame);
// The bone worlds of node worlds.
std::vector<glm::dmat4> bone_worlds(const Skeleton& skeleton,
                                    const std::vector<glm::dmat4>& node_worlds);

// ---- assimp_materials.cpp ----
struct MaterialTable {
  std::vector<int> scene_material;  // per Assimp material, -1 = unused
  std::vector<unsigned> uv_channel; // per Assimp material: the set its texture reads
};
// One scene material per Assimp material any triangle uses, with its image.
MaterialTable read_materials(Context& ctx, const aiScene& scene, Scene& out);

// ---- assimp_meshes.cpp ----
void read_meshes(Context& ctx, const aiScene& scene, const NodeTree& tree, const Skeleton& skeleton,
                 const Frame& frame, const MaterialTable& materials, Scene& out);

// ---- assimp_animations.cpp ----
void read_animations(Context& ctx, const aiScene& scene, const NodeTree& tree,
                     const Skeleton& skeleton, const Frame& frame, float fps, Scene& out);

} // namespace gb::assimp_in
