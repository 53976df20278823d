// The run-length encoder against hand-worked examples of studiomdl-behaviour.md §10.12.
#include "exporters/mdl/anim_rle.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace gb::compile {
namespace {

uint16_t header(int valid, int total) {
  return uint16_t(valid | (total << 8));
}
uint16_t value(int v) {
  return uint16_t(int16_t(v));
}

std::vector<uint16_t> encode(const std::vector<int16_t>& values) {
  return encode_anim_channel(values);
}

// The engine's reading of a stream, frame by frame (mdl-v10.md §13.2, integer frames).
std::vector<int16_t> decode(const std::vector<uint16_t>& items, int frames) {
  std::vector<int16_t> out;
  size_t pos = 0;
  while (int(out.size()) < frames && pos < items.size()) {
    const int valid = items[pos] & 0xFF, total = items[pos] >> 8;
    for (int i = 0; i < total; ++i)
      out.push_back(int16_t(items[pos + 1 + size_t(std::min(i, valid - 1))]));
    pos += size_t(valid) + 1;
  }
  return out;
}

TEST(AnimRle, SingleFrame) {
  EXPECT_EQ(encode({5}), (std::vector<uint16_t>{header(1, 1), 5}));
}

TEST(AnimRle, AllZeroChannelIsOmitted) {
  EXPECT_TRUE(encode({0}).empty());
  EXPECT_TRUE(encode({0, 0, 0, 0}).empty());
  EXPECT_TRUE(encode(std::vector<int16_t>(255, 0)).empty());
}

TEST(AnimRle, ConstantNonZeroIsOneRepeatBlock) {
  EXPECT_EQ(encode({7, 7, 7}), (std::vector<uint16_t>{header(1, 3), 7}));
}

TEST(AnimRle, RunOfThreeIsCompressed) {
  EXPECT_EQ(encode({1, 2, 3, 3, 3, 4}),
            (std::vector<uint16_t>{header(3, 5), 1, 2, 3, header(1, 1), 4}));
  EXPECT_EQ(encode({1, 1, 1, 2}), (std::vector<uint16_t>{header(1, 3), 1, header(1, 1), 2}));
}

TEST(AnimRle, PairsAreStoredExplicitly) {
  EXPECT_EQ(encode({1, 1, 2}), (std::vector<uint16_t>{header(3, 3), 1, 1, 2}));
  EXPECT_EQ(encode({4, 1, 1, 2}), (std::vector<uint16_t>{header(4, 4), 4, 1, 1, 2}));
}

TEST(AnimRle, PairAtTheEndBecomesOneFrameTail) {
  EXPECT_EQ(encode({2, 1, 1}), (std::vector<uint16_t>{header(2, 3), 2, 1}));
  EXPECT_EQ(encode({3, 3}), (std::vector<uint16_t>{header(1, 2), 3}));
  EXPECT_EQ(encode({1, 1, 2, 2}), (std::vector<uint16_t>{header(3, 4), 1, 1, 2}));
}

TEST(AnimRle, NegativeValuesKeepTheirBits) {
  EXPECT_EQ(encode({-1, -32768}), (std::vector<uint16_t>{header(2, 2), 0xFFFF, 0x8000}));
}

TEST(AnimRle, BlockCoversAtMost255Frames) {
  EXPECT_EQ(encode(std::vector<int16_t>(300, 0)),
            (std::vector<uint16_t>{header(1, 255), 0, header(1, 45), 0}));
  EXPECT_EQ(encode(std::vector<int16_t>(256, 7)),
            (std::vector<uint16_t>{header(1, 255), 7, header(1, 1), 7}));
  std::vector<int16_t> ramp(256);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = int16_t(i);
  const std::vector<uint16_t> items = encode(ramp);
  ASSERT_EQ(items.size(), 256u + 2u);
  EXPECT_EQ(items[0], header(255, 255));
  EXPECT_EQ(items[256], header(1, 1));
  EXPECT_EQ(items[257], value(255));
}

TEST(AnimRle, DecodesBackToTheValues) {
  std::mt19937 random(1234);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<int16_t> values(size_t(1 + random() % 600));
    for (int16_t& v : values) v = int16_t(int(random() % 4) - 1); // many runs and pairs
    const std::vector<uint16_t> items = encode(values);
    if (items.empty()) {
      EXPECT_EQ(values, std::vector<int16_t>(values.size(), 0));
      continue;
    }
    EXPECT_EQ(decode(items, int(values.size())), values) << "trial " << trial;
  }
}

} // namespace
} // namespace gb::compile
