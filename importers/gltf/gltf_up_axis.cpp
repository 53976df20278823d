// The hint for files exported by Blender with "+Y Up" unticked: Blender then writes its own
// axes (Z up) into a format that says Y is up, so the model lies on its back once converted.
// The file cannot tell us, so the reader only suggests --up z and never guesses.
#include "importers/gltf/gltf_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gb::gltf_in {

void suggest_z_up(Context& ctx, const Scene& scene) {
  if (ctx.model.asset.generator.find("Blender") == std::string::npos) return;
  glm::vec3 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& triangle : mesh.triangles)
      for (const Vertex& corner : triangle.corners) {
        low = glm::min(low, corner.position);
        high = glm::max(high, corner.position);
      }
  if (!(low.x <= high.x)) return; // no vertex
  // Tallest along Z, and standing on Z = 0 rather than on Y = 0 as a Y-up model does (a
  // turret with a long gun along Z is tallest along Z too, but stands on Y = 0).
  const glm::vec3 extent = high - low;
  const float ground = 0.01f * extent.z;
  const bool stands_on_z = std::abs(low.z) <= ground, stands_on_y = std::abs(low.y) <= ground;
  if (extent.z > extent.y && extent.z > extent.x && stands_on_z && !stands_on_y)
    ctx.warn("written by Blender and tallest along Z: if it was exported with \"+Y Up\" "
             "unticked it lies on its back; convert with --up z to read Z as up");
}

} // namespace gb::gltf_in
