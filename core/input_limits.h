// The largest file of each kind a reader takes whole, by extension: the one table of input
// size limits (read_file applies it, --help and the README state it). --max-input-size
// replaces every entry with one value. Each bound is far above any real file of its kind and
// stops a 2 GB sparse file from costing seconds and gigabytes before its refusal.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gb {

inline constexpr uint64_t kMiB = uint64_t(1) << 20;
inline constexpr uint64_t kGiB = uint64_t(1) << 30;

// Any kind not in the table: generous for the largest real FBX (hundreds of MB).
inline constexpr uint64_t kDefaultMaxInputSize = kGiB;

struct InputSizeLimit {
  std::string_view extensions; // lower case, separated by spaces
  uint64_t bytes;
};

inline constexpr InputSizeLimit kInputSizeLimits[] = {
    // Meshes and animations: a scan or a motion capture, the bound for the largest FBX.
    {".fbx .glb .gltf .bin .obj .dae .smd", kGiB},
    // A compiled model: engines load it whole into a small hunk; real ones are a few MB.
    {".mdl", 256 * kMiB},
    // A texture: the largest the BMP reader and the default --max-pixels take, 8192 x 8192 at
    // 32 bits uncompressed (BMP, TGA), is 256 MiB plus its header.
    {".bmp .png .jpg .jpeg .tga", 257 * kMiB},
    // A script: the QC reader takes at most 64 MiB of text with all its includes.
    {".qc .qci .mtl", 64 * kMiB},
};

// The limit of `extension` (lower case, with the dot) by the table.
inline uint64_t default_input_size_limit(std::string_view extension) {
  for (const InputSizeLimit& limit : kInputSizeLimits) {
    std::string_view list = limit.extensions;
    while (!list.empty()) {
      const size_t space = list.find(' ');
      if (list.substr(0, space) == extension) return limit.bytes;
      list = space == std::string_view::npos ? std::string_view() : list.substr(space + 1);
    }
  }
  return kDefaultMaxInputSize;
}

// "1 GiB" / "64 MiB" / "12345 bytes".
inline std::string size_text(uint64_t bytes) {
  if (bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// The table in one line, for --help: ".fbx .glb ... 1 GiB; .mdl 256 MiB; ...; other 1 GiB".
inline std::string input_size_limits_text() {
  std::string text;
  for (const InputSizeLimit& limit : kInputSizeLimits)
    text += std::string(limit.extensions) + " " + size_text(limit.bytes) + "; ";
  return text + "other " + size_text(kDefaultMaxInputSize);
}

} // namespace gb
