// Damaged copies of a valid .mdl, each with a label that names what was broken: truncations
// at every section boundary, counts x1000, offsets past the end, negative counts and sizes,
// NaN and infinite floats, bone parent cycles.
#pragma once

#include <string>
#include <vector>

namespace gb::test {

struct DamagedFile {
  std::string label; // also the file's stem: letters, digits, '_'
  std::string bytes;
};

std::vector<DamagedFile> truncated_at_sections(const std::string& mdl);
std::vector<DamagedFile> counts_times_1000(const std::string& mdl);
std::vector<DamagedFile> offsets_past_end(const std::string& mdl);
std::vector<DamagedFile> negative_sizes(const std::string& mdl);
std::vector<DamagedFile> non_finite_floats(const std::string& mdl);
std::vector<DamagedFile> bone_parent_cycles(const std::string& mdl);

} // namespace gb::test
