// libFuzzer target: the SMD reader on arbitrary bytes. Only gb::Error may come out.
#include "core/error.h"
#include "importers/smd/smd_reader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    gb::parse_smd(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.smd");
  } catch (const gb::Error&) {
  }
  return 0;
}
