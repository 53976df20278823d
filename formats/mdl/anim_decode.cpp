#include "formats/mdl/anim_decode.h"

#include "core/error.h"

#include <algorithm>

namespace gb::mdl {

namespace {

// Bounds-checked access to the items of one stream.
struct Items {
  std::span<const uint16_t> items;
  const StreamOrigin& origin;

  uint16_t at(size_t index, int64_t frame) const {
    if (index >= items.size())
      fail_at_byte(origin.file, origin.byte_offset + int64_t(index) * 2,
                   origin.field + ": run-length stream ends (" + std::to_string(items.size()) +
                       " items) before frame " + std::to_string(frame) + " is covered");
    return items[index];
  }
};

// The engine's lookup: from the block header at `block`, with `k` frames into that block,
// skip whole blocks, then pick the stored value or the repeated last one. Updates block/k to
// where the walk stopped; sets `pinned` when the guard (total < valid) reset k to 0, after
// which every later frame resolves to the same item. Returns the index of the value item.
size_t locate(const Items& items, int64_t frame, size_t& block, int64_t& k, bool& pinned) {
  uint16_t header = items.at(block, frame);
  if (anim_total(header) < anim_valid(header)) { // the engines check the first header too
    k = 0;
    pinned = true;
  }
  while (anim_total(header) <= k) {
    k -= anim_total(header);
    block += size_t(anim_valid(header)) + 1;
    header = items.at(block, frame);
    if (anim_total(header) < anim_valid(header)) {
      k = 0;
      pinned = true;
    }
  }
  // valid == 0 makes the engine read the header itself as the value; kept on purpose.
  return anim_valid(header) > k ? block + 1 + size_t(k) : block + size_t(anim_valid(header));
}

// The walk only moves forward, so the last frame's block is the furthest one read; it counts
// as used completely (clamped to the stream), so a copy keeps whole blocks.
size_t used_through(const Items& items, size_t block, size_t value_index, int64_t frame) {
  const size_t block_end = block + size_t(anim_valid(items.at(block, frame))) + 1;
  return std::max(value_index + 1, std::min(block_end, items.items.size()));
}

} // namespace

DecodedChannel decode_channel(std::span<const uint16_t> items, int frame_count,
                              const StreamOrigin& origin) {
  if (frame_count < 0)
    fail_at_byte(origin.file, origin.byte_offset,
                 origin.field + ": negative frame count " + std::to_string(frame_count));
  const Items checked{items, origin};
  DecodedChannel out;
  if (frame_count == 0) return out;
  out.values.reserve(size_t(frame_count));
  size_t block = 0;
  int64_t block_first_frame = 0;
  bool pinned = false;
  size_t value_index = 0;
  for (int frame = 0; frame < frame_count; ++frame) {
    if (!pinned) {
      int64_t k = frame - block_first_frame;
      value_index = locate(checked, frame, block, k, pinned);
      block_first_frame = frame - k;
    }
    out.values.push_back(int16_t(checked.at(value_index, frame)));
  }
  out.items_used = used_through(checked, block, value_index, frame_count - 1);
  return out;
}

size_t channel_items_used(std::span<const uint16_t> items, int frame_count,
                          const StreamOrigin& origin) {
  if (frame_count <= 0) return 0;
  const Items checked{items, origin};
  size_t block = 0;
  const int64_t last = frame_count - 1;
  int64_t k = last;
  bool pinned = false;
  const size_t value_index = locate(checked, last, block, k, pinned);
  checked.at(value_index, last);
  return used_through(checked, block, value_index, last);
}

int16_t decode_channel_frame(std::span<const uint16_t> items, int frame,
                             const StreamOrigin& origin) {
  if (frame < 0)
    fail_at_byte(origin.file, origin.byte_offset,
                 origin.field + ": negative frame " + std::to_string(frame));
  const Items checked{items, origin};
  size_t block = 0;
  int64_t k = frame;
  bool pinned = false;
  return int16_t(checked.at(locate(checked, frame, block, k, pinned), frame));
}

} // namespace gb::mdl
