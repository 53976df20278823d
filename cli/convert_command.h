// `goldbridge convert IN OUT` and `goldbridge decompile MODEL.mdl OUTDIR`.
#pragma once

#include <filesystem>

namespace gb::cli {

struct ConvertRequest {
  std::filesystem::path input;
  std::filesystem::path output;
  double scale = 0.0254; // metres per Half-Life unit, for glTF output
  bool lossless = false; // SMD floats that read back bit-exact
};

// The output kind follows the extension of `output`: .glb / .gltf (glTF 2.0), .qc (a QC
// project: QC + SMDs + BMPs beside it), .mdl (compiled model). Throws gb::Error.
void run_convert(const ConvertRequest& request);

// MODEL.mdl -> OUTDIR/<model>.qc with its reference and animation SMDs and 8-bit BMPs, laid out
// so that `goldbridge compile OUTDIR/<model>.qc` gives back an equivalent model. Returns the QC.
std::filesystem::path run_decompile(const std::filesystem::path& model,
                                    const std::filesystem::path& out_dir, bool lossless);

} // namespace gb::cli
