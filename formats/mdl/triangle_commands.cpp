#include "formats/mdl/triangle_commands.h"

namespace gb::mdl {

std::vector<CommandTriangle> command_triangles(const compiled::TriangleCommand& command) {
  const auto& v = command.corners;
  std::vector<CommandTriangle> out;
  if (v.size() < 3) return out;
  out.reserve(v.size() - 2);
  for (size_t i = 0; i + 2 < v.size(); ++i) {
    if (command.fan)
      out.push_back({v[0], v[i + 1], v[i + 2]});
    else if (i % 2 == 0)
      out.push_back({v[i], v[i + 1], v[i + 2]});
    else
      out.push_back({v[i + 1], v[i], v[i + 2]});
  }
  return out;
}

std::vector<CommandTriangle> mesh_triangles(const compiled::Mesh& mesh) {
  std::vector<CommandTriangle> out;
  out.reserve(triangle_count(mesh));
  for (const compiled::TriangleCommand& command : mesh.commands) {
    std::vector<CommandTriangle> part = command_triangles(command);
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

size_t triangle_count(const compiled::Mesh& mesh) {
  size_t count = 0;
  for (const compiled::TriangleCommand& command : mesh.commands)
    count += command.corners.size() < 3 ? 0 : command.corners.size() - 2;
  return count;
}

} // namespace gb::mdl
