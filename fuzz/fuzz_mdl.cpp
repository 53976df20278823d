// libFuzzer target: the MDL reader and the scene conversion on arbitrary bytes (as the main
// file, no companions). Only gb::Error may come out.
#include "core/error.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    gb::compiled::Model model = gb::parse_mdl(
        std::string_view(reinterpret_cast<const char*>(data), size), {}, {}, "fuzz.mdl");
    gb::mdl_to_scene(model);
  } catch (const gb::Error&) {
  }
  return 0;
}
