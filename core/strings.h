// Small string helpers used across formats.
#pragma once

#include <string>
#include <string_view>

namespace gb {

std::string to_lower_ascii(std::string_view text);
bool equals_ignore_case(std::string_view a, std::string_view b);
bool starts_with_ignore_case(std::string_view text, std::string_view prefix);
bool contains_ignore_case(std::string_view text, std::string_view needle);

} // namespace gb
