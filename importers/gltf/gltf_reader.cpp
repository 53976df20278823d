#include "importers/gltf/gltf_reader.h"

#include "importers/gltf/gltf_internal.h"

namespace gb {

Scene read_gltf(const std::filesystem::path& path, std::vector<std::string>* warnings,
                const GltfReadOptions& options) {
  gltf_in::Context ctx;
  ctx.file = path.string();
  gltf_in::load_document(path, ctx);
  Scene scene;
  scene.coordinates = CoordinateSystem{UpAxis::Y, 1.0};
  const gltf_in::NodeTree tree = gltf_in::build_tree(ctx);
  const gltf_in::Skeleton skeleton = gltf_in::choose_bones(ctx, tree);
  scene.bones = gltf_in::make_bones(ctx, tree, skeleton);
  gltf_in::MaterialTable materials = gltf_in::read_materials(ctx, scene);
  std::vector<int> mesh_of_node;
  gltf_in::read_meshes(ctx, tree, skeleton, materials, scene, mesh_of_node);
  const std::vector<int> animation_of_gltf = gltf_in::read_animations(
      ctx, tree, skeleton, gltf_in::animation_rates(ctx, options.fps), scene);
  gltf_in::restore_game_data(ctx, mesh_of_node, animation_of_gltf, scene);
  scene.warnings = ctx.warnings;
  if (warnings) warnings->insert(warnings->end(), ctx.warnings.begin(), ctx.warnings.end());
  return scene;
}

} // namespace gb
