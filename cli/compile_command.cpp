#include "cli/compile_command.h"

#include "core/files.h"
#include "core/strings.h"
#include "importers/qc/qc_reader.h"

#include <cstdio>

namespace gb::cli {

namespace fs = std::filesystem;

// studiomdl writes to $modelname relative to its working directory, which often points into
// another tree (../../compiled_models/...). We keep only its file name and write it into the
// current directory unless -o says otherwise, so a compile never writes outside where asked.
static fs::path default_output(const Scene& scene, const fs::path& qc) {
  std::string name = normalize_separators(scene.game.model_name);
  fs::path file = name.empty() ? qc.stem() : fs::path(name).filename();
  file.replace_extension(".mdl");
  return file;
}

fs::path run_compile(const CompileRequest& request) {
  FilesReadLog read(request.qc.string()); // the QC, its includes, SMDs and BMPs: never written over
  QcReadOptions qc_options;
  qc_options.max_triangles_per_mesh = size_t(request.options.limits.triangles); // as read
  Scene scene = read_qc(request.qc, qc_options);
  CompileOptions options = request.options;
  options.source_name = request.qc.string();
  std::vector<std::string> messages;
  compiled::Model model = compile_model(scene, options, &messages);
  MdlFiles files = serialize_model(model, request.qc.string());
  fs::path output = request.output ? *request.output : default_output(scene, request.qc);
  for (const fs::path& written : model_file_paths(files, output))
    refuse_output_over_input(written, read.files(), request.qc.string());
  write_model_files(files, output);
  if (!request.quiet) {
    for (const std::string& warning : scene.warnings)
      std::fprintf(stderr, "warning: %s\n", escape_control_characters(warning).c_str());
    for (const std::string& message : messages)
      std::printf("%s\n", escape_control_characters(message).c_str());
    std::printf("wrote %s (%zu bytes)\n", output.string().c_str(), files.main.size());
  }
  return output;
}

} // namespace gb::cli
