// BMP decoding. Layout: 14-byte file header, info header of biSize bytes (40, or the larger
// V4/V5 108/124 that image editors write; only its first 40 bytes are used), palette of
// 4-byte BGRx entries, then pixel rows padded to 4 bytes, bottom row first unless the height
// is negative.
//
// bfOffBits: studiomdl ignores it and reads the pixels right after the palette. We honour it
// because editors may put gaps (or V5 colour profiles) before the pixels, except when it points
// into the headers or palette (0 is the usual culprit): such a value is obviously wrong and the
// pixels are read right after the palette, as studiomdl does.
#include "importers/bmp/bmp_reader.h"

#include "core/error.h"
#include "core/files.h"

#include <cstdint>
#include <cstring>

namespace gb {

namespace {

constexpr int64_t kFileHeaderSize = 14;
constexpr int64_t kInfoHeaderMinSize = 40;
constexpr uint32_t kCompressionRgb = 0;

struct BmpHeader {
  uint32_t pixel_offset = 0; // bfOffBits
  uint32_t info_size = 0;    // biSize
  int32_t width = 0;
  int32_t height = 0; // negative = top-down
  uint16_t planes = 0;
  uint16_t bits_per_pixel = 0;
  uint32_t compression = 0;
  uint32_t colors_used = 0;
};

// Little-endian readers; callers have checked that the bytes exist.
uint16_t u16_at(std::string_view bytes, int64_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
  return uint16_t(p[0] | (p[1] << 8));
}

uint32_t u32_at(std::string_view bytes, int64_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
  return uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
}

int32_t i32_at(std::string_view bytes, int64_t at) {
  uint32_t v = u32_at(bytes, at);
  int32_t out;
  std::memcpy(&out, &v, sizeof out);
  return out;
}

void require_bytes(std::string_view bytes, const std::string& file, int64_t end, const char* what) {
  if (int64_t(bytes.size()) < end)
    fail_at_byte(file, int64_t(bytes.size()),
                 std::string("truncated ") + what + ": needs " + std::to_string(end) +
                     " bytes, the file has " + std::to_string(bytes.size()));
}

BmpHeader read_header(std::string_view bytes, const std::string& file) {
  require_bytes(bytes, file, 2, "file header");
  if (bytes[0] != 'B' || bytes[1] != 'M') fail_at_byte(file, 0, "not a BMP file (no 'BM' magic)");
  require_bytes(bytes, file, kFileHeaderSize + 4, "file header");
  BmpHeader h;
  h.pixel_offset = u32_at(bytes, 10);
  h.info_size = u32_at(bytes, 14);
  if (h.info_size < kInfoHeaderMinSize)
    fail_at_byte(file, 14,
                 "unsupported info header of " + std::to_string(h.info_size) +
                     " bytes (need a BITMAPINFOHEADER of at least 40)");
  require_bytes(bytes, file, kFileHeaderSize + int64_t(h.info_size), "info header");
  h.width = i32_at(bytes, 18);
  h.height = i32_at(bytes, 22);
  h.planes = u16_at(bytes, 26);
  h.bits_per_pixel = u16_at(bytes, 28);
  h.compression = u32_at(bytes, 30);
  h.colors_used = u32_at(bytes, 46);
  return h;
}

// The longest texture side accepted: the largest image any GoldSrc engine loads (Xash3D).
constexpr int32_t kMaxSide = 8192;

void check_header(const BmpHeader& h, const std::string& file) {
  if (h.width <= 0) fail_at_byte(file, 18, "width " + std::to_string(h.width) + " is not positive");
  if (h.height == 0) fail_at_byte(file, 22, "height is 0");
  // A side this long is a damaged or hostile header, not a texture (100000 x 1 would still
  // pass Valve's 640*480-byte limit, then overflow the MDL's 16-bit texture coordinates).
  if (h.width > kMaxSide)
    fail_at_byte(file, 18,
                 "width " + std::to_string(h.width) + " is more than " + std::to_string(kMaxSide) +
                     " (Xash3D's image limit)");
  if (h.height > kMaxSide || h.height < -kMaxSide)
    fail_at_byte(file, 22,
                 "height " + std::to_string(h.height) + " is more than " +
                     std::to_string(kMaxSide) + " (Xash3D's image limit)");
  if (h.planes != 1)
    fail_at_byte(file, 26, "plane count " + std::to_string(h.planes) + " (must be 1)");
  if (h.bits_per_pixel != 8 && h.bits_per_pixel != 24 && h.bits_per_pixel != 32)
    fail_at_byte(file, 28,
                 std::to_string(h.bits_per_pixel) +
                     "-bit BMPs are not supported (only 8-bit palettised, 24 and 32-bit)");
  if (h.compression != kCompressionRgb) {
    std::string kind = h.compression == 1   ? " (RLE8)"
                       : h.compression == 2 ? " (RLE4)"
                       : h.compression == 3 ? " (bitfields)"
                                            : "";
    fail_at_byte(file, 30,
                 "compressed BMP, compression " + std::to_string(h.compression) + kind +
                     " (only uncompressed BMPs are supported)");
  }
  if (h.bits_per_pixel == 8 && h.colors_used > 256)
    fail_at_byte(file, 46,
                 "palette declares " + std::to_string(h.colors_used) +
                     " colours, more than an 8-bit image can use");
}

// Palette entries the file declares (256 when biClrUsed is 0), read BGRx -> RGB. Entries past
// the declared count stay black. Returns where the palette ends.
int64_t read_palette(std::string_view bytes, const std::string& file, const BmpHeader& h,
                     Image& image) {
  int64_t start = kFileHeaderSize + int64_t(h.info_size);
  if (h.bits_per_pixel != 8) return start;
  int colors = h.colors_used == 0 ? 256 : int(h.colors_used);
  int64_t end = start + 4 * int64_t(colors);
  require_bytes(bytes, file, end, "palette");
  for (int i = 0; i < colors; ++i) {
    int64_t at = start + 4 * int64_t(i);
    image.palette[size_t(i) * 3 + 0] = uint8_t(bytes[size_t(at + 2)]);
    image.palette[size_t(i) * 3 + 1] = uint8_t(bytes[size_t(at + 1)]);
    image.palette[size_t(i) * 3 + 2] = uint8_t(bytes[size_t(at + 0)]);
  }
  image.palette_colors = colors;
  return end;
}

// Where the pixel rows start: bfOffBits unless it points into the headers or palette.
int64_t pixel_start(const BmpHeader& h, int64_t palette_end) {
  return int64_t(h.pixel_offset) < palette_end ? palette_end : int64_t(h.pixel_offset);
}

// Checks that `height` rows of `stride` bytes fit in the file from `start`, without
// overflowing; explains the common failure of rows written without padding.
void check_pixel_array(std::string_view bytes, const std::string& file, int64_t start,
                       int64_t stride, int64_t height, int64_t unpadded_stride) {
  int64_t available = int64_t(bytes.size()) - start;
  if (available < 0)
    fail_at_byte(file, 10,
                 "pixel data offset " + std::to_string(start) + " is past the end of the file (" +
                     std::to_string(bytes.size()) + " bytes)");
  if (stride > available / height || stride * height > available) {
    std::string what = "pixel array too short: " + std::to_string(height) + " rows of " +
                       std::to_string(stride) + " bytes from byte " + std::to_string(start) +
                       " do not fit in the " + std::to_string(available) + " bytes left";
    if (unpadded_stride != stride && unpadded_stride <= available / height &&
        unpadded_stride * height == available)
      what += " (the rows are unpadded: BMP rows must be padded to a multiple of 4 bytes)";
    fail_at_byte(file, int64_t(bytes.size()), what);
  }
}

// Copies one file row into one image row: indices as they are, BGR(A) turned into RGBA.
void copy_row(const unsigned char* source, int width, int bits, uint8_t* target, bool* any_alpha) {
  if (bits == 8) {
    std::memcpy(target, source, size_t(width));
    return;
  }
  int step = bits / 8;
  for (int x = 0; x < width; ++x) {
    const unsigned char* p = source + size_t(x) * size_t(step);
    uint8_t* q = target + size_t(x) * 4;
    q[0] = p[2];
    q[1] = p[1];
    q[2] = p[0];
    q[3] = step == 4 ? p[3] : 255;
    if (step == 4 && p[3] != 0) *any_alpha = true;
  }
}

// 32-bit BI_RGB files usually leave the fourth byte 0 ("unused"): when no pixel has a
// non-zero alpha the image is taken as opaque rather than fully transparent.
void make_opaque(Image& image) {
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
}

} // namespace

Image parse_bmp(std::string_view bytes, const std::string& file_name) {
  BmpHeader h = read_header(bytes, file_name);
  check_header(h, file_name);
  Image image;
  image.name = file_name;
  image.width = h.width;
  bool top_down = h.height < 0;
  int64_t height = top_down ? -int64_t(h.height) : int64_t(h.height);
  image.format = h.bits_per_pixel == 8 ? PixelFormat::Indexed8 : PixelFormat::Rgba8;
  int64_t palette_end = read_palette(bytes, file_name, h, image);
  int64_t unpadded = int64_t(h.width) * (h.bits_per_pixel / 8);
  int64_t stride = (unpadded + 3) / 4 * 4;
  int64_t start = pixel_start(h, palette_end);
  check_pixel_array(bytes, file_name, start, stride, height, unpadded);
  // Every row fits in the file, so the output is at most 4/3 of the file size (24 -> 32 bit).
  image.height = int(height);
  if (image.format == PixelFormat::Rgba8) image.palette_colors = 0;
  size_t out_stride = size_t(h.width) * (image.format == PixelFormat::Rgba8 ? 4 : 1);
  image.pixels.resize(out_stride * size_t(height));
  const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + start;
  bool any_alpha = false;
  for (int64_t row = 0; row < height; ++row) {
    int64_t target_row = top_down ? row : height - 1 - row;
    copy_row(base + row * stride, h.width, h.bits_per_pixel,
             image.pixels.data() + size_t(target_row) * out_stride, &any_alpha);
  }
  if (h.bits_per_pixel == 32 && !any_alpha) make_opaque(image);
  return image;
}

Image read_bmp(const std::filesystem::path& path) {
  Image image = parse_bmp(read_file(path), path.string());
  image.name = path.filename().string();
  return image;
}

} // namespace gb
