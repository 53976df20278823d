// glTF 2.0 reader: .glb, or .gltf with its .bin, embedded buffers and data: URIs.
//
// The scene comes back in glTF's own frame (coordinates {UpAxis::Y, 1 metre per unit});
// callers wanting Half-Life units run convert_coordinates. What is read:
//  - bones: the joints of every skin plus the nodes between two of them (parents first); a
//    file without skins makes every node that carries a mesh, and its ancestors, a bone, so
//    that node animations (BoxAnimated) survive. Transforms of nodes above the top bones are
//    folded into the root bones. Scale is not representable in a BonePose and is dropped
//    (once-per-file warning); vertices of unskinned meshes keep it (baked).
//  - meshes: one scene Mesh per mesh node instance, baked into model space at rest
//    (unskinned) or left in the skin's bind space (skinned: the node transform is ignored, as
//    the specification says). Mesh::bind_pose comes from the inverse bind matrices.
//    Vertex::weights holds every non-zero influence of all JOINTS_n/WEIGHTS_n sets,
//    normalised; Vertex::bone is the heaviest. Unskinned meshes are bound with weight 1 to the
//    nearest bone at or above their node.
//  - triangles, strips and fans (points and lines are skipped with a warning); byteStride,
//    normalised integers, KHR_mesh_quantization and sparse accessors; v flipped (v = 1 - v).
//  - materials one per glTF material (+ one default when a primitive has none), baseColor
//    texture decoded to Rgba8 with KHR_texture_transform baked into the UVs; MASK -> kMasked,
//    KHR_materials_unlit -> kFullbright, BLEND -> no flag and a warning (Half-Life's additive
//    looks nothing like alpha blending), unless goldbridge's own extras give the flags.
//  - animations: each glTF animation sampled at `fps` from its first to its last key (LINEAR
//    with slerp, STEP, CUBICSPLINE), every bone's local pose per frame.
//  - extras.goldbridge written by our glTF writer: GameData restored (and its values
//    converted into this frame), animations named and timed as they were exported.
//  - COLOR_0 per corner (Vertex::color, Triangle::vertex_colored), for core/textures to bake;
//  - morph targets applied at their default weights (node weights, else the mesh's) and
//    dropped, one warning per mesh; animations driving only weights dropped, one warning each.
// Required extensions that
// cannot be served (Draco, BasisU, meshopt, WebP, ...) and every malformed offset, count or
// stride throw gb::Error naming the file and the object.
#pragma once

#include "core/scene.h"
#include "importers/image/picture_header.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace gb {

struct GltfReadOptions {
  float fps = 30.0f; // sampling rate of animations without goldbridge extras
  // glTF says Y is up. Z reads a file exported by Blender with "+Y Up" unticked (Blender's own
  // axes: Z up, a character facing -Y) as it was meant. With Y, a Blender-made file whose
  // content is tallest along Z gets one warning suggesting Z; the reader never guesses.
  UpAxis up = UpAxis::Y;
  // Images and buffers outside the file's folder tree are refused (an image with a warning,
  // a buffer with an error) unless this is set (core/outside_files.h).
  bool allow_outside_files = false;
  // Pixels the images the model's materials use may hold together (checked from the image
  // headers before decoding); images no material of a drawn mesh uses are never decoded.
  uint64_t max_pixels = kDefaultMaxModelPixels;
};

Scene read_gltf(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr,
                const GltfReadOptions& options = {});

// The same from memory: a .glb (recognised by its "glTF" magic) or .gltf JSON text, `name`
// used in messages. Nothing outside `bytes` is read: buffers and images must be embedded
// (GLB chunk or data: URI); an external URI is an error naming it.
Scene parse_gltf(std::span<const uint8_t> bytes, const std::string& name,
                 std::vector<std::string>* warnings = nullptr, const GltfReadOptions& options = {});

} // namespace gb
