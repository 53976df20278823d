// OpenImageIO decoding, built as the module image_reader.cpp loads on first use (see
// oiio_decoder.h for why).
#include "importers/image/oiio_decoder.h"
#include "importers/image/picture_header.h"

#include <algorithm>
#include <memory>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace gb::image_oiio {
namespace {

// OIIO premultiplies colour by alpha unless told not to; Half-Life textures want the colours
// the artist painted. The proxy goes in the configuration too: OIIO 2.4's readers look for it
// there, not at the open() argument.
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

bool read_opened(OIIO::ImageInput& input, Image& image, std::string& error) {
  const OIIO::ImageSpec& spec = input.spec();
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    error = "image has no pixels (" + size + ")";
    return false;
  }
  if (spec.width > kMaxSourceImageSide || spec.height > kMaxSourceImageSide) {
    error = "image is " + size + ", more than " + std::to_string(kMaxSourceImageSide) +
            " pixels on a side";
    return false;
  }
  const int channels = std::min(spec.nchannels, 4);
  const size_t pixels = size_t(spec.width) * size_t(spec.height);
  // Room for every slice of a volume; only the first is kept.
  std::vector<uint8_t> samples(pixels * size_t(std::max(1, spec.depth)) * size_t(channels));
  // OIIO converts any sample type to UINT8 (rounding, clamping floats to [0, 1]).
  if (!input.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, samples.data())) {
    error = "cannot decode image: " + input.geterror();
    return false;
  }
  image.width = spec.width;
  image.height = spec.height;
  image.format = PixelFormat::Rgba8;
  image.pixels = to_rgba(samples, pixels, channels);
  return true;
}

bool decode(const char* path, const uint8_t* bytes, size_t size, const char* name, Image* out,
            std::string* error) {
  std::unique_ptr<OIIO::Filesystem::IOMemReader> reader;
  if (!path) reader = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes, size);
  const OIIO::ImageSpec config = open_config(reader.get());
  std::unique_ptr<OIIO::ImageInput> input =
      OIIO::ImageInput::open(path ? path : name, &config, reader.get());
  if (!input) {
    const std::string message = OIIO::geterror();
    *error = "cannot read image: " + (message.empty() ? std::string("unknown format") : message);
    return false;
  }
  const bool ok = read_opened(*input, *out, *error);
  input->close();
  return ok;
}

const Decoder decoder{&decode};

} // namespace
} // namespace gb::image_oiio

extern "C" const gb::image_oiio::Decoder* goldbridge_image_oiio_decoder() {
  return &gb::image_oiio::decoder;
}
