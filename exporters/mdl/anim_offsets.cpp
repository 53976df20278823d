#include "exporters/mdl/anim_offsets.h"

#include "formats/mdl/mdl_layout.h"

#include <algorithm>

namespace gb::compile {
namespace {

const std::vector<uint16_t>& stream_of(const compiled::Sequence& s, const StreamSlot& slot) {
  return s.blends[slot.blend][slot.bone].channels[size_t(slot.channel)];
}

std::vector<StreamSlot> valve_order(const compiled::Sequence& sequence, size_t bones) {
  std::vector<StreamSlot> order;
  for (size_t b = 0; b < sequence.blends.size(); ++b)
    for (size_t bone = 0; bone < bones && bone < sequence.blends[b].size(); ++bone)
      for (int c = 0; c < 6; ++c)
        if (!sequence.blends[b][bone].channels[size_t(c)].empty()) order.push_back({b, bone, c});
  return order;
}

// The entries (blends x bones mstudioanim_t) come first, then the streams in `order`.
size_t largest_offset(const compiled::Sequence& sequence, size_t bones,
                      const std::vector<StreamSlot>& order) {
  const size_t entries = sequence.blends.size() * bones * sizeof(mdl::Anim);
  size_t data = 0, largest = 0;
  for (const StreamSlot& slot : order) {
    const size_t entry = (slot.blend * bones + slot.bone) * sizeof(mdl::Anim);
    largest = std::max(largest, entries - entry + data);
    data += stream_of(sequence, slot).size() * sizeof(uint16_t);
  }
  return largest;
}

} // namespace

std::vector<StreamSlot> channel_stream_order(const compiled::Sequence& sequence, size_t bones) {
  std::vector<StreamSlot> order = valve_order(sequence, bones);
  if (largest_offset(sequence, bones, order) <= kMaxChannelOffset) return order;
  std::stable_sort(order.begin(), order.end(), [&](const StreamSlot& a, const StreamSlot& b) {
    return stream_of(sequence, a).size() < stream_of(sequence, b).size();
  });
  return order;
}

size_t largest_channel_offset(const compiled::Sequence& sequence, size_t bones) {
  return largest_offset(sequence, bones, channel_stream_order(sequence, bones));
}

size_t channel_stream_bytes(const compiled::Sequence& sequence) {
  size_t bytes = 0;
  for (const auto& blend : sequence.blends)
    for (const auto& bone : blend)
      for (const auto& channel : bone.channels) bytes += channel.size() * sizeof(uint16_t);
  return bytes;
}

} // namespace gb::compile
