// libFuzzer target: the Assimp import path (engineer A's importers/assimp) on arbitrary bytes,
// with the format hint taken from the bytes: FBX (binary magic or an ASCII FBX header
// section) as "fuzz.fbx", everything else as "fuzz.obj". Only gb::Error may come out; a crash
// inside Assimp itself is reported, not patched here.
#include "core/error.h"
#include "importers/assimp/assimp_reader.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace {

bool looks_like_fbx(std::string_view bytes) {
  return bytes.starts_with("Kaydara FBX Binary") ||
         bytes.substr(0, 4096).find("FBXHeaderExtension") != std::string_view::npos;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    gb::parse_assimp(std::span<const uint8_t>(data, size),
                     looks_like_fbx(bytes) ? "fuzz.fbx" : "fuzz.obj");
  } catch (const gb::Error&) {
  }
  return 0;
}
