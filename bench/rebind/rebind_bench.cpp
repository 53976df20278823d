// rebind_bench MODEL.glb [ANIMATION]: reads a glTF, converts it to Half-Life units (as the
// pipeline does before rebinding) and prints, for each rigid rebinding method, the mean and
// max error against the source skinning (over the named animation, else all, plus the rest
// pose), the error at the rest pose alone, the helper bones made and the time the rebinding
// took (which includes measuring the result once).
#include "core/coordinates.h"
#include "core/rigging/rigid_rebind.h"
#include "importers/gltf/gltf_reader.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

struct Method {
  const char* name;
  gb::RebindMethod method;
};

std::vector<int> measured_animations(const gb::Scene& scene, const char* name) {
  if (!name) return {};
  for (size_t a = 0; a < scene.animations.size(); ++a)
    if (scene.animations[a].name == name) return {int(a)};
  std::string known;
  for (const gb::Animation& a : scene.animations) known += " '" + a.name + "'";
  throw std::runtime_error(std::string("no animation '") + name + "'; the file has" + known);
}

void print_scene(const gb::Scene& scene) {
  size_t corners = 0;
  for (const gb::Mesh& mesh : scene.meshes) corners += mesh.triangles.size() * 3;
  int frames = 0;
  for (const gb::Animation& a : scene.animations) frames += a.frame_count();
  std::printf("%zu bones, %zu meshes, %zu corners, %zu animations (%d frames)\n",
              scene.bones.size(), scene.meshes.size(), corners, scene.animations.size(), frames);
}

// Appends an animation without frames: measuring over it alone measures the rest pose alone.
int add_empty_animation(gb::Scene& scene) {
  gb::Animation empty;
  empty.name = "rebind_bench_rest_only";
  empty.bone_count = int(scene.bones.size());
  empty.bone_present.assign(scene.bones.size(), 0);
  scene.animations.push_back(empty);
  return int(scene.animations.size() - 1);
}

void run(const gb::Scene& source, const Method& method, const std::vector<int>& animations,
         int rest_only) {
  gb::Scene scene = source;
  gb::RebindOptions options;
  options.method = method.method;
  const auto start = std::chrono::steady_clock::now();
  const gb::RebindReport report = gb::rebind_rigidly(scene, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The report covers every animation; measure again over the requested ones.
  const gb::SkinningError error = gb::rigid_binding_error(scene, animations);
  const gb::SkinningError rest = gb::rigid_binding_error(scene, {rest_only});
  std::printf("%-11s mean %8.4f  max %8.4f  (%zu samples)  rest pose mean %7.4f max %7.4f  "
              "helpers %3d (%d vertices)  %7.1f ms\n",
              method.name, error.mean, error.max, error.samples, rest.mean, rest.max,
              report.helper_bones, report.helper_vertices, ms);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: rebind_bench MODEL.glb [ANIMATION]\n");
    return 2;
  }
  try {
    gb::Scene scene = gb::read_gltf(argv[1]);
    gb::convert_coordinates(scene, gb::CoordinateSystem{gb::UpAxis::Z, 0.0254});
    const std::vector<int> animations = measured_animations(scene, argc == 3 ? argv[2] : nullptr);
    print_scene(scene);
    const int rest_only = add_empty_animation(scene); // adds no frame to what is measured
    std::printf("errors in Half-Life units over %s plus the rest pose\n",
                argc == 3 ? argv[2] : "every animation");
    const Method methods[] = {{"max-weight", gb::RebindMethod::MaxWeight},
                              {"min-error", gb::RebindMethod::MinError},
                              {"helpers", gb::RebindMethod::Helpers}};
    for (const Method& method : methods) run(scene, method, animations, rest_only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
