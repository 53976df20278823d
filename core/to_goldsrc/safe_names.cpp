#include "core/to_goldsrc/safe_names.h"

#include "core/strings.h"

#include <set>

namespace gb {

std::string safe_name(std::string_view text, size_t max_length, std::string_view fallback) {
  std::string name;
  for (char c : text) {
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    name += kept ? c : '_';
  }
  if (name.size() > max_length) name.resize(max_length);
  if (name.empty()) name = std::string(fallback.substr(0, max_length));
  return name;
}

void make_names_unique(std::vector<std::string>& names, size_t max_length) {
  std::set<std::string> taken;
  for (std::string& name : names) {
    std::string candidate = name;
    for (int n = 2; taken.count(to_lower_ascii(candidate)); ++n) {
      const std::string suffix = "_" + std::to_string(n);
      candidate =
          name.substr(0, max_length > suffix.size() ? max_length - suffix.size() : 0) + suffix;
    }
    taken.insert(to_lower_ascii(candidate));
    name = candidate;
  }
}

} // namespace gb
