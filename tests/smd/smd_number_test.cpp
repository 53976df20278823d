// The fast decimal path of the SMD scanner must give exactly what std::from_chars gives.
#include "importers/smd/smd_lexer.h"

#include <bit>
#include <charconv>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <string>

namespace gb {
namespace {

float via_from_chars(const std::string& text) {
  float value = 0.0f;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

TEST(SmdNumbers, FastPathIsBitIdenticalToFromChars) {
  std::mt19937 random(12345);
  int fast = 0;
  for (int i = 0; i < 200000; ++i) {
    // Mantissas up to 2^24 and a bit beyond, 0..9 decimals, both signs.
    const uint32_t mantissa = random() % (1u << 25);
    const int decimals = int(random() % 10);
    std::string digits = std::to_string(mantissa);
    if (int(digits.size()) <= decimals) digits.insert(0, size_t(decimals) - digits.size() + 1, '0');
    std::string text = digits.substr(0, digits.size() - size_t(decimals));
    if (decimals > 0) text += "." + digits.substr(digits.size() - size_t(decimals));
    if (random() % 2) text.insert(0, "-");
    float value = 0.0f;
    const char* p = text.data();
    if (!smd::parse_plain_decimal(p, text.data() + text.size(), value)) continue;
    ++fast;
    ASSERT_EQ(p, text.data() + text.size()) << text;
    ASSERT_EQ(std::bit_cast<uint32_t>(value), std::bit_cast<uint32_t>(via_from_chars(text)))
        << text;
  }
  EXPECT_GT(fast, 50000); // about 45% of these take the fast path
}

TEST(SmdNumbers, FastPathDeclinesWhatItCannotRoundExactly) {
  for (const char* text :
       {"16777217", "1234567890", "1e5", "0.00000000001", "-", ".", "1.5x", "inf", "nan"}) {
    float value = 0.0f;
    const char* p = text;
    EXPECT_FALSE(smd::parse_plain_decimal(p, text + std::char_traits<char>::length(text), value))
        << text;
    EXPECT_EQ(p, text);
  }
  float value = 1.0f;
  const char* text = "-0.000000 7";
  const char* p = text;
  ASSERT_TRUE(smd::parse_plain_decimal(p, text + 11, value));
  EXPECT_EQ(std::bit_cast<uint32_t>(value), std::bit_cast<uint32_t>(-0.0f));
  EXPECT_EQ(p, text + 9);
}

} // namespace
} // namespace gb
