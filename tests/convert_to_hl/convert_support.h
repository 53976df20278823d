// One conversion into Half-Life as the CLI does it (load_scene, prepare_for_goldsrc,
// compile), written and read back, plus the measure the tests hold it against: compiled
// vertices posed by the engine's rules vs the source's own linear-blend skinning.
#pragma once

#include "core/to_goldsrc/prepare.h"
#include "formats/mdl/compiled_model.h"

#include <filesystem>
#include <string>

namespace gb::test {

struct Conversion {
  Scene source;   // as loaded, in Half-Life units, with every skin weight
  Scene prepared; // after prepare_for_goldsrc
  GoldsrcReport report;
  std::filesystem::path mdl; // written
  compiled::Model model;     // read back from `mdl` by the project's reader
};

// Throws what the conversion throws.
Conversion convert_to_mdl(const std::filesystem::path& input, const std::filesystem::path& out_dir,
                          const GoldsrcOptions& options = {});

struct SkinningComparison {
  double mean = 0.0, max = 0.0;
  size_t samples = 0;
  std::vector<std::string> problems; // vertices without a source corner, count mismatches
};

// Every sequence at frames 0, middle and last: each compiled vertex posed through its bone vs
// the prepared scene's corner it came from (same bone, nearest bone-local position), skinned
// with the corner's source weights through the same engine-frame bone matrices.
SkinningComparison compare_with_source_skinning(const Conversion& conversion);

// Expectations every conversion meets: limits, power-of-two textures, one sequence per
// source animation with its frame count, Assimp reads the same model.
void check_game_ready(const Conversion& conversion, int max_texture = 512);

} // namespace gb::test
