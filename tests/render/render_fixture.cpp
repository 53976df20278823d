#include "tests/render/render_fixture.h"

#include "exporters/bmp/bmp_writer.h"
#include "importers/image/image_reader.h"

#include <gtest/gtest.h>

#include <fstream>

namespace gb::test {

namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// 16x16 texture of palette colour 1 = `rgb`; with `masked`, its left half is index 255.
void write_texture(const fs::path& path, std::array<uint8_t, 3> rgb, bool masked) {
  Image image;
  image.name = path.filename().string();
  image.width = image.height = 16;
  image.format = PixelFormat::Indexed8;
  image.pixels.assign(256, 1);
  if (masked)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 8; ++x) image.pixels[size_t(y * 16 + x)] = 255;
  for (int c = 0; c < 3; ++c) image.palette[size_t(3 + c)] = rgb[size_t(c)];
  image.palette[765] = 0, image.palette[766] = 0, image.palette[767] = 255;
  const std::string bytes = write_bmp(image);
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string corner(double x, double z, double u, double v) {
  return "0 " + std::to_string(x) + " 0 " + std::to_string(z) + " 0 -1 0 " + std::to_string(u) +
         " " + std::to_string(v) + "\n";
}

// A reference SMD of one bone; triangles counter-clockwise seen from -Y (the front).
std::string smd(const std::string& texture, bool triangle_only) {
  std::string text = "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n0 0 0 0 0 0 0\n"
                     "end\ntriangles\n";
  if (triangle_only) {
    text += texture + "\n" + corner(-2, 0, 0.4, 0) + corner(2, 0, 0.6, 0) + corner(0, 32, 0.5, 1);
  } else {
    text += texture + "\n" + corner(-16, 0, 0, 0) + corner(16, 0, 1, 0) + corner(16, 32, 1, 1);
    text += texture + "\n" + corner(-16, 0, 0, 0) + corner(16, 32, 1, 1) + corner(-16, 32, 0, 1);
  }
  return text + "end\n";
}

} // namespace

fs::path write_plate_model(const fs::path& dir, PlateTexture texture) {
  fs::create_directories(dir);
  const std::string name = texture == PlateTexture::Masked ? "holes.bmp" : "red.bmp";
  write_texture(dir / "red.bmp", {220, 30, 30}, false);
  write_texture(dir / "blue.bmp", {30, 30, 220}, false);
  write_texture(dir / "holes.bmp", {30, 200, 30}, true);
  write_text(dir / "plate_ref.smd", smd(name, false));
  write_text(dir / "spike_ref.smd", smd(name, true));
  std::string qc = "$modelname \"plate.mdl\"\n$cd \".\"\n$cdtexture \".\"\n$scale 1.0\n"
                   "$bodygroup \"shape\" { studio \"plate_ref\" studio \"spike_ref\" }\n";
  if (texture == PlateTexture::Masked)
    qc += "$texrendermode \"holes.bmp\" masked\n";
  else
    qc += "$texturegroup \"skins\" { { \"red.bmp\" } { \"blue.bmp\" } }\n";
  qc += "$sequence \"idle\" \"plate_ref\" fps 10\n";
  write_text(dir / "plate.qc", qc);
  return dir / "plate.qc";
}

render::RgbaImage read_png(const fs::path& path) {
  render::RgbaImage out;
  try {
    const Image image = read_image(path);
    out.width = image.width, out.height = image.height;
    if (image.format == PixelFormat::Rgba8) out.pixels = image.pixels;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": " << e.what();
  }
  if (out.pixels.size() != size_t(out.width) * size_t(out.height) * 4)
    ADD_FAILURE() << path << ": not an RGBA PNG";
  return out;
}

size_t covered_pixels(const render::RgbaImage& image, const std::array<uint8_t, 3>& background) {
  size_t covered = 0;
  for (size_t i = 0; i + 3 < image.pixels.size(); i += 4)
    if (image.pixels[i] != background[0] || image.pixels[i + 1] != background[1] ||
        image.pixels[i + 2] != background[2])
      ++covered;
  return covered;
}

} // namespace gb::test
