// BMP reader for Half-Life textures: 8-bit palettised, uncompressed, 40-byte
// BITMAPINFOHEADER (what studiomdl accepts), palette kept exactly, biClrUsed honoured.
// Also reads 24/32-bit uncompressed BMPs as RGBA8. Every offset and size is checked against
// the file size; errors name the file and the byte offset.
//  - Larger info headers (V4 108, V5 124 bytes) are skipped by biSize; only their first 40
//    bytes are used. OS/2 12-byte headers are refused.
//  - Palette: biClrUsed entries (256 when 0), BGRx -> RGB; entries past it stay black;
//    Image::palette_colors = that count (256 for biClrUsed 0). Rgba8 images: palette_colors 0.
//  - Pixels start at bfOffBits, except when it points into the headers or palette (e.g. 0):
//    then right after the palette, where studiomdl always reads them.
//  - Rows padded to 4 bytes; bottom-up flipped so the first image row is the top; negative
//    heights (top-down files) are read as they are.
//  - 32-bit BI_RGB: when every alpha byte is 0 (the usual "unused" byte) alpha becomes 255.
//  - Refused: no 'BM', truncated headers or palette, pixel array shorter than the header says
//    (the message says so when the rows are unpadded, as mdldec writes them), width <= 0,
//    height 0, a side longer than 8192 (Xash3D's image limit), planes != 1, depths other than
//    8/24/32, any compression (RLE, bitfields), more than 256 palette entries in an 8-bit file.
// parse_bmp sets Image::name to `file_name` (also used in errors); read_bmp uses the full path
// in errors and sets Image::name to the file name without folders.
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace gb {

Image parse_bmp(std::string_view bytes, const std::string& file_name);
Image read_bmp(const std::filesystem::path& path);

} // namespace gb
