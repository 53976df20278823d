// Triangles of a mesh's strip/fan command stream (mdl-v10.md §12.4), in the file's winding:
// clockwise seen from the front. Importers reverse them for SMD/glTF (coordinates.md §6).
#pragma once

#include "formats/mdl/compiled_model.h"

#include <array>
#include <vector>

namespace gb::mdl {

using Corner = compiled::TriangleCommand::Corner;
using CommandTriangle = std::array<Corner, 3>;

// Strip triangle i = (v[i], v[i+1], v[i+2]) for even i, (v[i+1], v[i], v[i+2]) for odd i;
// fan triangle i = (v[0], v[i+1], v[i+2]). Commands with fewer than 3 corners give none.
std::vector<CommandTriangle> command_triangles(const compiled::TriangleCommand& command);
std::vector<CommandTriangle> mesh_triangles(const compiled::Mesh& mesh);
// How many triangles mesh_triangles gives, without making them (for reserving).
size_t triangle_count(const compiled::Mesh& mesh);

} // namespace gb::mdl
