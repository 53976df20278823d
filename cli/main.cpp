// The goldbridge command: convert between glTF/OBJ/FBX and the Half-Life model pipeline.
// Exit status: 0 success, 1 failure (bad input, failed conversion), 2 bad usage.

#include "cli/batch_command.h"
#include "cli/compile_command.h"
#include "cli/convert_command.h"
#include "cli/info.h"
#include "cli/load_scene.h"
#include "cli/version.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/files.h"
#include "core/temp_files.h"
#include "importers/assimp/assimp_guard.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <exception>

namespace {

int run_info(const std::string& input, bool json) {
  auto description = gb::cli::describe_file(input);
  if (json) // names that are not UTF-8 are written with U+FFFD, not refused
    std::printf(
        "%s\n",
        description.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  else
    std::fputs(gb::cli::format_description(description).c_str(), stdout);
  return 0;
}

// The options `convert` and `batch` share: how a model is converted.
void add_conversion_options(CLI::App* app, gb::cli::ConvertRequest& request) {
  app->add_option("--scale", request.scale,
                  "Metres per Half-Life unit, both ways (default 0.0254: one inch)")
      ->check(CLI::PositiveNumber);
  app->add_flag("--lossless", request.lossless, "SMD numbers that read back bit-exact (QC output)");
  app->add_option("--fps", request.fps, "Rate glTF/FBX animations are sampled at (30)")
      ->check(CLI::Range(1.0f, 1000.0f));
  app->add_option("--up", request.up,
                  "Up axis of glTF files: y (glTF's rule, default) or z (Blender export with "
                  "\"+Y Up\" unticked)")
      ->check(CLI::IsMember({"y", "z"}));
  app->add_option("--rebind", request.rebind,
                  "One bone per vertex: max-weight, min-error or helpers (default)")
      ->check(CLI::IsMember({"max-weight", "min-error", "helpers"}));
  app->add_option("--helper-step", request.helper_step,
                  "Weight ratio step that groups vertices for helper bones (0.25)")
      ->check(CLI::Range(0.01f, 1.0f));
  app->add_option("--max-texture", request.max_texture, "Largest texture side (512)")
      ->check(CLI::Range(8, 4096));
  app->add_option("--max-bones", request.max_bones, "Bone limit to fit (127)")
      ->check(CLI::Range(1, 127));
  app->add_option("--motion", request.motion,
                  "Root travel of a looping clip: auto (extract as LX LY), keep, none (remove)")
      ->check(CLI::IsMember({"auto", "keep", "none"}));
  app->add_option("--fit-animation", request.fit_animation,
                  "A clip over the format's 16-bit animation offsets: split (default) or resample")
      ->check(CLI::IsMember({"split", "resample"}));
  app->add_flag("--allow-outside-files", request.allow_outside_files,
                "Read glTF/OBJ/FBX images, buffers and .mtl files outside the input's folder");
  app->add_option("--max-pixels", request.max_megapixels,
                  "Megapixels (2^20) all source textures of one model may hold, checked before "
                  "decoding (64: one 8192 x 8192)")
      ->check(CLI::Range(1, 4096));
}

// Every command that reads files: the size above which a file is refused unread.
void add_input_size_option(CLI::App* app, uint64_t& bytes) {
  app->add_option("--max-input-size", bytes,
                  "Largest file read, in bytes (default 1073741824: 1 GiB)")
      ->check(CLI::PositiveNumber);
}

} // namespace

int main(int argc, char** argv) {
  // Every Assimp import runs first in this program started again on a hidden command.
  if (argc >= 2 && argv[1] == gb::kAssimpCheckCommand) gb::run_assimp_check(argc - 2, argv + 2);
  gb::set_assimp_guard_program(gb::own_executable());
  CLI::App app{"goldbridge: bridge glTF/OBJ/FBX and the Half-Life (GoldSrc) model pipeline"};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version",
      [] {
        std::string text = gb::cli::version_text();
        text.pop_back(); // CLI11 ends the line
        return text;
      },
      "Print the version and those of the libraries it was built with, and exit");
  // A signal that ends the command removes its temporary files (core/temp_files.h).
  gb::install_temp_file_cleanup();
  uint64_t max_input_size = gb::kDefaultMaxInputSize;

  std::string info_input;
  bool info_json = false;
  CLI::App* info = app.add_subcommand("info", "Show what a model, SMD, QC or texture holds");
  info->add_option("file", info_input, "Input file (.qc .smd .bmp .mdl)")->required();
  info->add_flag("--json", info_json, "Print JSON instead of text");
  add_input_size_option(info, max_input_size);

  gb::cli::CompileRequest compile_request;
  std::string compile_output;
  std::vector<std::string> replacements;
  CLI::App* compile = app.add_subcommand("compile", "Compile a QC into a GoldSrc .mdl (studiomdl)");
  compile->add_option("qc", compile_request.qc, "QC script")->required();
  compile->add_option("-o,--output", compile_output,
                      "Output .mdl (default: the file name of $modelname, in the current folder)");
  compile
      ->add_option("-a,--normal-angle", compile_request.options.normal_merge_degrees,
                   "Normal merge angle in degrees (studiomdl -a)")
      ->check(CLI::Range(0.0f, 180.0f));
  compile->set_help_flag("--help", "Print this help message and exit"); // -h is studiomdl's
  compile->add_flag("-h,--print-hitboxes", compile_request.options.print_hitboxes,
                    "Print the generated hitboxes as $hbox lines (studiomdl -h)");
  compile->add_flag("-i,--ignore-parent-errors", compile_request.options.ignore_parent_errors,
                    "Go on after 'illegal parent bone replacement' (studiomdl -i)");
  compile->add_option("-t,--texture", replacements,
                      "Replace textures: NEW (all) or NEW=OLD (studiomdl -t)");
  compile->add_flag("-q,--quiet", compile_request.quiet, "Print nothing but errors");
  add_input_size_option(compile, max_input_size);

  gb::cli::ConvertRequest convert_request;
  CLI::App* convert = app.add_subcommand(
      "convert", "Convert a model: .glb/.gltf/.fbx/.obj/.mdl/.qc/.smd -> .mdl/.qc/.glb/.gltf");
  convert->add_option("input", convert_request.input, "Input file")->required();
  convert->add_option("output", convert_request.output, "Output file (or folder with --to)")
      ->required();
  convert->add_option("--to", convert_request.to, "Output kind, when OUT is a folder")
      ->check(CLI::IsMember({"mdl", "qc", "glb", "gltf"}));
  add_conversion_options(convert, convert_request);
  convert->add_option("--qc-fragment", convert_request.qc_fragment,
                      "QC commands for the converted model (default: <input>.qci beside it)");
  add_input_size_option(convert, max_input_size);

  std::string decompile_input, decompile_dir;
  bool decompile_lossless = false;
  CLI::App* decompile =
      app.add_subcommand("decompile", "Decompile a .mdl into QC + SMD + BMP sources");
  decompile->add_option("model", decompile_input, "GoldSrc .mdl (companions found beside it)")
      ->required();
  decompile->add_option("outdir", decompile_dir, "Folder for the sources")->required();
  decompile->add_flag("--lossless", decompile_lossless, "SMD numbers that read back bit-exact");
  add_input_size_option(decompile, max_input_size);

  gb::cli::BatchRequest batch_request;
  CLI::App* batch = app.add_subcommand(
      "batch", "Convert every model of a folder tree into OUT_DIR (mirrored), in parallel");
  batch->add_option("in_dir", batch_request.in_dir, "Input folder (walked recursively)")
      ->required();
  batch->add_option("out_dir", batch_request.out_dir, "Output folder (same tree)")->required();
  batch->add_option("--to", batch_request.to, "Output kind")
      ->required()
      ->check(CLI::IsMember({"mdl", "glb", "gltf", "qc"}));
  add_conversion_options(batch, batch_request.convert);
  batch->add_option("-j,--jobs", batch_request.jobs, "Files converted at once (default: cores)")
      ->check(CLI::Range(1u, 1024u));
  batch->add_flag("-q,--quiet", batch_request.quiet, "No progress or summary; failures only");
  batch->add_flag("--force", batch_request.force, "Redo outputs that are up to date");
  batch->add_option("--report", batch_request.report, "Write a JSON report of every file");
  add_input_size_option(batch, max_input_size);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  gb::set_max_input_size(max_input_size);
  try {
    if (*info) return run_info(info_input, info_json);
    if (*batch) return gb::cli::run_batch(batch_request);
    if (*convert) {
      gb::cli::run_convert(convert_request);
      return 0;
    }
    if (*decompile) {
      auto qc = gb::cli::run_decompile(decompile_input, decompile_dir, decompile_lossless);
      std::printf("wrote %s\n", qc.string().c_str());
      return 0;
    }
    if (*compile) {
      if (!compile_output.empty()) compile_request.output = compile_output;
      for (const std::string& r : replacements) {
        size_t eq = r.find('=');
        if (eq == std::string::npos)
          compile_request.options.texture_replacements.emplace_back(r, "");
        else
          compile_request.options.texture_replacements.emplace_back(r.substr(0, eq),
                                                                    r.substr(eq + 1));
      }
      gb::cli::run_compile(compile_request);
      return 0;
    }
  } catch (const gb::Error& e) {
    std::fprintf(stderr, "goldbridge: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "goldbridge: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
