// RGBA texels -> an 8-bit palette, the only texture format Half-Life models hold.
//
// Images of at most 256 colours (255 and transparency when masked) keep them exactly, in
// order of first appearance (row-major), without running the quantiser. Others go through
// libimagequant; masked images reserve index 255 for transparency (the engine's rule for
// masked textures) and quantise the opaque texels into the other 255 entries. Only RGB of an
// opaque texel is kept: the palette holds no alpha.
//
// Deterministic: the same image gives the same bytes on every run and machine, whatever the
// thread count (libimagequant's OpenMP team is held to one thread for the call).
#pragma once

#include "core/scene.h"

#include <cstdint>

namespace gb {

struct PaletteOptions {
  int speed = 1;                 // libimagequant speed (1 = best, like pngquant --speed 1)
  bool dither = false;           // pngquant --nofs equivalent when false
  uint8_t alpha_threshold = 128; // texels with alpha below this are transparent
};

// Index and colour of transparent texels in masked textures.
constexpr int kMaskedIndex = 255;
constexpr uint8_t kMaskedColor[3] = {0, 0, 255};

struct PaletteResult {
  Image image;         // Indexed8, same size and name, palette filled (unused entries 0)
  bool masked = false; // some texel was transparent: those use index 255, palette[255] = 0,0,255
  int colors = 0;      // palette entries used, the transparent one included
};

// Rgba8 -> Indexed8; throws gb::Error naming the image when it is not Rgba8, its pixel count
// does not match its size, or libimagequant fails.
PaletteResult quantize_to_palette(const Image& rgba, const PaletteOptions& options = {});

} // namespace gb
