// Parsing with tinygltf, and the required extensions we refuse.
#include "core/error.h"
#include "core/files.h"
#include "core/outside_files.h"
#include "core/strings.h"
#include "importers/gltf/gltf_internal.h"
#include "importers/image/picture_header.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <span>
#include <string_view>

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

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

struct ImageFailures {
  const tinygltf::Model* model = nullptr; // as far as tinygltf has filled it
  std::vector<std::string> messages;
  EncodedImages encoded; // decoded after parsing, only when used (gltf_images.cpp)
};

// tinygltf hands an image's buffer view to the decoder without checking that the view lies
// inside its buffer (a view past the end made stb read unmapped memory). Empty when it does.
std::string view_outside_buffer(const tinygltf::Model& model, int view) {
  if (view < 0) return {}; // data: URI or external file: tinygltf decoded it into a buffer
  if (size_t(view) >= model.bufferViews.size())
    return "buffer view " + std::to_string(view) + " does not exist";
  const tinygltf::BufferView& v = model.bufferViews[size_t(view)];
  if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
    return "buffer view " + std::to_string(view) + " names missing buffer " +
           std::to_string(v.buffer);
  const size_t size = model.buffers[size_t(v.buffer)].data.size();
  if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
    return "buffer view " + std::to_string(view) + " runs past the end of buffer " +
           std::to_string(v.buffer) + " (" + std::to_string(size) + " bytes)";
  return {};
}

// A PNG or JPEG whose header gives an absurd size, or an image view outside its buffer, is
// damaged: the file is refused. Nothing is decoded here: the bytes are kept for
// decode_used_images, which decodes only what the model draws, within the pixel budget.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                const unsigned char* bytes, int size, void* user) {
  auto* failures = static_cast<ImageFailures*>(user);
  const std::string label = "image " + std::to_string(index) + " (" + image->name + ")";
  const std::string outside = view_outside_buffer(*failures->model, image->bufferView);
  const std::span<const uint8_t> data(bytes, size_t(std::max(size, 0)));
  const std::string damage = outside.empty() ? picture_size_problem(data) : outside;
  if (!damage.empty()) {
    if (err) *err += label + ": " + damage + "\n";
    return false;
  }
  failures->encoded[index].assign(data.begin(), data.end());
  return true;
}

// In-memory documents see no file system: every external URI is "not found".
bool no_file_exists(const std::string&, void*) {
  return false;
}
std::string no_expansion(const std::string& path, void*) {
  return path;
}
bool no_file_read(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "external file '" + path + "' is not available (in-memory document)\n";
  return false;
}
bool no_file_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed\n";
  return false;
}

// Files on disk, read through core/files (regular files only, the size limit) and kept to the
// input's folder tree unless the user allows more (core/outside_files.h).
struct DiskAccess {
  std::filesystem::path folder;
  bool allow_outside = false;
  std::vector<std::string> refused; // references outside the folder, as the document names them
};

// The reference as the document wrote it: tinygltf joins it to the folder (or to ".").
std::string reference_of(const std::string& path, const DiskAccess& access) {
  for (const std::string& base : {access.folder.string(), std::string(".")}) {
    const std::string prefix = base + "/";
    if (!base.empty() && path.rfind(prefix, 0) == 0) return path.substr(prefix.size());
  }
  return path;
}

// Existence only (stat): the previous callback opened the file, which blocks on a FIFO.
bool disk_file_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}
// No shell-like expansion of a URI taken from a downloaded file.
std::string disk_no_expansion(const std::string& path, void*) {
  return path;
}
bool disk_file_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                    void* user) {
  auto* access = static_cast<DiskAccess*>(user);
  if (!access->allow_outside && !lies_inside(path, access->folder)) {
    const std::string reference = reference_of(path, *access);
    access->refused.push_back(reference);
    if (err) *err += outside_reference_text(reference);
    return false;
  }
  try {
    const std::string bytes = read_file(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const Error& e) {
    if (err) *err += e.detail();
    return false;
  }
}

void report_load(const Context& ctx, bool ok, std::string error) {
  // A required extension explains a failure better than its consequence (missing buffers).
  check_required(ctx);
  // tinygltf's messages about the GLB binary chunk name no object; the chunk is buffer 0.
  if (error.find("binary size") != std::string::npos ||
      error.find("BIN Chunk") != std::string::npos)
    error = "buffer 0 (the BIN chunk): " + error;
  if (!ok || !error.empty())
    ctx.fail(error.empty() ? "tinygltf could not read the file" : trimmed(error));
}

void finish_load(Context& ctx, const std::string& warning, ImageFailures& failures) {
  if (!warning.empty()) ctx.warn(trimmed(warning));
  for (const std::string& message : failures.messages) ctx.warn(message);
  decode_used_images(ctx, failures.encoded);
}

} // namespace

void Context::fail(const std::string& what) const {
  fail_in_file(file, what);
}

void load_document(const std::filesystem::path& path, Context& ctx, bool allow_outside_files) {
  // The file itself through core/files, so that a FIFO, a folder or a huge file is refused
  // naming it before tinygltf sees anything.
  const std::string bytes = read_file(path);
  if (bytes.size() > UINT32_MAX) ctx.fail("larger than 4 GiB");
  DiskAccess access;
  access.folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  access.allow_outside = allow_outside_files;
  check_json_depth(std::string_view(bytes), ctx);
  tinygltf::TinyGLTF loader;
  ImageFailures failures{&ctx.model, {}, {}};
  loader.SetImageLoader(&load_image, &failures);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  // Set through the library, not left to the header's inline default: in the clang
  // (sanitizer) build that default was read as garbage by Debian's gcc-built libtinygltf,
  // which then jumped onto the stack.
  loader.SetFsCallbacks(
      {&disk_file_exists, &disk_no_expansion, &disk_file_read, &no_file_write, &access});
  std::string error, warning;
  const bool binary = to_lower_ascii(path.extension().string()) == ".glb";
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto length = static_cast<unsigned int>(bytes.size());
  const std::string base_dir = path.parent_path().string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&ctx.model, &error, &warning, data, length, base_dir)
             : loader.LoadASCIIFromString(&ctx.model, &error, &warning, bytes.data(), length,
                                          base_dir);
  // tinygltf reports a buffer it could not read as an error and an image as a warning. A
  // buffer outside the folder cannot fall back to anything: the file is refused, naming it;
  // an image becomes the material's base colour (said by the materials).
  for (const std::string& reference : access.refused) {
    const std::string text = outside_reference_text(reference);
    if (error.find(text) != std::string::npos) ctx.fail("buffer uri " + text);
    ctx.warn("image uri " + text);
  }
  report_load(ctx, ok, error);
  finish_load(ctx, warning, failures);
}

static void load_document_from_memory(std::span<const uint8_t> bytes, Context& ctx) {
  if (bytes.size() > UINT32_MAX) ctx.fail("larger than 4 GiB");
  check_json_depth(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   ctx);
  tinygltf::TinyGLTF loader;
  ImageFailures failures{&ctx.model, {}, {}};
  loader.SetImageLoader(&load_image, &failures);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  loader.SetFsCallbacks({&no_file_exists, &no_expansion, &no_file_read, &no_file_write, nullptr});
  std::string error, warning;
  const auto length = static_cast<unsigned int>(bytes.size());
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&ctx.model, &error, &warning, bytes.data(), length)
             : loader.LoadASCIIFromString(&ctx.model, &error, &warning,
                                          reinterpret_cast<const char*>(bytes.data()), length, "");
  report_load(ctx, ok, error);
  finish_load(ctx, warning, failures);
}

} // namespace gb::gltf_in

namespace gb {

Scene parse_gltf(std::span<const uint8_t> bytes, const std::string& name,
                 std::vector<std::string>* warnings, const GltfReadOptions& options) {
  gltf_in::Context ctx;
  ctx.file = name;
  ctx.max_pixels = options.max_pixels;
  gltf_in::load_document_from_memory(bytes, ctx);
  return gltf_in::scene_of_document(ctx, warnings, options);
}

} // namespace gb
