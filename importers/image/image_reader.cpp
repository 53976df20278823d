#include "importers/image/image_reader.h"

#include "core/error.h"

#include <algorithm>
#include <memory>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace gb {
namespace {

constexpr int kMaxSide = 16384;

// OIIO premultiplies colour by alpha unless told not to; Half-Life textures want the colours
// the artist painted.
// The proxy goes in the configuration too: OIIO 2.4's readers look for it there, not at the
// open() argument.
OIIO::ImageSpec open_config(OIIO::Filesystem::IOProxy* proxy) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  return config;
}

// Grey, grey+alpha, RGB or RGBA (extra channels dropped) samples -> RGBA.
std::vector<uint8_t> to_rgba(const std::vector<uint8_t>& samples, size_t pixels, int channels) {
  std::vector<uint8_t> rgba(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    const uint8_t* in = &samples[p * size_t(channels)];
    uint8_t* out = &rgba[p * 4];
    const bool grey = channels < 3;
    out[0] = in[0];
    out[1] = grey ? in[0] : in[1];
    out[2] = grey ? in[0] : in[2];
    out[3] = channels == 2 ? in[1] : channels >= 4 ? in[3] : 255;
  }
  return rgba;
}

Image read_opened(OIIO::ImageInput& input, const std::string& file, const std::string& name) {
  const OIIO::ImageSpec& spec = input.spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    fail_in_file(file, "image has no pixels (" + std::to_string(spec.width) + "x" +
                           std::to_string(spec.height) + ")");
  if (spec.width > kMaxSide || spec.height > kMaxSide)
    fail_in_file(file, "image is " + std::to_string(spec.width) + "x" +
                           std::to_string(spec.height) + ", more than " + std::to_string(kMaxSide) +
                           " pixels on a side");
  const int channels = std::min(spec.nchannels, 4);
  const size_t pixels = size_t(spec.width) * size_t(spec.height) * size_t(std::max(1, spec.depth));
  std::vector<uint8_t> samples(pixels * size_t(channels));
  // OIIO converts any sample type to UINT8 (rounding, clamping floats to [0, 1]).
  if (!input.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, samples.data()))
    fail_in_file(file, "cannot decode image: " + input.geterror());
  Image image;
  image.name = name;
  image.width = spec.width;
  image.height = spec.height;
  image.format = PixelFormat::Rgba8;
  image.pixels = to_rgba(samples, size_t(spec.width) * size_t(spec.height), channels);
  return image;
}

std::string open_error(const std::string& fallback) {
  std::string message = OIIO::geterror();
  return message.empty() ? fallback : message;
}

} // namespace

Image read_image(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail_in_file(file, "no such image file");
  const OIIO::ImageSpec config = open_config(nullptr);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(file, &config);
  if (!input) fail_in_file(file, "cannot read image: " + open_error("unknown format"));
  Image image = read_opened(*input, file, path.filename().string());
  input->close();
  return image;
}

Image decode_image(std::span<const uint8_t> bytes, const std::string& name) {
  if (bytes.empty()) fail_in_file(name, "image data is empty");
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  const OIIO::ImageSpec config = open_config(&reader);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(name, &config, &reader);
  if (!input) fail_in_file(name, "cannot decode image: " + open_error("unknown format"));
  Image image = read_opened(*input, name, std::filesystem::path(name).filename().string());
  input->close();
  return image;
}

} // namespace gb
