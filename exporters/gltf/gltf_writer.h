// glTF 2.0 writer for the neutral scene (coordinates.md §5-§8).
//
// The scene is expected in the Half-Life frame (Z up, SMD axes: a character faces -Y); a copy
// is converted to glTF's Y-up metres, so the character faces +Z. The output kind follows the
// extension: ".glb" writes one binary file; ".gltf" writes the JSON plus "<stem>.bin" and one
// PNG per texture beside it. Every file is written atomically; the same scene and options
// always give the same bytes.
//
// What ends up where:
//  - bones: one node each (nodes 0..bones-1, same order), rest pose as TRS; one skin with all
//    bones as joints and inverse bind matrices of the rest pose; a node "<model>" holds the
//    root bones so the whole skeleton has one root;
//  - meshes: one glTF mesh per scene mesh, one primitive per material, rigid skinning
//    (JOINTS_0 = Vertex::bone, WEIGHTS_0 = 1,0,0,0); vertices authored in another bind pose
//    are moved through their bone so the rest pose shows them where they were;
//  - body parts: every submodel is a root node "<part>/<model>" carrying its mesh (skinned
//    mesh nodes are kept at the root, where glTF says their transform is meaningless anyway),
//    extras {"bodygroup", "index", "default"}; submodel 0 is the default;
//  - materials: baseColorTexture from the image (8-bit images as palette PNGs with their 256
//    colours, others RGBA; masked: palette index 255 has alpha 0 through tRNS, alphaMode MASK),
//    additive -> BLEND, fullbright -> KHR_materials_unlit, all flags in extras; skin families
//    -> KHR_materials_variants;
//  - animations: one per sequence and blend ("<seq>", or "<seq>_blend<k>" when it blends),
//    LINEAR, every bone keyed at every frame (time = frame / fps), all keys of an animation in
//    one buffer view;
//  - extras on the scene: every GameData field with the scene's own values (model units, the
//    axes scene.h states), so nothing is lost.
#pragma once

#include "core/scene.h"

#include <filesystem>

namespace gb {

struct GltfWriteOptions {
  // Metres per scene unit (one Half-Life unit is one inch by default).
  double scale = 0.0254;
  // Add each sequence's LX/LY/LZ linear movement back to the root bones, so that a walk
  // travels instead of walking on the spot as the engine stores it.
  bool restore_linear_movement = true;
  // Encode large textures on a second thread while the rest of the file is built. The bytes
  // written are the same either way; false keeps everything on the calling thread.
  bool texture_thread = true;
};

// Throws gb::Error naming the output when the extension is neither .glb nor .gltf, when the
// scene is inconsistent (a vertex bound to a missing bone, an image whose pixels do not match
// its size) or when a file cannot be written.
void write_gltf(const Scene& scene, const std::filesystem::path& output,
                const GltfWriteOptions& options = {});

} // namespace gb
