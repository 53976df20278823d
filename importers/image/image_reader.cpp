#include "importers/image/image_reader.h"

#include "core/error.h"
#include "core/files.h"
#include "importers/image/oiio_decoder.h"
#include "importers/image/picture_header.h"

#include <dlfcn.h>

namespace gb {
namespace {

// Where the OpenImageIO module lies: GOLDBRIDGE_IMAGE_MODULE_RELATIVE (lib/goldbridge/<file>)
// from the folder above the running program's. The build tree puts programs in bin/ and the
// module in lib/goldbridge/ as `cmake --install` does, so one rule serves the build, an
// installed tree moved anywhere and the Debian package, and no build path is baked in.
std::filesystem::path image_module_path() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return GOLDBRIDGE_IMAGE_MODULE_RELATIVE; // no /proc: the dynamic loader's search
  return program.parent_path().parent_path() / GOLDBRIDGE_IMAGE_MODULE_RELATIVE;
}

// The OpenImageIO module, loaded once per process on first use (thread-safe static init) and
// kept: a cache of a read-only library, not state that changes any result.
const image_oiio::Decoder* decoder(const std::string& file) {
  struct Loaded {
    const image_oiio::Decoder* decoder = nullptr;
    std::string path;
    std::string error;
  };
  static const Loaded loaded = [] {
    Loaded l;
    l.path = image_module_path().string();
    void* module = dlopen(l.path.c_str(), RTLD_NOW | RTLD_LOCAL);
    using Entry = const image_oiio::Decoder* (*)();
    auto entry =
        module ? reinterpret_cast<Entry>(dlsym(module, "goldbridge_image_oiio_decoder")) : nullptr;
    if (entry) l.decoder = entry();
    const char* why = l.decoder ? nullptr : dlerror();
    if (!l.decoder) l.error = why ? why : "no entry point";
    return l;
  }();
  if (!loaded.decoder)
    fail_in_file(file, "cannot load the image decoder " + loaded.path + ": " + loaded.error);
  return loaded.decoder;
}

void check_picture_size(std::span<const uint8_t> bytes, const std::string& file) {
  if (const std::string problem = picture_size_problem(bytes); !problem.empty())
    fail_in_file(file, problem);
}

} // namespace

Image read_image(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (const std::string problem = not_a_regular_file(path); !problem.empty())
    fail_in_file(file, problem);
  if (!std::filesystem::is_regular_file(path, ec)) fail_in_file(file, "no such image file");
  const std::string bytes = read_file(path);
  check_picture_size({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, file);
  Image image;
  std::string error;
  if (!decoder(file)->decode(file.c_str(), nullptr, 0, file.c_str(), &image, &error))
    fail_in_file(file, error);
  image.name = path.filename().string();
  return image;
}

Image decode_image(std::span<const uint8_t> bytes, const std::string& name) {
  if (bytes.empty()) fail_in_file(name, "image data is empty");
  check_picture_size(bytes, name);
  Image image;
  std::string error;
  if (!decoder(name)->decode(nullptr, bytes.data(), bytes.size(), name.c_str(), &image, &error))
    fail_in_file(name, error);
  image.name = std::filesystem::path(name).filename().string();
  return image;
}

} // namespace gb
