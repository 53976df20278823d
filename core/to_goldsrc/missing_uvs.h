// Texture coordinates for meshes that came without any (OBJ without vt, glTF without
// TEXCOORD_0): every corner of such a mesh reads (0, 0), which maps the whole mesh onto one
// texel. Each triangle is instead projected onto the axis plane its face normal is closest
// to (a box projection), scaled by the mesh's largest extent so that the texture covers the
// mesh once and texel density is equal on all faces.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

// True when every corner of the mesh has the same uv (no usable texture coordinates).
bool mesh_lacks_uvs(const Mesh& mesh);

// Box-projects the uvs of every mesh that lacks them; one report line per mesh. A mesh whose
// triangles are all vertex-coloured on untextured materials is left to bake_vertex_colors.
void make_missing_uvs(Scene& scene, std::vector<std::string>* report);

} // namespace gb
