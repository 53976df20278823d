#include "formats/mdl/anim_decode.h"

#include "core/error.h"

#include <algorithm>
#include <cstring>

namespace gb::mdl {

namespace {

// The walk needed item `index` for `frame` and the stream ends before it. Thrown inside this
// file only: the public functions turn it into a gb::Error naming the byte, or into "not
// covered", so the message (with its origin) is built only for a stream that is short.
struct OutOfItems {
  size_t index;
  int64_t frame;
};

// Bounds-checked access to the items of one stream, 16-bit, at any byte alignment: a stream
// in a file's bytes is read where it lies, without a copy. Copied out as the reader always
// copied items (host order, the files' little-endian on the hosts the project builds for).
struct Items {
  const unsigned char* bytes;
  size_t count;

  explicit Items(std::span<const uint16_t> items)
      : bytes(reinterpret_cast<const unsigned char*>(items.data())), count(items.size()) {}
  explicit Items(std::string_view stream_bytes)
      : bytes(reinterpret_cast<const unsigned char*>(stream_bytes.data())),
        count(stream_bytes.size() / 2) {}

  uint16_t at(size_t index, int64_t frame) const {
    if (index >= count) throw OutOfItems{index, frame};
    uint16_t item;
    std::memcpy(&item, bytes + 2 * index, sizeof item);
    return item;
  }
};

[[noreturn]] void fail_out_of_items(const StreamOrigin& origin, size_t item_count,
                                    const OutOfItems& out) {
  fail_at_byte(origin.file, origin.byte_offset + int64_t(out.index) * 2,
               origin.field + ": run-length stream ends (" + std::to_string(item_count) +
                   " items) before frame " + std::to_string(out.frame) + " is covered");
}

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

// Where the walk over all frames stopped: the last frame's block and value item.
struct WalkEnd {
  size_t block = 0;
  size_t value_index = 0;
};

// Every frame's stored value, one block at a time: within a block the frames read consecutive
// items (then the repeated last one), so only the step to the next block goes through locate,
// with the same result as locating every frame from the block before.
WalkEnd walk_values(const Items& items, std::span<int16_t> values) {
  WalkEnd end;
  int64_t k = 0;
  bool pinned = false;
  const int64_t frames = int64_t(values.size());
  for (int64_t frame = 0; frame < frames;) {
    end.value_index = locate(items, frame, end.block, k, pinned);
    if (pinned) { // every later frame reads this item
      const int16_t value = int16_t(items.at(end.value_index, frame));
      std::fill(values.begin() + frame, values.end(), value);
      return end;
    }
    const uint16_t header = items.at(end.block, frame); // read by locate: inside
    const int64_t valid = anim_valid(header);
    const int64_t run = std::min<int64_t>(anim_total(header) - k, frames - frame);
    for (const int64_t stop = frame + run; frame < stop; ++frame, ++k) {
      end.value_index = valid > k ? end.block + 1 + size_t(k) : end.block + size_t(valid);
      values[size_t(frame)] = int16_t(items.at(end.value_index, frame));
    }
  }
  return end;
}

// The walk only moves forward, so the last frame's block is the furthest one read; it counts
// as used completely (clamped to the stream), so a copy keeps whole blocks.
size_t used_through(const Items& items, size_t block, size_t value_index, int64_t frame) {
  const size_t block_end = block + size_t(anim_valid(items.at(block, frame))) + 1;
  return std::max(value_index + 1, std::min(block_end, items.count));
}

size_t items_used(const Items& items, int frame_count) {
  if (frame_count <= 0) return 0;
  size_t block = 0;
  const int64_t last = frame_count - 1;
  int64_t k = last;
  bool pinned = false;
  const size_t value_index = locate(items, last, block, k, pinned);
  items.at(value_index, last);
  return used_through(items, block, value_index, last);
}

} // namespace

DecodedChannel decode_channel(std::span<const uint16_t> items, int frame_count,
                              const StreamOrigin& origin) {
  if (frame_count < 0)
    fail_at_byte(origin.file, origin.byte_offset,
                 origin.field + ": negative frame count " + std::to_string(frame_count));
  const Items checked{items};
  DecodedChannel out;
  if (frame_count == 0) return out;
  out.values.resize(size_t(frame_count));
  try {
    const WalkEnd end = walk_values(checked, out.values);
    out.items_used = used_through(checked, end.block, end.value_index, frame_count - 1);
  } catch (const OutOfItems& e) {
    fail_out_of_items(origin, items.size(), e);
  }
  return out;
}

bool decode_channel_into(std::span<const uint16_t> items, std::span<int16_t> values) {
  try {
    walk_values(Items{items}, values);
    return true;
  } catch (const OutOfItems&) {
    return false;
  }
}

size_t channel_items_used(std::span<const uint16_t> items, int frame_count,
                          const StreamOrigin& origin) {
  try {
    return items_used(Items{items}, frame_count);
  } catch (const OutOfItems& e) {
    fail_out_of_items(origin, items.size(), e);
  }
}

std::optional<size_t> try_channel_items_used(std::string_view stream_bytes, int frame_count) {
  try {
    return items_used(Items{stream_bytes}, frame_count);
  } catch (const OutOfItems&) {
    return std::nullopt;
  }
}

int16_t decode_channel_frame(std::span<const uint16_t> items, int frame,
                             const StreamOrigin& origin) {
  if (frame < 0)
    fail_at_byte(origin.file, origin.byte_offset,
                 origin.field + ": negative frame " + std::to_string(frame));
  const Items checked{items};
  size_t block = 0;
  int64_t k = frame;
  bool pinned = false;
  try {
    return int16_t(checked.at(locate(checked, frame, block, k, pinned), frame));
  } catch (const OutOfItems& e) {
    fail_out_of_items(origin, items.size(), e);
  }
}

} // namespace gb::mdl
