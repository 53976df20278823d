// The steps of write_gltf, each filling one part of the document. They read two scenes: the
// caller's `source` (HL frame and units, used for rotations, animations and extras, which keep
// the scene's own values; its metres_per_unit is options.scale, whatever the scene says) and
// `converted`, a partial copy in glTF's Y-up metres (bones, meshes, materials and game data:
// the positions and vertices; no animations or images, whose copy would cost more than
// converting the few numbers taken from them).
#pragma once

#include "core/scene.h"
#include "exporters/gltf/gltf_document.h"
#include "exporters/gltf/gltf_json_writer.h"
#include "exporters/gltf/gltf_writer.h"

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace gb::gltf {

// A local transform in the glTF frame.
struct NodePose {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

// The pair of scenes every step reads.
struct Scenes {
  const Scene& source;
  const Scene& converted;
  const GltfWriteOptions& options;
};

// Scene points (model units, the source's axes) to glTF's frame and metres, as
// core/coordinates.h converts them.
struct PointChange {
  glm::mat3 basis{1.0f};
  double scale = 1.0;
};
PointChange point_change(const Scenes& scenes);
inline glm::vec3 apply(const PointChange& c, const glm::vec3& p) {
  return glm::vec3(glm::dvec3(c.basis * p) * c.scale);
}

// Euler rotation of the source turned into a unit quaternion in the glTF frame (the rule of
// coordinates.md §5, exact, unlike going back to Euler angles near gimbal lock).
glm::quat gltf_rotation(const glm::vec3& euler, UpAxis source_up);
// Rotation of `source` turned into the glTF frame with the quaternion rule of
// coordinates.md §5 (exact, unlike going back to Euler angles near gimbal lock); translation
// taken from the converted pose.
NodePose node_pose(const BonePose& converted, const BonePose& source, UpAxis source_up);
// Rest poses of every bone in the glTF frame, and their model-space matrices.
std::vector<NodePose> rest_node_poses(const Scenes& scenes);
std::vector<glm::mat4> node_world_matrices(const std::vector<Bone>& bones,
                                           const std::vector<NodePose>& poses);
// Per-bone poses of `mesh`'s bind pose (rest poses when the mesh has none).
std::vector<NodePose> bind_node_poses(const Scenes& scenes, int mesh);

// Bone nodes (node index == bone index), attachment nodes under their bones, the skeleton
// root node. Returns the root node's index, -1 when the scene has no bones.
int write_skeleton(Document& doc, const Scenes& scenes);
// The skin over every bone; -1 when there are no bones.
int write_skin(Document& doc, const Scenes& scenes, int skeleton_root);

// Materials (index == scene material), their textures, images and samplers; the images'
// PNGs are left to encode (gltf_png.h).
void write_materials(Document& doc, const Scenes& scenes);
// Skin families as KHR_materials_variants: the root list (variant f = skin family f) and a
// primitive's mappings; null when `material` is no replaced slot.
void write_variants(Document& doc, const Scene& scene);
Json variant_mappings(const Scene& scene, int material);

// glTF mesh per scene mesh (-1 for meshes without triangles).
std::vector<int> write_meshes(Document& doc, const Scenes& scenes);
// Root nodes carrying the meshes (body part submodels, then meshes no body part uses).
std::vector<int> write_mesh_nodes(Document& doc, const Scenes& scenes,
                                  const std::vector<int>& meshes, int skin);

// One animation per sequence and blend, then one per animation no sequence plays (extras
// "sequence_index": -1); returns how many were written.
int write_animations(Document& doc, const Scenes& scenes);

// Everything GameData holds, in the scene's own units and axes: one JSON object.
void game_data_extras(JsonWriter& w, const Scene& source, double metres_per_unit);
// The extras members of a sequence (blend -1: not written), in an object the caller opened.
void sequence_members(JsonWriter& w, const Sequence& sequence, int index, int blend);
// Extras of a glTF image made from an Indexed8 scene image (a Half-Life texture): that it is
// an exact 8-bit texture, and its palette, so that the way back keeps its size and colours
// (importers/gltf/gltf_game_data.cpp) instead of resizing and re-quantising it. Null for
// other images.
Json exact_texture_extras(const Image& image);

} // namespace gb::gltf
