#include "core/outside_files.h"

#include <algorithm>
#include <system_error>

namespace gb {

namespace fs = std::filesystem;

bool lies_inside(const fs::path& file, const fs::path& folder) {
  std::error_code ec;
  const fs::path resolved_file = fs::weakly_canonical(fs::absolute(file, ec), ec);
  if (ec) return false;
  const fs::path resolved_folder = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return false;
  auto [end, unused] = std::mismatch(resolved_folder.begin(), resolved_folder.end(),
                                     resolved_file.begin(), resolved_file.end());
  (void)unused;
  // A trailing separator gives a last, empty component.
  return end == resolved_folder.end() || (std::next(end) == resolved_folder.end() && end->empty());
}

std::string outside_reference_text(const std::string& reference) {
  return "'" + reference +
         "' lies outside the input's folder and was not read (--allow-outside-files reads it)";
}

} // namespace gb
