#include "cli/batch_preview.h"

#include "cli/load_scene.h"
#include "cli/render_command.h"
#include "core/error.h"
#include "core/files.h"
#include "formats/mdl/triangle_commands.h"

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

void count(BatchItem& item, const compiled::Model& model) {
  item.bones = model.bones.size();
  item.sequences = model.sequences.size();
  item.textures = model.textures.size();
  item.triangles = 0;
  for (const compiled::BodyPart& part : model.body_parts)
    for (const compiled::SubModel& sub : part.models)
      for (const compiled::Mesh& mesh : sub.meshes) item.triangles += mdl::triangle_count(mesh);
}

} // namespace

void add_preview(BatchItem& item, const BatchRunOptions& options, const fs::path& output,
                 const std::vector<std::string>& messages) {
  for (const std::string& line : messages)
    if (line.rfind("warning: ", 0) == 0) item.warnings.push_back(line.substr(9));
  try {
    // An .mdl output is the model itself; any other kind is drawn as the .mdl the input
    // becomes, converted again with the same options.
    ConvertRequest convert = options.convert;
    convert.input = extension_of(output) == ".mdl" ? output : options.in_dir / item.input;
    std::vector<std::string> ignored;
    const compiled::Model model = model_for_picture(convert, &ignored);
    count(item, model);
    const render::PoseChoice pose; // the first sequence, frame 0
    const render::Camera camera = render::frame_camera(
        model, pose, render::named_view("three-quarter"), kPreviewSize, kPreviewSize);
    const std::vector<uint8_t> png =
        render::encode_png(render::render_model(model, pose, camera, render::Style{}));
    const fs::path picture = output.parent_path() / (output.stem().string() + ".preview.png");
    write_file_atomic(picture,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    const fs::path relative = fs::path(item.output).parent_path() / picture.filename();
    item.preview = relative.generic_string();
  } catch (const std::exception& e) {
    item.warnings.push_back(std::string("no preview: ") + e.what());
  }
}

} // namespace gb::cli
