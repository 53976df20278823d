// Vertex colours baked into textures: GoldSrc draws every triangle with a texture and has no
// vertex colours, and many low-poly kit models (Kenney, Quaternius, MagicaVoxel exports) carry
// their colours only as COLOR_0.
//  - Untextured material: a palette texture with one 8x8 block per distinct colour (at most
//    256; beyond that, colours are merged by dropping low bits until 256 remain), and every
//    corner of a triangle reads the centre of its triangle's block. GoldSrc cannot blend
//    colours across a triangle, so each triangle takes one colour: the colour two or three of
//    its corners share, else the mean of the three (8-bit sRGB, alpha included).
//  - Textured material: the colours, interpolated across each triangle, are multiplied (in
//    linear light) into a copy of the texture, unless two triangles with different colours
//    cover the same texel or a texture coordinate leaves [0, 1] (tiling): then the texture is
//    kept unchanged with a warning.
// Materials also used by uncoloured triangles are copied ("<name>_vc") for the coloured ones.
// Runs after make_missing_uvs (a textured material needs uvs to multiply into) and before
// make_textures_indexed, which then resizes and quantises the textures.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

// Side of the block of texels each colour gets in a palette texture.
constexpr int kVertexColorBlock = 8;

// One report line per material saying what was done; clears Triangle::vertex_colored.
void bake_vertex_colors(Scene& scene, std::vector<std::string>* report);

} // namespace gb
