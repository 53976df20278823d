// The steps of compile_model, in the order it runs them. Each takes plain data and fills its
// part of the compiled model; see studiomdl-behaviour.md for what each step reproduces.
#pragma once

#include "core/scene.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/compiled_model.h"

#include <string>
#include <vector>

namespace gb::compile {

// Compiled bones and how scene bones map onto them.
struct BoneTable {
  std::vector<compiled::Bone> bones;  // value[] = default pose (scaled), scale[] still 0
  std::vector<int> scene_to_compiled; // per Scene::bones entry, -1 when pruned
};

// 1. Bone table (§8): bones used by vertices (and their ancestors), plus bones that
//    attachments, hitboxes, hit groups and controllers name (kept, with a message saying
//    studiomdl would have dropped them); $renamebone applied; at most 127 bones.
BoneTable build_bone_table(const Scene& scene, const CompileOptions& options,
                           std::vector<std::string>* messages);

// 2. Geometry and textures (§7, §11, §14): body parts with their models, bone-local vertices
//    and normals merged, meshes per texture with strip/fan commands, textures cropped/padded
//    with texel coordinates, chrome handling, skin families. Fills model.body_parts,
//    model.textures, model.skin_ref_count, model.skin_families.
void compile_geometry(const Scene& scene, const BoneTable& bones, const CompileOptions& options,
                      compiled::Model& model, std::vector<std::string>* messages);

// 3. Sequences (§10, §12, §13): frames, loop fix-up, motion extraction, events, pivots, blends,
//    per-bone quantisation scales (written into model.bones[i].scale), RLE streams, sequence
//    bounding boxes (posing model.body_parts' vertices), transition table, sequence groups.
void compile_sequences(const Scene& scene, const BoneTable& bones, const CompileOptions& options,
                       compiled::Model& model, std::vector<std::string>* messages);

// 4. Controllers, attachments and hitboxes (§8.6, §9), automatic hitboxes from
//    model.body_parts' vertices when the QC gives none (`-h` prints them into messages).
void compile_links(const Scene& scene, const BoneTable& bones, const CompileOptions& options,
                   compiled::Model& model, std::vector<std::string>* messages);

} // namespace gb::compile
