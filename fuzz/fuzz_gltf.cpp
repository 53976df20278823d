// libFuzzer target: the glTF reader on arbitrary bytes, as .glb or .gltf text (whichever
// the bytes look like), with no file system. Only gb::Error may come out.
#include "core/error.h"
#include "importers/gltf/gltf_reader.h"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    gb::parse_gltf(std::span<const uint8_t>(data, size), "fuzz.glb");
  } catch (const gb::Error&) {
  }
  return 0;
}
