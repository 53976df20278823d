#include "tests/textures/test_images.h"

#include <memory>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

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
  OIIO::ImageBuf file(path.string());
  if (!file.read(0, 0, true, OIIO::TypeDesc::UINT8))
    throw std::runtime_error(path.string() + ": " + file.geterror());
  const int channels = file.spec().nchannels;
  // Channel map: grey -> RGB from channel 0; a missing alpha channel becomes 1.0.
  const int map[4] = {0, channels >= 3 ? 1 : 0, channels >= 3 ? 2 : 0,
                      channels == 4 || channels == 2 ? channels - 1 : -1};
  const float fill[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const OIIO::ImageBuf rgba = OIIO::ImageBufAlgo::channels(file, 4, map, fill);
  Image image;
  image.name = path.filename().string();
  image.width = rgba.spec().width;
  image.height = rgba.spec().height;
  image.format = PixelFormat::Rgba8;
  image.palette_colors = 0;
  image.pixels.resize(size_t(image.width) * size_t(image.height) * 4);
  rgba.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, image.pixels.data());
  return image;
}

} // namespace gb::test
