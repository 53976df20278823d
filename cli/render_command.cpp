#include "cli/render_command.h"

#include "cli/load_scene.h"
#include "core/error.h"
#include "core/file_source.h"
#include "core/files.h"
#include "core/strings.h"
#include "exporters/render/sheet.h"
#include "importers/mdl/mdl_reader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <unistd.h>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

// A folder only this process uses, removed with everything in it when the scope ends.
class PrivateFolder {
public:
  PrivateFolder() {
    std::string pattern = (fs::temp_directory_path() / "goldbridge-render-XXXXXX").string();
    if (!mkdtemp(pattern.data())) fail_in_file(pattern, "cannot make a temporary folder");
    path_ = pattern;
  }
  ~PrivateFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

bool all_digits(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

[[noreturn]] void bad_option(const std::string& option, const std::string& value,
                             const std::string& accepted) {
  fail_in_file(option, "'" + escape_control_characters(value) + "': " + accepted);
}

int sequence_index(const compiled::Model& model, const std::string& choice,
                   const std::string& source) {
  if (choice.empty()) return 0;
  if (all_digits(choice)) return choice.size() > 6 ? -1 : std::atoi(choice.c_str());
  for (size_t i = 0; i < model.sequences.size(); ++i)
    if (model.sequences[i].name == choice) return int(i);
  for (size_t i = 0; i < model.sequences.size(); ++i)
    if (to_lower_ascii(model.sequences[i].name) == to_lower_ascii(choice)) return int(i);
  fail_in_file(source, "no sequence named '" + escape_control_characters(choice) + "' (" +
                           std::to_string(model.sequences.size()) + " sequences)");
}

void parse_size(const std::string& text, int* width, int* height) {
  const size_t x = text.find('x');
  const std::string w = text.substr(0, x), h = x == std::string::npos ? "" : text.substr(x + 1);
  if (!all_digits(w) || !all_digits(h) || w.size() > 5 || h.size() > 5)
    bad_option("--size", text, "expected WIDTHxHEIGHT, e.g. 512x512");
  *width = std::atoi(w.c_str()), *height = std::atoi(h.c_str());
  // 4096 x 4096 is 64 MiB of colour and 64 MiB of depth: the bound on what a picture costs.
  if (*width < 1 || *height < 1 || *width > 4096 || *height > 4096)
    bad_option("--size", text, "each side must be 1..4096 pixels");
}

std::array<uint8_t, 4> parse_background(const std::string& text) {
  if (text == "transparent") return {0, 0, 0, 0};
  std::array<uint8_t, 4> rgba{0, 0, 0, 255};
  size_t at = 0;
  for (int c = 0; c < 3; ++c) {
    const size_t comma = c < 2 ? text.find(',', at) : text.size();
    const std::string part = comma == std::string::npos ? "" : text.substr(at, comma - at);
    if (!all_digits(part) || part.size() > 3 || std::atoi(part.c_str()) > 255)
      bad_option("--background", text, "expected R,G,B (0..255 each) or transparent");
    rgba[size_t(c)] = uint8_t(std::atoi(part.c_str()));
    at = comma + 1;
  }
  return rgba;
}

std::string degrees_text(float degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(degrees));
  return text;
}

render::View chosen_view(const RenderRequest& request) {
  render::View view = render::named_view("three-quarter");
  if (!request.view.empty()) {
    try {
      view = render::named_view(request.view);
    } catch (const Error&) {
      bad_option("--view", request.view, "expected front, side, top or three-quarter");
    }
  }
  if (request.yaw) view.yaw_degrees = *request.yaw;
  if (request.pitch) view.pitch_degrees = *request.pitch;
  if (!std::isfinite(view.yaw_degrees))
    bad_option("--yaw", degrees_text(view.yaw_degrees), "must be a finite number of degrees");
  if (!std::isfinite(view.pitch_degrees) || std::abs(view.pitch_degrees) > 90.0f)
    bad_option("--pitch", degrees_text(view.pitch_degrees), "must be -90..90 degrees");
  return view;
}

// Pictures are PNGs: requiring the extension keeps a slip of the arguments from replacing a
// model, a QC or an SMD; the input and the files the reader logged are refused as well.
void check_output(const fs::path& path, const FilesReadLog& read, const std::string& input) {
  if (extension_of(path) != ".png")
    fail_in_file(path.string(), "a picture is written as .png (give OUT.png)");
  refuse_output_over_input(path, {fs::path(input)}, input);
  refuse_output_over_input(path, read.files(), input);
}

void write_png(const fs::path& path, const render::RgbaImage& image, const FilesReadLog& read,
               const std::string& input) {
  check_output(path, read, input);
  const std::vector<uint8_t> png = render::encode_png(image);
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

} // namespace

compiled::Model model_for_picture(const ConvertRequest& convert,
                                  std::vector<std::string>* messages) {
  if (extension_of(convert.input) == ".mdl") {
    DiskFileSource disk;
    return read_mdl(convert.input, disk, messages);
  }
  PrivateFolder folder;
  ConvertRequest request = convert;
  request.output = folder.path() / "model.mdl";
  request.to.clear();
  request.messages = messages;
  run_convert(request);
  DiskFileSource disk;
  compiled::Model model = read_mdl(request.output, disk, nullptr);
  return model;
}

static void draw_pictures(const RenderRequest& request, const compiled::Model& model,
                          const render::PoseChoice& pose, const render::View& view,
                          const render::Style& style, int width, int height,
                          const FilesReadLog& read);

void run_render(const RenderRequest& request) {
  if (request.output.empty() && request.sheet.empty())
    fail_in_file(request.input.string(), "nothing to write: give OUT.png or --sheet SHEET.png");
  int width = 0, height = 0;
  parse_size(request.size, &width, &height);
  const std::array<uint8_t, 4> background = parse_background(request.background);
  const render::View view = chosen_view(request);
  if (request.frame < 0) bad_option("--frame", std::to_string(request.frame), "must be >= 0");
  const std::string source = request.input.string();
  // The input and what it names, read by the conversion under this log too (a glTF's PNG, an
  // SMD's texture): write_png checks each output against it before writing.
  FilesReadLog read(source);
  for (const fs::path& output : {request.output, request.sheet})
    if (!output.empty()) check_output(output, read, source); // the extension and the input
  ConvertRequest convert = request.convert;
  convert.input = request.input;
  std::vector<std::string> messages;
  const compiled::Model model = model_for_picture(convert, &messages);
  if (!request.quiet)
    for (const std::string& line : messages)
      std::fprintf(stderr, "%s\n", escape_control_characters(line).c_str());
  render::PoseChoice pose;
  pose.sequence = sequence_index(model, request.sequence, source);
  pose.frame = request.frame, pose.skin = request.skin, pose.body = request.body;
  pose.bind = request.bind;
  render::check_pose(model, pose, source);
  if (model.body_parts.empty() && !request.quiet) // a texture-only model: an empty picture
    std::fprintf(stderr, "warning: %s: the model has no body parts to draw\n",
                 escape_control_characters(source).c_str());
  render::Style style;
  style.background = background;
  style.lit = !request.unlit;
  try {
    draw_pictures(request, model, pose, view, style, width, height, read);
  } catch (const Error& e) { // the renderer's refusals name "picture": say the model
    if (e.where().file != "picture") throw;
    fail_in_file(source, e.detail());
  }
}

static void draw_pictures(const RenderRequest& request, const compiled::Model& model,
                          const render::PoseChoice& pose, const render::View& view,
                          const render::Style& style, int width, int height,
                          const FilesReadLog& read) {
  const std::string source = request.input.string();
  if (!request.output.empty()) {
    const render::Camera camera = render::frame_camera(model, pose, view, width, height);
    write_png(request.output, render::render_model(model, pose, camera, style), read, source);
    if (!request.quiet) std::printf("wrote %s\n", request.output.string().c_str());
  }
  if (!request.sheet.empty()) {
    write_png(request.sheet, render::render_sheet(model, view, style), read, source);
    if (!request.quiet) std::printf("wrote %s\n", request.sheet.string().c_str());
  }
}

} // namespace gb::cli
