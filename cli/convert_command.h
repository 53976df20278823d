// `goldbridge convert IN OUT` and `goldbridge decompile MODEL.mdl OUTDIR`.
#pragma once

#include "importers/image/picture_header.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb::cli {

struct ConvertRequest {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string to;        // "mdl", "qc", "glb", "gltf"; empty = by the extension of `output`
  double scale = 0.0254; // metres per Half-Life unit, both ways
  bool lossless = false; // SMD floats that read back bit-exact
  // glTF / FBX / OBJ -> Half-Life (see core/to_goldsrc/prepare.h)
  float fps = 30.0f;
  std::string up = "y"; // glTF files' up axis: y (glTF's rule) or z (Blender, "+Y Up" unticked)
  std::string rebind = "helpers"; // max-weight | min-error | helpers
  float helper_step = 0.25f;
  std::string target = "goldsrc"; // --target: goldsrc | xash (core/engine_limits.h)
  int max_texture = 512;
  int max_bones = 0;           // 0: the target's (127 for goldsrc, 128 for xash)
  size_t max_triangles = 0;    // --max-triangles: simplify above it; 0: what the target always fits
  std::string motion = "auto"; // root travel: auto | keep | none (root_motion.h)
  std::string fit_animation = "split"; // a clip over the 16-bit offsets: split | resample
  int max_megapixels = int(kDefaultMaxModelPixels >>
                           20); // --max-pixels: all source textures of one model, in 2^20 pixels
  // QC commands applied to the converted model ($sequence options, events, attachments...);
  // empty = <input stem>.qci beside the input when it exists.
  std::filesystem::path qc_fragment;
  // glTF/OBJ/FBX images, buffers, .mtl files outside the input's folder tree are read too.
  bool allow_outside_files = false;
  std::vector<std::string>* messages = nullptr; // what was changed; nullptr = printed
};

// The output kind is `to`, else the extension of `output`: .glb / .gltf (glTF 2.0), .qc (a QC
// project: QC + SMDs + BMPs beside it), .mdl (compiled model). With `to` set and an output
// without that extension, `output` is a folder and the file is <input stem>.<kind> in it.
// Returns the main file written. Throws gb::Error, also when an output would be a file the
// conversion read (the input, a companion, a texture, the QC fragment).
std::filesystem::path run_convert(const ConvertRequest& request);

// Throws gb::Error naming `request.input` when the options ask for what the target cannot
// hold (`--max-texture 1024` for goldsrc, an unknown target): checked before any file is read.
void check_target_options(const ConvertRequest& request);

// MODEL.mdl -> OUTDIR/<model>.qc with its reference and animation SMDs and 8-bit BMPs, laid out
// so that `goldbridge compile OUTDIR/<model>.qc` gives back an equivalent model. Returns the QC.
std::filesystem::path run_decompile(const std::filesystem::path& model,
                                    const std::filesystem::path& out_dir, bool lossless);

} // namespace gb::cli
