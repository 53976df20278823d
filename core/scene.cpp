#include "core/scene.h"

#include "core/strings.h"

namespace gb {

int find_bone(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.bones.size(); ++i)
    if (scene.bones[i].name == name) return int(i);
  return -1;
}

int find_bone_ignore_case(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.bones.size(); ++i)
    if (equals_ignore_case(scene.bones[i].name, name)) return int(i);
  return -1;
}

int find_material(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.materials.size(); ++i)
    if (equals_ignore_case(scene.materials[i].name, name)) return int(i);
  return -1;
}

} // namespace gb
