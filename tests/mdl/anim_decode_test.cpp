// The RLE decoder on hand-made streams whose expected values follow from mdl-v10.md §13.2.
#include "core/error.h"
#include "formats/mdl/anim_decode.h"

#include <gtest/gtest.h>

namespace {

using gb::mdl::anim_header;
using gb::mdl::decode_channel;
using Items = std::vector<uint16_t>;

uint16_t v(int16_t value) {
  return uint16_t(value);
}

TEST(AnimDecode, BlocksWithRepeatTails) {
  // Block 1: 3 stored values over 5 frames (last repeated), block 2: 2 values over 2 frames.
  const Items items{anim_header(3, 5), v(10), v(-20), v(30), anim_header(2, 2), v(40), v(50)};
  const auto decoded = decode_channel(items, 7);
  EXPECT_EQ(decoded.values, (std::vector<int16_t>{10, -20, 30, 30, 30, 40, 50}));
  EXPECT_EQ(decoded.items_used, 7u);
  for (int f = 0; f < 7; ++f)
    EXPECT_EQ(gb::mdl::decode_channel_frame(items, f), decoded.values[size_t(f)]) << f;
  // Fewer frames: the whole block the last frame falls in still counts as used.
  EXPECT_EQ(decode_channel(items, 2).items_used, 4u);
  EXPECT_EQ(gb::mdl::channel_items_used(items, 7), 7u);
  EXPECT_EQ(gb::mdl::channel_items_used(items, 2), 4u);
}

TEST(AnimDecode, StreamThatRunsOutIsAnErrorNamingTheByte) {
  const Items items{anim_header(2, 3), v(1), v(2)}; // covers 3 frames only
  const gb::mdl::StreamOrigin origin{"x.mdl", 100, "bone 0 channel 3"};
  try {
    decode_channel(items, 5, origin);
    FAIL() << "expected an error";
  } catch (const gb::Error& e) {
    // Frame 3 needs the next header, item 3 = byte 100 + 6.
    EXPECT_NE(std::string(e.what()).find("x.mdl: byte 106"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bone 0 channel 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(gb::mdl::channel_items_used(items, 4, origin), gb::Error);
  EXPECT_THROW(decode_channel(Items{}, 1), gb::Error);
  EXPECT_THROW(decode_channel(items, -1), gb::Error);
  // A stored-value read past the end: 4 values announced, 1 present.
  EXPECT_THROW(decode_channel(Items{anim_header(4, 4), v(1)}, 3), gb::Error);
}

TEST(AnimDecode, ZeroTotalHeadersCannotLoopForever) {
  EXPECT_THROW(decode_channel(Items{anim_header(0, 0), anim_header(0, 0)}, 1), gb::Error);
}

TEST(AnimDecode, GuardResetsTheFrameWhenTotalIsBelowValid) {
  // Second header has total 2 < valid 5: the engine sets k = 0 there, so every later frame
  // reads that block's first value (8). Without the guard frame 2 would read 9 and frame 3
  // would run off the stream.
  const Items items{anim_header(1, 1), v(7), anim_header(5, 2), v(8), v(9), v(10), v(11), v(12)};
  const auto decoded = decode_channel(items, 4);
  EXPECT_EQ(decoded.values, (std::vector<int16_t>{7, 8, 8, 8}));
  EXPECT_EQ(gb::mdl::decode_channel_frame(items, 3), 8);
  EXPECT_EQ(decoded.items_used, items.size());
}

TEST(AnimDecode, GuardAppliesToTheFirstHeaderToo) {
  // total 2 < valid 3 on the first header: k = 0 for every frame. Without the guard frame 2
  // would skip the block and run off the stream.
  const Items items{anim_header(3, 2), v(5), v(6), v(7)};
  EXPECT_EQ(decode_channel(items, 3).values, (std::vector<int16_t>{5, 5, 5}));
  EXPECT_EQ(gb::mdl::decode_channel_frame(items, 2), 5);
  EXPECT_EQ(gb::mdl::channel_items_used(items, 3), 4u);
}

TEST(AnimDecode, ValidZeroReadsTheHeaderItselfAsTheEngineDoes) {
  const Items items{anim_header(0, 3)};
  EXPECT_EQ(decode_channel(items, 3).values, (std::vector<int16_t>{0x0300, 0x0300, 0x0300}));
}

} // namespace
