#include "tests/textures/test_images.h"

#include <memory>
#include <stdexcept>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace gb::test {

Image make_rgba(int width, int height, const std::function<Texel(int, int)>& texel,
                const std::string& name) {
  Image image;
  image.name = name;
  image.width = width;
  image.height = height;
  image.format = PixelFormat::Rgba8;
  image.palette_colors = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Texel t = texel(x, y);
      image.pixels.insert(image.pixels.end(), t.begin(), t.end());
    }
  return image;
}

Image indexed_image(const std::string& name, int width, int height) {
  Image image;
  image.name = name;
  image.width = width;
  image.height = height;
  image.pixels.resize(size_t(width * height));
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 5);
  for (size_t i = 0; i < image.palette.size(); ++i) image.palette[i] = uint8_t(i * 3);
  image.palette_colors = 200;
  return image;
}

Texel texel_at(const Image& rgba, int x, int y) {
  const size_t i = (size_t(y) * size_t(rgba.width) + size_t(x)) * 4;
  return {rgba.pixels[i], rgba.pixels[i + 1], rgba.pixels[i + 2], rgba.pixels[i + 3]};
}

Image read_rgba(const std::filesystem::path& path) {
  // ImageInput rather than ImageBuf: ImageBuf goes through OpenImageIO's image cache, which
  // can hand back an older version of a file rewritten under the same name (bench/palette).
  // Unassociated: the file's own RGB, not premultiplied by alpha as OpenImageIO would.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) throw std::runtime_error(path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec = input->spec();
  const int channels = spec.nchannels;
  std::vector<uint8_t> file(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, file.data()))
    throw std::runtime_error(path.string() + ": " + input->geterror());
  Image image;
  image.name = path.filename().string();
  image.width = spec.width;
  image.height = spec.height;
  image.format = PixelFormat::Rgba8;
  image.palette_colors = 0;
  image.pixels.resize(size_t(image.width) * size_t(image.height) * 4);
  // Grey (and grey + alpha) repeat channel 0; no alpha channel means opaque.
  const bool colour = channels >= 3, alpha = channels == 2 || channels == 4;
  for (size_t i = 0; i < image.pixels.size() / 4; ++i) {
    const uint8_t* in = &file[i * size_t(channels)];
    uint8_t* out = &image.pixels[i * 4];
    out[0] = in[0];
    out[1] = colour ? in[1] : in[0];
    out[2] = colour ? in[2] : in[0];
    out[3] = alpha ? in[channels - 1] : 255;
  }
  return image;
}

} // namespace gb::test
