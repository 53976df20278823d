// `goldbridge render MODEL OUT.png`: a picture of the .mdl the input is or would become, from
// the software renderer (exporters/render); `--sheet` draws every sequence, skin and body.
#pragma once

#include "cli/convert_command.h"
#include "exporters/render/render.h"

#include <filesystem>
#include <optional>
#include <string>

namespace gb::cli {

struct RenderRequest {
  std::filesystem::path input;
  std::filesystem::path output; // empty = none (with --sheet)
  std::filesystem::path sheet;  // empty = no sheet
  std::string sequence;         // name or index; empty = the first
  int frame = 0;
  int skin = 0;
  int body = 0;
  std::string size = "512x512";
  std::string view; // empty = three-quarter
  std::optional<float> yaw, pitch;
  std::string background = "64,64,64"; // R,G,B or "transparent"
  bool bind = false;
  bool unlit = false;
  bool quiet = false;
  ConvertRequest convert; // how a non-.mdl input is converted (input set from `input`)
};

// The compiled model `input` is (.mdl, with its companions) or becomes: any other kind is
// converted exactly as `convert IN OUT.mdl` converts it, into a private temporary folder
// that is removed afterwards, and read back. Conversion messages go to `messages`.
compiled::Model model_for_picture(const ConvertRequest& convert,
                                  std::vector<std::string>* messages);

// Writes the picture and/or the sheet; throws gb::Error for bad input or bad options (the
// message names the option and what it accepts).
void run_render(const RenderRequest& request);

} // namespace gb::cli
