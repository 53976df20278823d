// Run-length animation streams (mdl-v10.md §13): the engine's walk from a channel's items to
// one integer value per frame, bounds-checked so that a short or malformed stream is an error
// instead of a read past its end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gb::mdl {

// Where a stream lives, for messages: file (or description) and the byte offset of item 0.
struct StreamOrigin {
  std::string file = "animation stream";
  int64_t byte_offset = 0;
  std::string field = "channel";
};

struct DecodedChannel {
  std::vector<int16_t> values; // one stored value per frame (before value + v * scale)
  size_t items_used = 0;       // items from the start the engine reads for those frames
};

// Decodes frames 0 .. frame_count-1 exactly as the engine's integer-frame lookup does,
// including its guard (a header with total < valid resets the frame to 0) and its reading of
// the header itself when valid == 0. Throws gb::Error (file, byte offset of the missing item)
// when the walk would leave `items`.
DecodedChannel decode_channel(std::span<const uint16_t> items, int frame_count,
                              const StreamOrigin& origin = {});

// decode_channel's values for frames 0 .. values.size()-1, written into `values` with nothing
// allocated and no message built: false when the stream does not cover the frames (then
// decode_channel with the stream's origin says where). For posing many streams.
bool decode_channel_into(std::span<const uint16_t> items, std::span<int16_t> values);

// DecodedChannel::items_used without the values: walks to the last frame only (the walk never
// moves back, so that frame's block is the furthest read) and checks it is readable.
size_t channel_items_used(std::span<const uint16_t> items, int frame_count,
                          const StreamOrigin& origin = {});

// channel_items_used of a stream given as its bytes where it lies (items in host order as
// the reader copies them, any alignment; an odd last byte is no item), or nullopt when the stream
// does not cover the frames (then channel_items_used with the stream's origin says where).
std::optional<size_t> try_channel_items_used(std::string_view stream_bytes, int frame_count);

// The stored value of one frame (same walk, one frame).
int16_t decode_channel_frame(std::span<const uint16_t> items, int frame,
                             const StreamOrigin& origin = {});

// Header item helpers: byte 0 = valid, byte 1 = total (little-endian item).
constexpr int anim_valid(uint16_t item) {
  return item & 0xFF;
}
constexpr int anim_total(uint16_t item) {
  return item >> 8;
}
constexpr uint16_t anim_header(int valid, int total) {
  return uint16_t((valid & 0xFF) | ((total & 0xFF) << 8));
}

} // namespace gb::mdl
