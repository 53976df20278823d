// The steps of read_gltf and the plain data passed between them.
#pragma once

#include "core/scene.h"
#include "importers/gltf/gltf_reader.h"
#include "importers/gltf/tiny_gltf_include.h"

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace gb::gltf_in {

// The loaded document and where messages go.
struct Context {
  tinygltf::Model model;
  std::string file; // as messages name it
  std::vector<std::string> warnings;
  std::set<std::string> warned;                 // keys of once-per-file warnings
  uint64_t max_pixels = kDefaultMaxModelPixels; // GltfReadOptions::max_pixels
  std::vector<uint8_t> image_wanted; // per image: a drawn material's base colour (decoded)
  void warn(const std::string& text) { warnings.push_back(file + ": " + text); }
  void warn_once(const std::string& key, const std::string& text) {
    if (warned.insert(key).second) warn(text);
  }
  [[noreturn]] void fail(const std::string& what) const;
};

// ---- gltf_load.cpp ----
// Parses the file (tinygltf), refuses required extensions we cannot serve.
void load_document(const std::filesystem::path& path, Context& ctx, bool allow_outside_files);

// ---- gltf_images.cpp ----
// The encoded bytes of every image, by index, as the load callback kept them.
using EncodedImages = std::map<int, std::vector<unsigned char>>;
// Decodes the images drawn meshes' materials use (sets image_wanted), refusing the file
// before any decoding when their headers say more than max_pixels in all.
void decode_used_images(Context& ctx, EncodedImages& encoded);

// ---- gltf_depth.cpp ----
// Refuses JSON (of a .gltf, or a .glb's JSON chunk) nested deeper than tinygltf's recursive
// parser can take, at the byte where the bound is crossed.
void check_json_depth(std::string_view bytes, const Context& ctx);

// ---- gltf_reader.cpp ----
// Every step after loading: skeleton, materials, meshes, animations, goldbridge extras.
Scene scene_of_document(Context& ctx, std::vector<std::string>* warnings,
                        const GltfReadOptions& options);

// ---- gltf_accessors.cpp ----
struct AccessorData {
  int components = 0; // per element (VEC3 = 3, MAT4 = 16)
  size_t count = 0;
  std::vector<double> values; // count * components, normalised integers already scaled
  double at(size_t element, int component) const {
    return values[element * size_t(components) + size_t(component)];
  }
};
// Every offset, stride and count checked against the buffers; sparse substitution applied.
// `what` names the use in messages, e.g. "POSITION of mesh 0 primitive 1".
AccessorData read_accessor(const Context& ctx, int accessor, const std::string& what);

// ---- gltf_nodes.cpp ----
struct Trs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
};
struct NodeTree {
  std::vector<int> parent; // -1 = root
  std::vector<int> order;  // every node, parents before children (depth first, index order)
  std::vector<Trs> rest;   // local TRS of every node
};
NodeTree build_tree(Context& ctx);
glm::mat4 trs_matrix(const Trs& trs);
std::vector<glm::mat4> world_matrices(const NodeTree& tree, const std::vector<Trs>& locals);
// Rotation and translation of an affine matrix (scale removed); `scaled` set when the matrix
// was not rigid.
BonePose pose_of_matrix(const glm::mat4& m, bool* scaled);

// ---- gltf_skeleton.cpp ----
struct Skeleton {
  std::vector<int> bone_of_node; // -1 = no bone
  std::vector<int> node_of_bone;
  std::vector<int> bind_bone_of_node; // unskinned mesh nodes: bone their vertices follow
};
Skeleton choose_bones(Context& ctx, const NodeTree& tree);
// Scene bones (names, parents, rest poses from the nodes' rest transforms).
std::vector<Bone> make_bones(Context& ctx, const NodeTree& tree, const Skeleton& skeleton);
// Per-bone local poses for node locals (node worlds taken relative to the parent bone).
std::vector<BonePose> bone_poses(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                                 const std::vector<Bone>& bones, const std::vector<Trs>& locals);
// Bind pose of skin `skin` (joint worlds = inverse bind matrices).
std::vector<BonePose> bind_pose_of_skin(Context& ctx, const NodeTree& tree,
                                        const Skeleton& skeleton, const std::vector<Bone>& bones,
                                        int skin);

// ---- gltf_materials.cpp ----
struct TextureUse {
  int texcoord = 0;          // TEXCOORD_n the base colour texture reads
  glm::mat3 transform{1.0f}; // KHR_texture_transform, glTF uv space
};
struct MaterialTable {
  std::vector<TextureUse> uses; // per glTF material
  int default_material = -1;    // scene material for primitives without one
};
MaterialTable read_materials(Context& ctx, Scene& scene);
int default_material(Scene& scene, MaterialTable& table);

// ---- gltf_meshes.cpp ----
// One scene mesh per mesh node instance; mesh_of_node[n] = scene mesh of node n or -1.
void read_meshes(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                 MaterialTable& materials, Scene& scene, std::vector<int>& mesh_of_node);

// ---- gltf_morph_colors.cpp ----
std::vector<glm::vec3> vec3s(const AccessorData& data);
// The morph weights a mesh node shows (node weights, else the mesh's), one line saying what
// happens to its targets; empty when the mesh has none.
std::vector<double> morph_weights(Context& ctx, const tinygltf::Node& node, size_t mesh);
// Adds the weighted POSITION and NORMAL deltas of `p`'s targets (base shape in mesh space).
void apply_morph_targets(const Context& ctx, const tinygltf::Primitive& p, const std::string& where,
                         const std::vector<double>& weights, std::vector<glm::vec3>& positions,
                         std::vector<glm::vec3>& normals);
// COLOR_0 as linear RGBA (alpha 1 for VEC3), empty when absent.
std::vector<glm::vec4> read_colors(const Context& ctx, const tinygltf::Primitive& p,
                                   const std::string& where, size_t count);

// One warning suggesting --up z for a Blender export whose content is tallest along Z and
// stands on Z = 0, not Y = 0 (what "+Y Up" unticked gives); the axes are left as glTF says.
void suggest_z_up(Context& ctx, const Scene& scene);

// ---- gltf_animations.cpp ----
// One scene animation per glTF animation that moves a bone; fps[a] = rate to sample
// animation a at. Returns the scene animation of each glTF animation (-1 = skipped).
std::vector<int> read_animations(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                                 const std::vector<float>& fps, Scene& scene);

// ---- gltf_game_data.cpp ----
// Sampling rate per glTF animation (goldbridge extras, else the option).
std::vector<float> animation_rates(const Context& ctx, float fallback);
// An image our writer marked as an exact 8-bit texture (extras.goldbridge_texture) made
// Indexed8 again with its palette; others, and a marked image whose texels are not all in the
// palette (edited since), are left RGBA with a warning.
void restore_exact_texture(Context& ctx, const tinygltf::Image& source, size_t index, Image& image);
// GameData, animation names and linear movement from goldbridge extras, when present.
void restore_game_data(Context& ctx, const std::vector<int>& mesh_of_node,
                       const std::vector<int>& animation_of_gltf, Scene& scene);

} // namespace gb::gltf_in
