// libFuzzer target: the Assimp import path (engineer A's importers/assimp) on arbitrary bytes,
// with the format hint taken from the bytes: FBX (binary magic or an ASCII FBX header
// section) as "fuzz.fbx", everything else as "fuzz.obj". Only gb::Error may come out.
//
// Each input's Assimp read runs first in the goldbridge of this build, as it does in the
// command (importers/assimp/assimp_guard.h): a crash of libassimp there refuses the input
// and the fuzzing goes on; what our importer does with a scene Assimp read is fuzzed here.
#include "core/error.h"
#include "importers/assimp/assimp_guard.h"
#include "importers/assimp/assimp_reader.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string_view>

namespace {

bool looks_like_fbx(std::string_view bytes) {
  return bytes.starts_with("Kaydara FBX Binary") ||
         bytes.substr(0, 4096).find("FBXHeaderExtension") != std::string_view::npos;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (!std::getenv("GOLDBRIDGE_CLI")) gb::set_assimp_guard_program(GOLDBRIDGE_FUZZ_CLI);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    gb::parse_assimp(std::span<const uint8_t>(data, size),
                     looks_like_fbx(bytes) ? "fuzz.fbx" : "fuzz.obj");
  } catch (const gb::Error&) {
  }
  return 0;
}
