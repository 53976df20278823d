// OBJ, FBX, DAE and whatever else Assimp 5.2 reads, into the neutral scene.
//
// The scene comes back in glTF's frame, exactly like read_gltf: coordinates {UpAxis::Y, 1
// metre per unit}, a character facing +Z; callers wanting Half-Life units run
// convert_coordinates. What is read:
//  - axes and units: FBX's global settings (UpAxis, FrontAxis, CoordAxis with their signs,
//    UnitScaleFactor in centimetres) are applied here, because Assimp 5.2.5 applies neither
//    (Z-up 3ds Max and Y-up Maya files both come out Y up in metres, front = +Z). OBJ is taken
//    as Y-up metres (Blender's exporter default); Collada's up axis and unit Assimp applies.
//  - bones: the joints of every skin (aiBone names) plus the nodes between two of them
//    (parents first); a file without skins makes every node that carries a mesh, and its
//    ancestors below Assimp's root, a bone. Transforms above the top bones fold into the
//    roots. Bone poses are rigid: each bone keeps its model-space position and orientation,
//    scale is dropped (once-per-file warning) so that vertices keep their place relative to
//    every bone even under Blender's and Maya's 100x armature scales. Bone::rest comes from
//    the node transforms, which in an FBX are the scene's pose when it was saved (Blender
//    writes the armature's current pose); the skin's rest is Mesh::bind_pose. FBX pivots are
//    collapsed into the nodes (no "$AssimpFbx$" helper bones).
//  - meshes: one scene Mesh per node that carries meshes, vertices in model space: skinned
//    ones at the bind pose (Mesh::bind_pose from the mesh node's world times the inverse
//    aiBone::mOffsetMatrix), unskinned ones baked with the node's rest world and bound with
//    weight 1 to the nearest bone at or above the node. Vertex::weights holds every non-zero
//    influence normalised, heaviest first; Vertex::bone is the heaviest (ties: lowest index).
//    Points and lines are skipped with a warning; uv is Assimp's (v up, the scene's convention).
//  - materials: one per Assimp material used; the diffuse (or base colour) texture from a file
//    relative to the model's folder (case-insensitive, '\\' or '/'), else the bare file name
//    there, or embedded ("*N" or by name) decoded with decode_image. A missing texture is a
//    warning and the material keeps its diffuse colour in base_color.
//  - animations: each aiAnimation sampled at options.fps from its first to its last key (25
//    ticks per second when the file says 0). Channels on nodes that move no bone are ignored
//    with a warning.
// Dropped with one warning each: blend shapes, morph and mesh animations, node scale, vertex
// colours. UTF-16 text (OBJ, MTL with a byte order mark) is read as UTF-8.
// Errors (Assimp's own message, e.g. for FBX older than 2011; no meshes; damaged references)
// are gb::Error naming the file. A binary FBX whose record or property lengths run past their
// parent is refused at that byte before Assimp sees it, and every import runs first in a child
// process (assimp_guard.h): when Assimp crashes or hangs there (120 s) the file is refused and
// goldbridge lives.
#pragma once

#include "core/scene.h"
#include "importers/image/picture_header.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace gb {

struct AssimpReadOptions {
  float fps = 30.0f; // rate animations are sampled at
  // .mtl and texture files outside the model's folder tree are refused with a warning unless
  // this is set (core/outside_files.h).
  bool allow_outside_files = false;
  // Pixels the textures the model's materials use may hold together, checked from each
  // image's header before it is decoded (as for glTF).
  uint64_t max_pixels = kDefaultMaxModelPixels;
};

// Warnings ("file: text") go to `warnings` when given, else to scene.warnings.
Scene read_assimp(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr,
                  const AssimpReadOptions& options = {});

// From memory, for the fuzzer: `name`'s extension is the format hint; external files (.mtl,
// textures) are not looked up.
Scene parse_assimp(std::span<const uint8_t> bytes, const std::string& name,
                   std::vector<std::string>* warnings = nullptr,
                   const AssimpReadOptions& options = {});

} // namespace gb
