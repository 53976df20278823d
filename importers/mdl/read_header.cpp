// The studiohdr_t of a main or texture file (mdl-v10.md §2), after checked_file().
#include "importers/mdl/mdl_parts.h"

namespace gb::mdl_read {

mdl::Header read_studio_header(const Bytes& file) {
  return file.read<mdl::Header>(0, Field{"header", 0});
}

} // namespace gb::mdl_read
