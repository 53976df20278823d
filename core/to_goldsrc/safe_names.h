// Names the engine and studiomdl accept: sequence labels, bone and texture names live in
// fixed char arrays (32 or 64 bytes with the terminating NUL), and QC tokens must not need
// quoting tricks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gb {

// Letters, digits, '_', '-' and '.' kept; every other byte becomes '_'; cut to `max_length`;
// `fallback` when nothing is left.
std::string safe_name(std::string_view text, size_t max_length, std::string_view fallback);

// Makes every name unique (ASCII case ignored, as the engine compares names) by appending
// "_2", "_3"... before cutting back to `max_length`. The first of equal names keeps its name.
void make_names_unique(std::vector<std::string>& names, size_t max_length);

} // namespace gb
