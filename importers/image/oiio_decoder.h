// The interface between image_reader.cpp and the OpenImageIO module it loads on first use.
// Debian's OpenImageIO pulls in ~260 shared libraries (OpenCV, FFmpeg, GDAL, GStreamer...)
// whose loading and static initialisers cost over a second and 130 MB at every start of any
// program linked with it, so only this module links it and it is dlopen()ed when the first
// image is decoded. The module throws nothing: errors come back as text.
#pragma once

#include "core/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace gb::image_oiio {

struct Decoder {
  // Decodes `path` (when `bytes` is null) or `size` bytes named `name` (the format hint) into
  // `out` (RGBA8, first row at the top; name left to the caller). False with `error` set when
  // the image cannot be read.
  bool (*decode)(const char* path, const uint8_t* bytes, size_t size, const char* name, Image* out,
                 std::string* error);
};

} // namespace gb::image_oiio

// The module's one entry point (C linkage, so that dlsym finds it by this name).
extern "C" const gb::image_oiio::Decoder* goldbridge_image_oiio_decoder();
