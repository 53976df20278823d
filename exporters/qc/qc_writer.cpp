// write_qc_project: plan the file names, make the SMDs, BMPs and the QC, then write them, the
// QC last, so that a QC on disk always names companions that exist.
#include "exporters/qc/qc_writer.h"

#include "core/error.h"
#include "core/files.h"
#include "exporters/bmp/bmp_writer.h"
#include "exporters/qc/qc_file_plan.h"
#include "exporters/qc/qc_text.h"

#include <algorithm>

namespace gb {

namespace fs = std::filesystem;

namespace {

// Bones the animation animates and their ancestors (so that parents still match on reading).
Scene animation_scene(const Scene& scene, int animation) {
  const Animation& source = scene.animations[size_t(animation)];
  std::vector<uint8_t> keep(scene.bones.size(), 0);
  for (size_t b = scene.bones.size(); b-- > 0;) {
    if (b < source.bone_present.size() && source.bone_present[b]) keep[b] = 1;
    if (keep[b] && scene.bones[b].parent >= 0) keep[size_t(scene.bones[b].parent)] = 1;
  }
  Scene out;
  std::vector<int> index(scene.bones.size(), -1);
  std::vector<int> kept;
  for (size_t b = 0; b < scene.bones.size(); ++b) {
    if (!keep[b]) continue;
    Bone bone = scene.bones[b];
    bone.parent = bone.parent >= 0 ? index[size_t(bone.parent)] : -1;
    index[b] = int(out.bones.size());
    kept.push_back(int(b));
    out.bones.push_back(bone);
  }
  Animation reduced = source;
  reduced.bone_count = int(kept.size());
  reduced.bone_present.assign(kept.size(), 0);
  reduced.poses.clear();
  for (int f = 0; f < source.frame_count(); ++f)
    for (int b : kept) reduced.poses.push_back(source.pose(f, b));
  for (size_t k = 0; k < kept.size(); ++k)
    reduced.bone_present[k] =
        size_t(kept[k]) < source.bone_present.size() && source.bone_present[size_t(kept[k])];
  out.animations.push_back(std::move(reduced));
  return out;
}

bool animates_every_bone(const Scene& scene, int animation) {
  const Animation& source = scene.animations[size_t(animation)];
  if (source.bone_count != int(scene.bones.size())) return false;
  for (uint8_t present : source.bone_present)
    if (!present) return false;
  return true;
}

void add_smds(const qcw::FilePlan& plan, const fs::path& dir, const SmdWriteOptions& options,
              std::vector<FileToWrite>& files) {
  const Scene& scene = plan.scene;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (plan.write_mesh[m])
      files.push_back({dir / plan.mesh_files[m], write_smd_reference(scene, int(m), options)});
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    if (!plan.write_animation[a]) continue;
    std::string text = animates_every_bone(scene, int(a))
                           ? write_smd_animation(scene, int(a), options)
                           : write_smd_animation(animation_scene(scene, int(a)), 0, options);
    files.push_back({dir / plan.animation_files[a], std::move(text)});
  }
}

void add_images(const qcw::FilePlan& plan, const fs::path& dir, std::vector<FileToWrite>& files) {
  for (size_t i = 0; i < plan.scene.images.size(); ++i) {
    if (plan.image_files[i].empty()) continue;
    const std::string bytes = write_bmp(plan.scene.images[i]);
    for (const auto& file : plan.image_files[i]) files.push_back({dir / file, bytes});
  }
}

[[noreturn]] void fail_scene(const fs::path& qc, const std::string& what) {
  fail_in_file(qc.string(), "cannot write this scene: " + what);
}

// Indices the writer follows must be in range, so that a malformed scene is an error, not a
// crash.
void check_scene(const Scene& scene, const fs::path& qc) {
  const size_t bones = scene.bones.size();
  for (const auto& part : scene.game.body_parts)
    for (const auto& model : part.models)
      if (model.mesh >= int(scene.meshes.size()))
        fail_scene(qc, "body model '" + model.name + "' names mesh " + std::to_string(model.mesh));
  for (const auto& mesh : scene.meshes) {
    if (mesh.bind_pose.size() != bones) fail_scene(qc, "mesh '" + mesh.name + "' bind pose size");
    for (const auto& triangle : mesh.triangles) {
      if (triangle.material < 0 || triangle.material >= int(scene.materials.size()))
        fail_scene(qc,
                   "mesh '" + mesh.name + "' uses material " + std::to_string(triangle.material));
      for (const auto& corner : triangle.corners)
        if (corner.bone < 0 || size_t(corner.bone) >= bones)
          fail_scene(qc, "mesh '" + mesh.name + "' uses bone " + std::to_string(corner.bone));
    }
  }
  for (const auto& material : scene.materials)
    if (material.image >= int(scene.images.size()))
      fail_scene(qc,
                 "material '" + material.name + "' names image " + std::to_string(material.image));
  for (const auto& animation : scene.animations)
    if (size_t(animation.bone_count) != bones || animation.bone_present.size() != bones ||
        animation.poses.size() % std::max<size_t>(bones, 1) != 0)
      fail_scene(qc, "animation '" + animation.name + "' does not match the bone table");
  for (const auto& seq : scene.game.sequences)
    for (int blend : seq.blends)
      if (blend < 0 || blend >= int(scene.animations.size()))
        fail_scene(qc, "sequence '" + seq.name + "' names animation " + std::to_string(blend));
  for (const auto& group : scene.game.texture_groups)
    for (const auto& family : group.families)
      for (int m : family)
        if (m < 0 || m >= int(scene.materials.size()))
          fail_scene(qc, "texture group '" + group.name + "' names material " + std::to_string(m));
}

} // namespace

void write_qc_project(const Scene& scene, const fs::path& qc_path, const QcWriteOptions& options) {
  if (scene.coordinates.up != UpAxis::Z)
    fail_in_file(qc_path.string(), "the scene is Y-up; convert it to Half-Life axes (Z up) first");
  check_scene(scene, qc_path);
  const qcw::FilePlan plan = qcw::plan_files(scene);
  if (options.messages)
    options.messages->insert(options.messages->end(), plan.renames.begin(), plan.renames.end());
  const fs::path dir = qc_path.parent_path().empty() ? fs::path(".") : qc_path.parent_path();
  // Every file is made before the first is written, and the set is refused whole (an output
  // over a file the command read, a folder in the way): a refusal leaves nothing behind.
  std::vector<FileToWrite> files;
  add_smds(plan, dir, options.smd, files);
  add_images(plan, dir, files);
  std::string text;
  qcw::write_header(plan, text);
  qcw::write_bodies(plan, text);
  qcw::write_links(plan, text);
  qcw::write_sequences(plan, text);
  files.push_back({qc_path, std::move(text)});
  write_files_atomic(files, {dir / plan.cd}); // `..` in SMD names climbs out of $cd
}

} // namespace gb
