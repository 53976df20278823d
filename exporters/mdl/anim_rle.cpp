#include "exporters/mdl/anim_rle.h"

namespace gb::compile {
namespace {

constexpr int kMaxBlockFrames = 255; // `total` is one byte

// The block being filled: where its header item sits and its two counters.
struct Block {
  size_t header = 0;
  int valid = 0;
  int total = 0;
};

void write_header(std::vector<uint16_t>& items, const Block& block) {
  items[block.header] = uint16_t((block.valid & 0xFF) | ((block.total & 0xFF) << 8));
}

Block open_block(std::vector<uint16_t>& items) {
  Block block;
  block.header = items.size();
  items.push_back(0);
  return block;
}

void start_new_block(std::vector<uint16_t>& items, Block& block) {
  write_header(items, block);
  block = open_block(items);
}

void store_value(std::vector<uint16_t>& items, Block& block, int16_t value) {
  items.push_back(uint16_t(value));
  ++block.valid;
}

// studiomdl's test for "this frame must be stored explicitly": it differs from the previous
// frame, or the block has no repeat tail yet and the frame starts a change (so that pairs stay
// explicit instead of becoming a one-frame tail; only a pair at the very end becomes a tail).
bool needs_explicit_value(std::span<const int16_t> values, size_t m, const Block& block) {
  if (values[m] != values[m - 1]) return true;
  const bool no_tail = block.valid == block.total;
  const bool last = m + 1 == values.size();
  return no_tail && !last && values[m] != values[m + 1];
}

bool is_single_zero_block(const std::vector<uint16_t>& items) {
  return items.size() == 2 && items[1] == 0;
}

} // namespace

std::vector<uint16_t> encode_anim_channel(std::span<const int16_t> values) {
  std::vector<uint16_t> items;
  if (values.empty()) return items;
  Block block = open_block(items);
  store_value(items, block, values[0]);
  block.total = 1;
  for (size_t m = 1; m < values.size(); ++m) {
    if (block.total >= kMaxBlockFrames) {
      start_new_block(items, block);
      store_value(items, block, values[m]);
    } else if (needs_explicit_value(values, m, block)) {
      if (block.valid != block.total) start_new_block(items, block);
      store_value(items, block, values[m]);
    }
    ++block.total;
  }
  write_header(items, block);
  if (is_single_zero_block(items)) items.clear();
  return items;
}

} // namespace gb::compile
