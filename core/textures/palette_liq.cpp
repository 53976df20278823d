// libimagequant (the library behind pngquant) for images with more colours than a palette.
//
// Masked images: transparent texels enter as 0,0,0,0 and the palette gets 0,0,0,0 as a fixed
// colour, so libimagequant spends the other 255 entries on opaque texels only and never
// blends transparency into them (no dark or see-through fringe colours); index 255 is
// assigned afterwards.
#include "core/error.h"
#include "core/textures/palette_steps.h"

#include <array>
#include <memory>

#include <libimagequant.h>

// libimagequant is built with OpenMP; its per-thread partial sums make the palette depend
// on the team size. Declared here rather than through <omp.h>, which clang does not ship.
extern "C" int omp_get_max_threads(void);
extern "C" void omp_set_num_threads(int);

namespace gb::palette {
namespace {

// Holds this thread's OpenMP team size at one while alive (the setting is per thread, so
// other threads' OpenMP work is untouched), then restores it.
class SingleOpenMPThread {
public:
  SingleOpenMPThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleOpenMPThread() { omp_set_num_threads(saved_); }
  SingleOpenMPThread(const SingleOpenMPThread&) = delete;
  SingleOpenMPThread& operator=(const SingleOpenMPThread&) = delete;

private:
  int saved_;
};

struct LiqFree {
  void operator()(liq_attr* p) const { liq_attr_destroy(p); }
  void operator()(liq_image* p) const { liq_image_destroy(p); }
  void operator()(liq_result* p) const { liq_result_destroy(p); }
};
template <typename T> using LiqPtr = std::unique_ptr<T, LiqFree>;

// Opaque texels with alpha 255, transparent ones 0,0,0,0.
std::vector<uint8_t> liq_input(const Image& rgba, const std::vector<uint8_t>& opaque) {
  std::vector<uint8_t> texels(rgba.pixels.size(), 0);
  for (size_t i = 0; i < opaque.size(); ++i) {
    if (!opaque[i]) continue;
    for (size_t c = 0; c < 3; ++c) texels[i * 4 + c] = rgba.pixels[i * 4 + c];
    texels[i * 4 + 3] = 255;
  }
  return texels;
}

void check(liq_error error, const Image& image, const char* call) {
  if (error != LIQ_OK)
    fail_in_file(image.name, std::string("libimagequant ") + call + " failed (error " +
                                 std::to_string(int(error)) + ")");
}

// libimagequant's indices and palette -> ours: the entries opaque texels use, in
// libimagequant's order (most used first), packed from 0.
void pack_palette(const liq_palette& liq, const std::vector<uint8_t>& liq_indices,
                  const std::vector<uint8_t>& opaque, PaletteResult& result) {
  std::array<int, 256> packed;
  packed.fill(-1);
  for (size_t i = 0; i < opaque.size(); ++i)
    if (opaque[i]) packed[liq_indices[i]] = 0;
  int next = 0;
  for (unsigned e = 0; e < liq.count; ++e) {
    if (packed[e] < 0) continue;
    if (liq.entries[e].a == 0) // cannot happen: a transparent entry is never nearest to opaque
      fail_in_file(result.image.name, "libimagequant mapped opaque texels to transparency");
    uint8_t* rgb = &result.image.palette[size_t(next) * 3];
    rgb[0] = liq.entries[e].r;
    rgb[1] = liq.entries[e].g;
    rgb[2] = liq.entries[e].b;
    packed[e] = next++;
  }
  for (size_t i = 0; i < opaque.size(); ++i)
    if (opaque[i]) result.image.pixels[i] = uint8_t(packed[liq_indices[i]]);
  if (result.masked && next > kMaskedIndex) // cannot happen: the fixed colour takes one entry
    fail_in_file(result.image.name, "libimagequant used all 256 entries for opaque texels");
  result.colors = next + (result.masked ? 1 : 0);
}

} // namespace

PaletteResult quantized_palette(const Image& rgba, const std::vector<uint8_t>& opaque, bool masked,
                                const PaletteOptions& options) {
  const SingleOpenMPThread single_thread;
  LiqPtr<liq_attr> attr(liq_attr_create());
  if (!attr) fail_in_file(rgba.name, "libimagequant: out of memory");
  check(liq_set_speed(attr.get(), options.speed), rgba, "set_speed");
  check(liq_set_max_colors(attr.get(), 256), rgba, "set_max_colors");

  std::vector<uint8_t> texels = liq_input(rgba, opaque);
  // Gamma 0: libimagequant's sRGB default, as pngquant uses for untagged PNGs.
  LiqPtr<liq_image> image(
      liq_image_create_rgba(attr.get(), texels.data(), rgba.width, rgba.height, 0.0));
  if (!image) fail_in_file(rgba.name, "libimagequant refused the image");
  if (masked) check(liq_image_add_fixed_color(image.get(), liq_color{0, 0, 0, 0}), rgba, "fixed");

  liq_result* raw_result = nullptr;
  check(liq_image_quantize(image.get(), attr.get(), &raw_result), rgba, "quantize");
  LiqPtr<liq_result> quantized(raw_result);
  check(liq_set_dithering_level(quantized.get(), options.dither ? 1.0f : 0.0f), rgba, "dither");

  std::vector<uint8_t> liq_indices(opaque.size());
  check(liq_write_remapped_image(quantized.get(), image.get(), liq_indices.data(),
                                 liq_indices.size()),
        rgba, "remap");
  // Read after remapping: remapping refines the palette.
  PaletteResult result{empty_indexed(rgba), masked, 0};
  pack_palette(*liq_get_palette(quantized.get()), liq_indices, opaque, result);
  if (masked) apply_mask(opaque, result.image);
  return result;
}

} // namespace gb::palette
