// The goldbridge command: convert between glTF/OBJ/FBX and the Half-Life model pipeline.
// Exit status: 0 success, 1 failure (bad input, failed conversion), 2 bad usage.

#include "cli/batch_command.h"
#include "cli/compile_command.h"
#include "cli/convert_command.h"
#include "cli/info.h"
#include "cli/input_kinds.h"
#include "cli/load_scene.h"
#include "cli/render_command.h"
#include "cli/version.h"
#include "core/child_process.h"
#include "core/engine_limits.h"
#include "core/error.h"
#include "core/files.h"
#include "core/temp_files.h"
#include "core/to_goldsrc/simplify.h"
#include "importers/assimp/assimp_guard.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <exception>

namespace {

int run_info(const std::string& input, bool json, const std::string& target) {
  auto description = gb::cli::describe_file(input, target);
  if (json) // names that are not UTF-8 are written with U+FFFD, not refused
    std::printf(
        "%s\n",
        description.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  else
    std::fputs(gb::cli::format_description(description).c_str(), stdout);
  return 0;
}

// "N goldsrc, M xash": a limit of each target, for the help texts.
template <typename Limit> std::string per_target(Limit limit) {
  return std::to_string(limit(gb::kGoldsrcLimits)) + " goldsrc, " +
         std::to_string(limit(gb::kXashLimits)) + " xash";
}

// --target: the engine whose limits the model is fitted to and checked against.
void add_target_option(CLI::App* app, std::string& target) {
  app->add_option("--target", target,
                  "Engine the model is for: goldsrc (Valve's studiomdl limits, default) or xash "
                  "(Xash3D FWGS: " +
                      std::to_string(gb::kXashLimits.vertices) + " vertices per submodel, " +
                      std::to_string(gb::kXashLimits.sequences) + " sequences and " +
                      std::to_string(gb::kXashLimits.textures) + " textures...)")
      ->check(CLI::IsMember({gb::kGoldsrcLimits.name, gb::kXashLimits.name}));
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
  add_target_option(app, request.target);
  app->add_option("--max-texture", request.max_texture,
                  "Largest texture side (512; at most " + per_target(gb::largest_square_texture) +
                      ")")
      ->check(CLI::Range(8, 8192));
  app->add_option("--max-bones", request.max_bones,
                  "Bone limit to fit (default: the target's, " +
                      per_target([](const gb::EngineLimits& l) { return l.bones; }) + ")")
      ->check(CLI::Range(1, 128));
  app->add_option("--max-triangles", request.max_triangles,
                  "Simplify the meshes (meshoptimizer) when the model has more triangles "
                  "(default: what the target always fits, " +
                      per_target(gb::default_max_triangles) + ")")
      ->check(CLI::Range(size_t(1), size_t(1) << 30));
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
                  "Largest file read, in bytes, for every kind (default by kind: " +
                      gb::input_size_limits_text() + ")")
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
  // Every file's kind is told from its first bytes before its size and the rest.
  gb::cli::install_input_kind_checks();
  uint64_t max_input_size = 0; // 0: the limit of each kind (core/input_limits.h)

  std::string info_input;
  bool info_json = false;
  CLI::App* info = app.add_subcommand("info", "Show what a model, SMD, QC or texture holds");
  info->add_option("file", info_input, "Input file (.qc .smd .bmp .mdl)")->required();
  info->add_flag("--json", info_json, "Print JSON instead of text");
  std::string info_target;
  info->add_option("--target", info_target,
                   "Also print the pre-flight for an engine: each of its limits the model "
                   "exceeds and what convert or compile would do (goldsrc or xash)")
      ->check(CLI::IsMember({gb::kGoldsrcLimits.name, gb::kXashLimits.name}));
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
  std::string compile_target = gb::kGoldsrcLimits.name;
  add_target_option(compile, compile_target);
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
  batch->add_flag("--previews", batch_request.previews,
                  "A picture beside each output (<stem>.preview.png) and OUT_DIR/index.html");
  add_input_size_option(batch, max_input_size);

  gb::cli::RenderRequest render_request;
  CLI::App* render = app.add_subcommand(
      "render", "Draw the .mdl a model is or would become as a PNG (software renderer)");
  render->add_option("model", render_request.input, "Input file (any kind convert reads)")
      ->required();
  render->add_option("output", render_request.output, "Output PNG (optional with --sheet)");
  render->add_option("--sheet", render_request.sheet,
                     "Also write a contact sheet: every sequence (first, middle, last frame), "
                     "skin family and bodygroup");
  render->add_option("--seq", render_request.sequence, "Sequence name or index (default 0)");
  render->add_option("--frame", render_request.frame, "Frame of the sequence (default 0)");
  render->add_option("--skin", render_request.skin, "Skin family (default 0)");
  render->add_option("--body", render_request.body, "Bodygroup value (default 0)");
  render->add_option("--size", render_request.size, "Picture size WxH (default 512x512)");
  render->add_option("--view", render_request.view, "front, side, top or three-quarter (default)");
  render->add_option("--yaw", render_request.yaw, "Camera yaw in degrees (0 = front, 90 = left)");
  render->add_option("--pitch", render_request.pitch, "Camera pitch in degrees (90 = top)");
  render->add_option("--background", render_request.background,
                     "R,G,B (default 64,64,64) or transparent");
  render->add_flag("--bind", render_request.bind, "Draw the bind pose instead of a sequence");
  render->add_flag("--unlit", render_request.unlit,
                   "Texel colours without lighting (to compare with other viewers)");
  render->add_flag("-q,--quiet", render_request.quiet, "Print nothing but errors");
  add_conversion_options(render, render_request.convert);
  render->add_option("--qc-fragment", render_request.convert.qc_fragment,
                     "QC commands for the converted model (default: <input>.qci beside it)");
  add_input_size_option(render, max_input_size);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  gb::set_max_input_size(max_input_size);
  try {
    if (*info) return run_info(info_input, info_json, info_target);
    if (*batch) return gb::cli::run_batch(batch_request);
    if (*render) {
      gb::cli::run_render(render_request);
      return 0;
    }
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
      gb::Target target = gb::Target::GoldSrc;
      gb::parse_target(compile_target, &target);
      compile_request.options.limits = gb::engine_limits(target);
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
