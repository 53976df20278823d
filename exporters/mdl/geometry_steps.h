// Private helpers of compile_geometry (geometry.cpp), split by algorithm: texture table and
// texel coordinates (textures.cpp), strip/fan generation (strips.cpp).
//
// Conventions chosen where studiomdl-behaviour.md leaves room (see each .cpp for the why):
//  - Textures are never cropped or padded: a texture keeps its source size, s = round(u*W),
//    t = round((1-v)*H), so the engine's s/W, t/H gives back u and 1-v (coordinates.md §7).
//    Exception: CHROME textures are stored as Valve stores them, the 64x64 window the engine's
//    generated chrome coordinates address, with s = 0, t = 63 (§11.7).
//  - Vertices keep full float precision; duplicates (same bone, every coordinate within
//    kVertexMergeDistance, core/submodel_counts.h) are merged, the first one kept.
#pragma once

#include "core/scene.h"
#include "exporters/mdl/compile_steps.h"
#include "formats/mdl/compiled_model.h"

#include <array>
#include <string>
#include <vector>

namespace gb::compile {

using Corner = compiled::TriangleCommand::Corner;
using StoredTriangle = std::array<Corner, 3>; // corners in stored (engine, clockwise) order

// Two corners are the same only if every field is (§14).
inline bool same_corner(const Corner& a, const Corner& b) {
  return a.vertex == b.vertex && a.normal == b.normal && a.s == b.s && a.t == b.t;
}

// ---- textures.cpp ----

struct TextureTable {
  std::vector<int> material_to_texture; // per Scene::materials entry, -1 = not stored
};

// Fills model.textures (pixels, palette with $gamma, flags), model.skin_ref_count and
// model.skin_families from the materials the bodies use and $texturegroup, after -t
// replacements. Throws for missing or non-indexed images, too many textures, oversized ones.
TextureTable compile_textures(const Scene& scene, const CompileOptions& options,
                              compiled::Model& model, std::vector<std::string>* messages);

// Texel coordinates of one triangle's corners (source order) on `texture`.
std::array<std::array<int16_t, 2>, 3> texel_coordinates(const Triangle& triangle,
                                                        const compiled::Texture& texture,
                                                        const std::string& where);

// ---- strips.cpp ----

// Greedy strips and fans (studiomdl-behaviour.md §14) covering every triangle exactly once,
// each command at most kMaxStripLength corners; decoding reproduces every stored winding.
std::vector<compiled::TriangleCommand> build_strips(const std::vector<StoredTriangle>& triangles);

// ---- geometry.cpp ----

// Names that are paths (header name, submodel names: the SMD path as the QC writes it) and do
// not fit a `limit`-byte field: leading folders are dropped until the rest fits, with a message
// (no engine loads anything by these names; Valve's compiler overflows the field instead).
// Throws gb::Error naming the name and the limit when even the file name is too long.
std::string fit_path_name(const std::string& name, size_t limit, const std::string& what,
                          const std::string& where, std::vector<std::string>* messages);

compiled::SubModel compile_submodel(const Scene& scene, const BodyModel& body_model,
                                    const BoneTable& bones, const TextureTable& textures,
                                    const compiled::Model& model, const CompileOptions& options);

} // namespace gb::compile
