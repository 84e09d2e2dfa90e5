#include <glint/color/palette.h>

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include <glint/color/spectrum.h>
#include <glint/color/srgb.h>

namespace glint::color {
namespace {

TEST(Palette, MakePaletteSpacesKeysEvenlyFromFirstToLastEntry) {
  const std::array<glm::vec3, 3> keys{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)};
  const Palette table = make_palette(keys, 5);
  ASSERT_EQ(table.size(), 5u);
  EXPECT_EQ(table[0], keys[0]);
  EXPECT_EQ(table[2], keys[1]);  // the middle key sits exactly half-way
  EXPECT_EQ(table[4], keys[2]);
  EXPECT_FLOAT_EQ(table[1].x, 0.5f);
  EXPECT_FLOAT_EQ(table[3].y, 0.5f);
  EXPECT_FLOAT_EQ(table[3].x, 1.0f);
}

TEST(Palette, SampleInterpolatesBetweenEntriesAndClamps) {
  const Palette table({glm::vec3(0.0f), glm::vec3(1.0f, 0.5f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)});
  EXPECT_EQ(table.sample(0.0), table[0]);
  EXPECT_EQ(table.sample(1.0), table[2]);
  EXPECT_EQ(table.sample(-3.0), table[0]);
  EXPECT_EQ(table.sample(7.0), table[2]);
  EXPECT_EQ(table.sample(std::nan("")), table[0]);
  const glm::vec3 quarter = table.sample(0.25);  // half-way between entries 0 and 1
  EXPECT_FLOAT_EQ(quarter.x, 0.5f);
  EXPECT_FLOAT_EQ(quarter.y, 0.25f);
  const glm::vec3 three_quarters = table.sample(0.75);
  EXPECT_FLOAT_EQ(three_quarters.x, 0.5f);
  EXPECT_FLOAT_EQ(three_quarters.z, 0.5f);
}

TEST(Palette, DegenerateInputsGiveAUsableTable) {
  EXPECT_EQ(Palette({}).size(), 1u);
  EXPECT_EQ(make_palette({}, 4).size(), 4u);
  const std::array<glm::vec3, 2> keys{glm::vec3(0.2f), glm::vec3(0.8f)};
  const Palette one = make_palette(keys, 0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], keys[0]);
  EXPECT_EQ(one.sample(0.5), keys[0]);
}

TEST(Palette, NamedPalettesHaveTheRequestedSizeAndStayInRange) {
  const std::vector<std::string> names = palette_names();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(names.front(), "fire");
  for (const std::string& name : names) {
    for (std::size_t size : {std::size_t{1}, std::size_t{2}, std::size_t{256}, std::size_t{1000}}) {
      const Result<Palette> table = named_palette(name, size);
      ASSERT_TRUE(table.ok()) << name;
      EXPECT_EQ(table->size(), size) << name;
      for (const glm::vec3& entry : table->entries()) {
        for (int i = 0; i < 3; ++i) {
          EXPECT_GE(entry[i], 0.0f) << name;
          EXPECT_LE(entry[i], 1.0f) << name;
        }
      }
    }
  }
}

TEST(Palette, FireRunsFromBlackThroughRedsAndOranges) {
  const Palette fire = *named_palette("fire");
  EXPECT_EQ(fire[0], glm::vec3(0.0f));
  // Every entry after black is warm: red at least green, green at least blue.
  for (std::size_t i = 1; i < fire.size(); ++i) {
    EXPECT_GE(fire[i].x, fire[i].y) << i;
    EXPECT_GE(fire[i].y, fire[i].z) << i;
  }
  // Luminance rises monotonically, as an escape-time image expects.
  for (std::size_t i = 1; i < fire.size(); ++i) {
    const auto luminance = [](const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; };
    EXPECT_GT(luminance(fire[i]), luminance(fire[i - 1])) << i;
  }
}

TEST(Palette, GreyIsEvenInSrgb) {
  const Palette grey = *named_palette("grey", 256);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const std::array<std::uint8_t, 3> pixel = linear_to_srgb8(grey[i]);
    EXPECT_EQ(pixel[0], i);
    EXPECT_EQ(pixel[1], i);
    EXPECT_EQ(pixel[2], i);
  }
}

TEST(Palette, RainbowFollowsTheSpectrum) {
  const Palette rainbow = *named_palette("rainbow", 301);  // one entry per nm, 400..700
  for (double nm : {400.0, 470.0, 550.0, 580.0, 650.0, 700.0}) {
    const glm::dvec3 expected = wavelength_to_color(nm)->linear;
    const glm::vec3& entry = rainbow[static_cast<std::size_t>(nm - 400.0)];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(entry[i], expected[i], 1e-6) << nm;
  }
  // Red end is red, violet end is blue-dominated.
  EXPECT_GT(rainbow[300].x, rainbow[300].y);
  EXPECT_GT(rainbow[0].z, rainbow[0].y);
}

TEST(Palette, ClassicIsBlueWhiteOrange) {
  const Palette classic = *named_palette("classic", 5);  // exactly the five keys
  EXPECT_GT(classic[1].z, classic[1].x);                 // blue
  EXPECT_GT(classic[2].x, 0.8f);                         // near white
  EXPECT_GT(classic[2].z, 0.8f);
  EXPECT_GT(classic[3].x, classic[3].z);                         // orange
  EXPECT_LT(classic[4].x + classic[4].y + classic[4].z, 0.01f);  // black
}

TEST(Palette, BadNamesAndSizesAreErrors) {
  const Result<Palette> unknown = named_palette("plaid");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().what.find("plaid"), std::string::npos);
  EXPECT_NE(unknown.error().what.find("fire"), std::string::npos);
  EXPECT_FALSE(named_palette("fire", 0).ok());
  EXPECT_FALSE(named_palette("fire", max_palette_size + 1).ok());
  EXPECT_TRUE(named_palette("fire", max_palette_size).ok());
}

}  // namespace
}  // namespace glint::color
