#include "cli/convert_command.h"

#include "cli/load_scene.h"
#include "core/engine_limits.h"
#include "core/error.h"
#include "core/files.h"
#include "core/linear_movement.h"
#include "core/strings.h"
#include "core/to_goldsrc/prepare.h"
#include "exporters/gltf/gltf_writer.h"
#include "exporters/mdl/fit_animation.h"
#include "exporters/mdl/mdl_compiler.h"
#include "exporters/qc/qc_writer.h"
#include "importers/bmp/bmp_reader.h"
#include "importers/image/image_reader.h"
#include "importers/qc/qc_fragment.h"

#include <algorithm>
#include <cstdio>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

// Renamings go to `messages` as "<input>: renamed ...", or are printed when it is nullptr.
void write_qc_output(Scene scene, const fs::path& qc, bool lossless, const fs::path& input,
                     std::vector<std::string>* messages) {
  // Compiled walks had their travel extracted; sources must travel again so that the
  // compiler's LX/LY/LZ extraction finds the same linear movement.
  restore_linear_movement(scene);
  QcWriteOptions options;
  options.smd.lossless = lossless;
  std::vector<std::string> renames;
  options.messages = &renames;
  write_qc_project(scene, qc, options); // folders too, once nothing refuses the files
  for (const std::string& rename : renames) {
    const std::string line = input.string() + ": " + rename;
    if (messages)
      messages->push_back(line);
    else
      std::printf("%s\n", escape_control_characters(line).c_str());
  }
}

fs::path output_path(const ConvertRequest& request, std::string* kind) {
  const std::string out_ext = extension_of(request.output);
  if (request.to.empty()) {
    *kind = out_ext.empty() ? "" : out_ext.substr(1);
    if (*kind != "glb" && *kind != "gltf" && *kind != "qc" && *kind != "mdl")
      fail_in_file(request.output.string(), "unsupported output type '" + out_ext +
                                                "' (use .glb, .gltf, .qc or .mdl, or --to)");
    return request.output;
  }
  *kind = request.to;
  if (out_ext == "." + request.to) return request.output;
  return request.output / (request.input.stem().string() + "." + request.to);
}

fs::path fragment_path(const ConvertRequest& request) {
  if (!request.qc_fragment.empty()) return request.qc_fragment;
  fs::path beside = request.input;
  beside.replace_extension(".qci");
  std::error_code ec;
  return fs::is_regular_file(beside, ec) ? beside : fs::path();
}

const EngineLimits& target_limits(const ConvertRequest& request) {
  Target target;
  if (!parse_target(request.target, &target))
    fail_in_file(request.input.string(), "unknown --target '" + request.target + "'");
  return engine_limits(target);
}

GoldsrcOptions goldsrc_options(const ConvertRequest& request) {
  GoldsrcOptions options;
  options.source = request.input.string();
  options.limits = target_limits(request);
  options.max_bones = request.max_bones;
  options.max_triangles = request.max_triangles;
  options.rebind.method = parse_rebind_method(request.rebind);
  options.rebind.helper_step = request.helper_step;
  options.textures.max_size = request.max_texture;
  options.motion = parse_motion_mode(request.motion);
  return options;
}

// glTF / FBX / OBJ scene -> what the compiler and the engine accept.
void prepare_modern_scene(Scene& scene, const ConvertRequest& request,
                          std::vector<std::string>& messages) {
  GoldsrcReport report = prepare_for_goldsrc(scene, goldsrc_options(request));
  for (std::string& line : report.lines) messages.push_back(request.input.string() + ": " + line);
  const fs::path fragment = fragment_path(request);
  if (!fragment.empty()) {
    apply_qc_fragment(scene, fragment);
    messages.push_back(request.input.string() + ": applied " + fragment.string());
  }
}

// Textures of a lone SMD, found beside it as the SMD names them or with a .bmp, .png or .tga
// extension: BMPs stay the 8-bit textures they are, others go through the texture step.
void load_smd_textures(Scene& scene, const fs::path& smd, std::vector<std::string>& messages) {
  for (Material& material : scene.materials) {
    const fs::path named = smd.parent_path() / material.name;
    std::vector<fs::path> candidates{named};
    for (const char* ext : {".bmp", ".png", ".tga", ".BMP", ".PNG", ".TGA"})
      candidates.push_back(fs::path(named).replace_extension(ext));
    std::error_code ec;
    auto found = std::find_if(candidates.begin(), candidates.end(),
                              [&](const fs::path& p) { return fs::is_regular_file(p, ec); });
    if (found == candidates.end()) {
      messages.push_back(smd.string() + ": texture '" + material.name +
                         "' not found beside it (.bmp, .png, .tga): a plain colour is used");
      continue;
    }
    scene.images.push_back(extension_of(*found) == ".bmp" ? read_bmp(*found) : read_image(*found));
    scene.images.back().name = found->filename().string();
    material.image = int(scene.images.size()) - 1;
  }
}

// A lone SMD: a reference SMD becomes a static or skinned model through the same preparation
// as glTF (one "idle" sequence of its own frame, or its animation when it has several frames).
void prepare_smd_scene(Scene& scene, const ConvertRequest& request,
                       std::vector<std::string>& messages) {
  size_t triangles = 0;
  for (const Mesh& mesh : scene.meshes) triangles += mesh.triangles.size();
  if (triangles == 0)
    fail_in_file(request.input.string(),
                 "an animation SMD (no triangles) is no model by itself: convert or compile the "
                 "QC that uses it with its reference SMD");
  for (Animation& animation : scene.animations)
    if (animation.frame_count() == 1) animation.name = "idle";
  load_smd_textures(scene, request.input, messages);
  prepare_modern_scene(scene, request, messages);
}

CompileOptions compile_options(const ConvertRequest& request) {
  CompileOptions options;
  options.source_name = request.input.string();
  options.limits = target_limits(request);
  return options;
}

} // namespace

void check_target_options(const ConvertRequest& request) {
  check_goldsrc_options(goldsrc_options(request));
}

fs::path run_convert(const ConvertRequest& request) {
  std::string kind;
  const fs::path output = output_path(request, &kind);
  std::vector<std::string> local_messages;
  std::vector<std::string>& messages = request.messages ? *request.messages : local_messages;
  const bool to_goldsrc = kind == "mdl" || kind == "qc";
  const bool prepared = is_modern_format(request.input) || extension_of(request.input) == ".smd";
  if (to_goldsrc && prepared) check_target_options(request); // before reading anything
  LoadOptions load;
  load.metres_per_unit = request.scale;
  load.fps = request.fps;
  load.up = request.up == "z" ? UpAxis::Z : UpAxis::Y;
  load.allow_outside_files = request.allow_outside_files;
  // The input, companions, textures, the fragment: never written over.
  FilesReadLog read(request.input.string());
  load.max_pixels = uint64_t(request.max_megapixels) << 20;
  // A mesh over the submodel limit is refused as it is read (a memory budget on hostile input),
  // unless --max-triangles asks convert to simplify a high-poly source it fits (SMD, glTF...).
  if (kind == "mdl" && !(prepared && request.max_triangles > 0))
    load.max_triangles_per_mesh = size_t(target_limits(request).triangles);
  Scene scene = load_scene(request.input, load);
  // What the readers changed, dropped or could not use (vertex colours, morph targets, the up
  // axis, a missing texture become a plain base colour...).
  for (const std::string& warning : scene.warnings) messages.push_back("warning: " + warning);
  if (to_goldsrc && is_modern_format(request.input))
    prepare_modern_scene(scene, request, messages);
  else if (to_goldsrc && extension_of(request.input) == ".smd")
    prepare_smd_scene(scene, request, messages);
  refuse_output_over_input(output, read.files(), request.input.string());
  if (kind == "glb" || kind == "gltf") {
    GltfWriteOptions options;
    options.scale = request.scale;
    write_gltf(scene, output, options);
  } else if (kind == "qc") {
    write_qc_output(std::move(scene), output, request.lossless, request.input, &messages);
  } else {
    // A scene from a compiled model (an .mdl, or a glTF goldbridge wrote from one) holds its
    // walks without their travel and the travel in linear_movement: give it back, so that the
    // compiler's LX/LY/LZ extraction finds the same linear movement (a no-op for other scenes).
    restore_linear_movement(scene);
    const compiled::Model model = compile_model_fitting(
        scene, compile_options(request), parse_animation_fit(request.fit_animation), &messages);
    const MdlFiles files = serialize_model(model, request.input.string());
    for (const fs::path& written : model_file_paths(files, output))
      refuse_output_over_input(written, read.files(), request.input.string());
    write_model_files(files, output);
  }
  if (!request.messages)
    for (const std::string& line : local_messages)
      std::fprintf(line.rfind("warning: ", 0) == 0 ? stderr : stdout, "%s\n",
                   escape_control_characters(line).c_str());
  return output;
}

fs::path run_decompile(const fs::path& model, const fs::path& out_dir, bool lossless) {
  if (extension_of(model) != ".mdl") fail_in_file(model.string(), "decompile reads a GoldSrc .mdl");
  FilesReadLog read(model.string()); // the model and its companions: never written over
  Scene scene = load_scene(model);
  refuse_output_over_input(out_dir, read.files(), model.string());
  fs::path qc = out_dir / (model.stem().string() + ".qc");
  write_qc_output(std::move(scene), qc, lossless, model, nullptr);
  return qc;
}

} // namespace gb::cli
