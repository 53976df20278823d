#include "importers/assimp/assimp_reader.h"

#include "core/files.h"
#include "importers/assimp/assimp_internal.h"

namespace gb {
namespace {

Scene read_document(std::string bytes, const std::string& name, assimp_in::Context& ctx,
                    std::vector<std::string>* warnings, const AssimpReadOptions& options) {
  ctx.max_pixels = options.max_pixels;
  Assimp::Importer importer;
  const aiScene& source = *assimp_in::load_scene(importer, std::move(bytes), name, ctx);
  Scene scene;
  scene.coordinates = CoordinateSystem{UpAxis::Y, 1.0};
  const assimp_in::Frame frame = assimp_in::file_frame(ctx, source);
  const assimp_in::NodeTree tree = assimp_in::build_tree(source);
  const assimp_in::Skeleton skeleton = assimp_in::choose_bones(ctx, source, tree);
  scene.bones = assimp_in::make_bones(ctx, tree, skeleton, frame);
  const assimp_in::MaterialTable materials = assimp_in::read_materials(ctx, source, scene);
  assimp_in::read_meshes(ctx, source, tree, skeleton, frame, materials, scene);
  assimp_in::read_animations(ctx, source, tree, skeleton, frame, options.fps, scene);
  if (warnings)
    warnings->insert(warnings->end(), ctx.warnings.begin(), ctx.warnings.end());
  else
    scene.warnings = std::move(ctx.warnings);
  return scene;
}

} // namespace

Scene read_assimp(const std::filesystem::path& path, std::vector<std::string>* warnings,
                  const AssimpReadOptions& options) {
  assimp_in::Context ctx;
  ctx.file = path.string();
  ctx.folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  ctx.external_files = true;
  ctx.allow_outside = options.allow_outside_files;
  return read_document(read_file(path), ctx.file, ctx, warnings, options);
}

Scene parse_assimp(std::span<const uint8_t> bytes, const std::string& name,
                   std::vector<std::string>* warnings, const AssimpReadOptions& options) {
  assimp_in::Context ctx;
  ctx.file = name;
  return read_document(std::string(bytes.begin(), bytes.end()), name, ctx, warnings, options);
}

} // namespace gb
