// The studiohdr_t of a main or texture file (mdl-v10.md §2), after checked_file().
#include "importers/mdl/mdl_parts.h"

namespace gb::mdl_read {

mdl::Header read_studio_header(const Bytes& file) {
  const auto h = file.read<mdl::Header>(0, Field{"header", 0});
  check_finite(file, offsetof(mdl::Header, eyeposition), h.eyeposition, "eyeposition");
  check_finite(file, offsetof(mdl::Header, min), h.min, "min");
  check_finite(file, offsetof(mdl::Header, max), h.max, "max");
  check_finite(file, offsetof(mdl::Header, bbmin), h.bbmin, "bbmin");
  check_finite(file, offsetof(mdl::Header, bbmax), h.bbmax, "bbmax");
  return h;
}

} // namespace gb::mdl_read
