// Where a sequence's channel streams go in its animation block. mstudioanim_t gives each
// channel's stream as an unsigned 16-bit offset from the bone's entry, so a long clip over
// many bones overflows them; the engine follows the offsets, so the order of the streams is
// ours to choose.
#pragma once

#include "formats/mdl/compiled_model.h"

#include <cstddef>
#include <vector>

namespace gb::compile {

struct StreamSlot {
  size_t blend = 0, bone = 0;
  int channel = 0;
};

// Valve's order (blend, bone, channel) when every stream then starts within 65535 bytes of its
// entry; else shortest stream first (ties in Valve's order), which lets the most streams reach
// theirs. Empty streams are left out.
std::vector<StreamSlot> channel_stream_order(const compiled::Sequence& sequence, size_t bones);

// The largest entry-to-stream distance, in bytes, of that order.
size_t largest_channel_offset(const compiled::Sequence& sequence, size_t bones);

// Bytes of the sequence's streams in all.
size_t channel_stream_bytes(const compiled::Sequence& sequence);

inline constexpr size_t kMaxChannelOffset = 65535;

} // namespace gb::compile
