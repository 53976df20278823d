#include "importers/gltf/gltf_reader.h"

#include "importers/gltf/gltf_internal.h"

namespace gb {

namespace gltf_in {

Scene scene_of_document(Context& ctx, std::vector<std::string>* warnings,
                        const GltfReadOptions& options) {
  Scene scene;
  scene.coordinates = CoordinateSystem{options.up, 1.0};
  const NodeTree tree = build_tree(ctx);
  const Skeleton skeleton = choose_bones(ctx, tree);
  scene.bones = make_bones(ctx, tree, skeleton);
  MaterialTable materials = read_materials(ctx, scene);
  std::vector<int> mesh_of_node;
  read_meshes(ctx, tree, skeleton, materials, scene, mesh_of_node);
  if (options.up == UpAxis::Y) suggest_z_up(ctx, scene);
  const std::vector<int> animation_of_gltf =
      read_animations(ctx, tree, skeleton, animation_rates(ctx, options.fps), scene);
  restore_game_data(ctx, mesh_of_node, animation_of_gltf, scene);
  scene.warnings = ctx.warnings;
  if (warnings) warnings->insert(warnings->end(), ctx.warnings.begin(), ctx.warnings.end());
  return scene;
}

} // namespace gltf_in

Scene read_gltf(const std::filesystem::path& path, std::vector<std::string>* warnings,
                const GltfReadOptions& options) {
  gltf_in::Context ctx;
  ctx.file = path.string();
  ctx.max_pixels = options.max_pixels;
  gltf_in::load_document(path, ctx, options.allow_outside_files);
  return gltf_in::scene_of_document(ctx, warnings, options);
}

} // namespace gb
