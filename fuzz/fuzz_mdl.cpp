// libFuzzer target: the MDL reader and the scene conversion on arbitrary bytes, with
// companions. The input is split at each "IDSPLIT!" marker: part 1 is the main file, part 2
// its texture file (nameT.mdl), parts 3... its sequence groups (name01.mdl...), so that
// mutations reach the companion code too (fuzz/make_seeds.sh joins real model sets this way).
// Only gb::Error may come out.
#include "core/error.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace {

constexpr std::string_view kMarker = "IDSPLIT!";

std::vector<std::string_view> split_parts(std::string_view input) {
  std::vector<std::string_view> parts;
  for (size_t at = input.find(kMarker); at != std::string_view::npos; at = input.find(kMarker)) {
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + kMarker.size());
  }
  parts.push_back(input);
  return parts;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string_view> parts =
      split_parts(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string_view textures = parts.size() > 1 ? parts[1] : std::string_view();
  const std::vector<std::string_view> groups(parts.begin() + std::min<size_t>(parts.size(), 2),
                                             parts.end());
  std::vector<std::string> warnings;
  try {
    gb::compiled::Model model = gb::parse_mdl(parts[0], textures, groups, "fuzz.mdl", &warnings);
    gb::mdl_to_scene(model);
  } catch (const gb::Error&) {
  }
  return 0;
}
