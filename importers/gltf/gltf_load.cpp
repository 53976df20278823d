// Parsing with tinygltf, and the required extensions we refuse.
#include "core/error.h"
#include "core/strings.h"
#include "importers/gltf/gltf_internal.h"

#include <algorithm>

namespace gb::gltf_in {
namespace {

// Extensions whose absence changes nothing we read (or that we implement).
bool servable(const std::string& name) {
  static const char* const kServed[] = {"KHR_mesh_quantization", "KHR_texture_transform",
                                        "KHR_materials_unlit", "KHR_materials_variants"};
  for (const char* served : kServed)
    if (name == served) return true;
  // Other material extensions only change shading Half-Life cannot show anyway.
  return name.rfind("KHR_materials_", 0) == 0;
}

void check_required(const Context& ctx) {
  for (const std::string& name : ctx.model.extensionsRequired)
    if (!servable(name))
      ctx.fail("required extension " + name +
               " is not supported (goldbridge cannot decode it; re-export without it)");
}

struct ImageFailures {
  std::vector<std::string> messages;
};

// Decoding through tinygltf's stb loader, but a picture stb cannot read (WebP, KTX2) only
// costs that texture instead of the whole file: load_document reports it.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
                int width, int height, const unsigned char* bytes, int size, void* user) {
  std::string error;
  if (tinygltf::LoadImageData(image, index, &error, warn, width, height, bytes, size, nullptr))
    return true;
  auto* failures = static_cast<ImageFailures*>(user);
  failures->messages.push_back("image " + std::to_string(index) + " (" + image->name +
                               ") could not be decoded: " + error);
  image->image.clear();
  image->width = image->height = 0;
  (void)err;
  return true;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

} // namespace

void Context::fail(const std::string& what) const {
  fail_in_file(file, what);
}

void load_document(const std::filesystem::path& path, Context& ctx) {
  tinygltf::TinyGLTF loader;
  ImageFailures failures;
  loader.SetImageLoader(&load_image, &failures);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  std::string error, warning;
  const bool binary = to_lower_ascii(path.extension().string()) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&ctx.model, &error, &warning, path.string())
                         : loader.LoadASCIIFromFile(&ctx.model, &error, &warning, path.string());
  // A required extension explains a failure better than its consequence (missing buffers).
  check_required(ctx);
  if (!ok || !error.empty())
    ctx.fail(error.empty() ? "tinygltf could not read the file" : trimmed(error));
  if (!warning.empty()) ctx.warn(trimmed(warning));
  for (const std::string& message : failures.messages) ctx.warn(message);
}

} // namespace gb::gltf_in
