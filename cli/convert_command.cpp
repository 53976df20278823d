#include "cli/convert_command.h"

#include "cli/load_scene.h"
#include "core/error.h"
#include "core/linear_movement.h"
#include "exporters/gltf/gltf_writer.h"
#include "exporters/mdl/mdl_compiler.h"
#include "exporters/qc/qc_writer.h"

namespace gb::cli {

namespace fs = std::filesystem;

static void write_qc_output(Scene scene, const fs::path& qc, bool lossless) {
  // Compiled walks had their travel extracted; sources must travel again so that the
  // compiler's LX/LY/LZ extraction finds the same linear movement.
  restore_linear_movement(scene);
  QcWriteOptions options;
  options.smd.lossless = lossless;
  if (!qc.parent_path().empty()) fs::create_directories(qc.parent_path());
  write_qc_project(scene, qc, options);
}

void run_convert(const ConvertRequest& request) {
  const std::string out_ext = extension_of(request.output);
  if (out_ext != ".glb" && out_ext != ".gltf" && out_ext != ".qc" && out_ext != ".mdl")
    fail_in_file(request.output.string(),
                 "unsupported output type '" + out_ext + "' (use .glb, .gltf, .qc or .mdl)");
  Scene scene = load_scene(request.input);
  if (out_ext == ".glb" || out_ext == ".gltf") {
    GltfWriteOptions options;
    options.scale = request.scale;
    write_gltf(scene, request.output, options);
  } else if (out_ext == ".qc") {
    write_qc_output(std::move(scene), request.output, request.lossless);
  } else {
    CompileOptions options;
    options.source_name = request.input.string();
    write_model_files(serialize_model(compile_model(scene, options)), request.output);
  }
}

fs::path run_decompile(const fs::path& model, const fs::path& out_dir, bool lossless) {
  if (extension_of(model) != ".mdl") fail_in_file(model.string(), "decompile reads a GoldSrc .mdl");
  fs::path qc = out_dir / (model.stem().string() + ".qc");
  write_qc_output(load_scene(model), qc, lossless);
  return qc;
}

} // namespace gb::cli
