// compile_model: runs the compile steps in order and fills the header fields, then checks the
// model-wide engine limits, so that nothing is ever written for a model the engine would
// refuse. Per-mesh limits (vertices, normals, triangles, meshes, textures) are checked by the
// geometry step where the SMD that breaks them is known.
#include "exporters/mdl/mdl_compiler.h"
#include "core/error.h"
#include "exporters/mdl/anim_offsets.h"
#include "exporters/mdl/compile_steps.h"
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>
#include <filesystem>

namespace gb {
namespace {

// $modelname with its extension replaced by .mdl (§4); the source's name when there is none.
std::string header_name(const Scene& scene, const CompileOptions& options,
                        std::vector<std::string>* messages) {
  std::string name = scene.game.model_name;
  if (name.empty()) name = std::filesystem::path(options.source_name).filename().string();
  if (name.empty()) name = "model";
  const size_t slash = name.find_last_of("/\\");
  const size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) name.erase(dot);
  name += ".mdl";
  return compile::fit_path_name(name, mdl::kLongName - 1, "$modelname", options.source_name,
                                messages);
}

void check_count(const CompileOptions& options, size_t count, int limit, const std::string& what,
                 const std::string& advice) {
  if (count > size_t(limit))
    fail_in_file(options.source_name, "the model has " + std::to_string(count) + " " + what +
                                          ", the limit is " + std::to_string(limit) + "; " +
                                          advice);
}

void check_model_limits(const compiled::Model& model, const CompileOptions& options) {
  check_count(options, model.bones.size(), options.limits.bones, "bones", "remove unused bones");
  check_count(options, model.sequences.size(), options.limits.sequences, "sequences",
              "remove sequences");
  check_count(options, model.controllers.size(), options.limits.controllers, "bone controllers",
              "remove $controller lines");
  check_count(options, model.attachments.size(), options.limits.attachments, "attachments",
              "remove $attachment lines");
  check_count(options, model.hitboxes.size(), options.limits.hitboxes, "hitboxes",
              "remove $hbox lines");
  check_count(options, model.sequence_groups.size(), options.limits.sequence_groups,
              "sequence groups", "use fewer $sequencegroup lines or a larger $sequencegroupsize");
  check_count(options, size_t(std::max(0, model.transition_nodes)), options.limits.transition_nodes,
              "transition nodes", "renumber the nodes");
  check_count(options, model.skin_families.size(), options.limits.skin_families, "skin families",
              "use fewer $texturegroup families");
  for (const compiled::Sequence& seq : model.sequences) {
    const std::string which = "in sequence '" + seq.name + "'";
    check_count(options, seq.events.size(), options.limits.events, "events " + which,
                "remove events");
    check_count(options, seq.pivots.size(), options.limits.pivots, "pivots " + which,
                "remove pivots");
    check_count(options, seq.blends.size(), options.limits.blends, "blends " + which,
                "use fewer blend SMDs");
    check_count(options, size_t(std::max(0, seq.frame_count)), options.limits.frames,
                "frames " + which, "split the animation");
    const size_t offset = compile::largest_channel_offset(seq, model.bones.size());
    if (options.check_channel_offsets && offset > compile::kMaxChannelOffset)
      fail_in_file(options.source_name,
                   "sequence '" + seq.name + "': its animation needs channel offsets up to " +
                       std::to_string(offset) + " bytes, the format's 16-bit offsets reach " +
                       std::to_string(compile::kMaxChannelOffset) +
                       "; split the sequence into shorter ones (goldbridge convert does it)");
  }
}

// A scene with triangles that no body part shows would compile to a model with nothing to
// draw (a lone SMD once did); refuse it instead.
void check_body_parts(const Scene& scene, const CompileOptions& options) {
  size_t meshes = 0;
  for (const Mesh& mesh : scene.meshes) meshes += mesh.triangles.empty() ? 0 : 1;
  if (meshes > 0 && scene.game.body_parts.empty())
    fail_in_file(options.source_name, "the scene has " + std::to_string(meshes) +
                                          " meshes but no body parts, so the model would show "
                                          "nothing; add $body lines (or convert from a mesh file)");
}

} // namespace

compiled::Model compile_model(const Scene& scene, const CompileOptions& options,
                              std::vector<std::string>* messages) {
  check_body_parts(scene, options);
  compiled::Model model;
  model.name = header_name(scene, options, messages);
  const compile::BoneTable table = compile::build_bone_table(scene, options, messages);
  model.bones = table.bones;
  compile::compile_geometry(scene, table, options, model, messages);
  compile::compile_sequences(scene, table, options, model, messages);
  compile::compile_links(scene, table, options, model, messages);
  // $eyeposition gets the same fixed +90 degree turn as sequence roots (§4): (x, y, z) ->
  // (-y, x, z), unscaled. The boxes are stored as the QC gives them.
  const glm::vec3 eye = scene.game.eye_position;
  model.eye_position = glm::vec3(-eye.y, eye.x, eye.z);
  model.min = scene.game.bbox_min;
  model.max = scene.game.bbox_max;
  model.bbmin = scene.game.cbox_min;
  model.bbmax = scene.game.cbox_max;
  model.flags = scene.game.flags;
  model.external_textures = scene.game.external_textures;
  if (model.sequence_groups.empty()) model.sequence_groups.push_back({"default", ""});
  check_model_limits(model, options);
  return model;
}

} // namespace gb
