#include "frontend/percent_encoding.h"

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

TEST(PercentEncodingTest, EncodesSpacesPercentAndControlCharacters) {
  EXPECT_EQ(PercentEncode("PASTA & RICE"), "PASTA%20&%20RICE");
  EXPECT_EQ(PercentEncode("50%"), "50%25");
  EXPECT_EQ(PercentEncode("a\tb\n"), "a%09b%0A");
  EXPECT_EQ(PercentEncode("TEA"), "TEA");
}

TEST(PercentEncodingTest, DecodeInvertsEncode) {
  for (const std::string text : {"", "CEREAL", "Aisle 3 %off", "caf\xC3\xA9 au lait", "%%%"}) {
    const auto decoded = PercentDecode(PercentEncode(text));
    ASSERT_TRUE(decoded.has_value()) << text;
    EXPECT_EQ(*decoded, text);
  }
}

TEST(PercentEncodingTest, RejectsBrokenEscapes) {
  EXPECT_FALSE(PercentDecode("ab%2").has_value());
  EXPECT_FALSE(PercentDecode("ab%").has_value());
  EXPECT_FALSE(PercentDecode("%zz").has_value());
  EXPECT_EQ(PercentDecode("%41%62"), std::optional<std::string>("Ab"));
}

}  // namespace
}  // namespace contextslam::frontend
