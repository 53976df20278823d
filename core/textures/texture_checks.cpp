#include "core/textures/texture_checks.h"

#include "core/error.h"

#include <string>

namespace gb {

void require_rgba8(const Image& image, const char* step) {
  const std::string where = std::string(step) + ": ";
  if (image.format != PixelFormat::Rgba8)
    fail_in_file(image.name, where + "expected an RGBA image, got an indexed one");
  if (image.width <= 0 || image.height <= 0)
    fail_in_file(image.name, where + "image has no texels (" + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + ")");
  const size_t expected = size_t(image.width) * size_t(image.height) * 4;
  if (image.pixels.size() != expected)
    fail_in_file(image.name, where + std::to_string(image.pixels.size()) +
                                 " bytes of pixels, expected " + std::to_string(expected));
}

} // namespace gb
