// Quoting input in messages, and the shared grammars: WxH sizes, extensions.
#include <gtest/gtest.h>

#include <string>

#include <glint/core/text.h>

namespace glint {
namespace {

TEST(QuotedExcerpt, EscapesControlCharactersAndBytesThatAreNotUtf8) {
  EXPECT_EQ(quoted_excerpt("plain text, 1.5"), "plain text, 1.5");
  EXPECT_EQ(quoted_excerpt("a\nglint: forged"), "a\\x0Aglint: forged");
  EXPECT_EQ(quoted_excerpt("\x1b[31mred\x7f"), "\\x1B[31mred\\x7F");
  EXPECT_EQ(quoted_excerpt(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(quoted_excerpt("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82");
  // A stray continuation byte, an overlong '/', a surrogate, and CSI as a C1 control.
  EXPECT_EQ(quoted_excerpt("\x80 \xc0\xaf \xed\xa0\x80 \xc2\x9b"), "\\x80 \\xC0\\xAF \\xED\\xA0\\x80 \\xC2\\x9B");
  EXPECT_EQ(quoted_excerpt("truncated \xe2\x82"), "truncated \\xE2\\x82");
}

TEST(QuotedExcerpt, CutsLongTextByCharacters) {
  EXPECT_EQ(quoted_excerpt(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(quoted_excerpt(std::string(81, 'a')), std::string(80, 'a') + "...");
  EXPECT_EQ(quoted_excerpt(std::string(60'000'000, 'b'), 10), "bbbbbbbbbb...");
  EXPECT_EQ(quoted_excerpt("\xc3\xa9\xc3\xa9\xc3\xa9", 2), "\xc3\xa9\xc3\xa9...");
  EXPECT_EQ(quoted_excerpt("\n\n\n", 2), "\\x0A\\x0A...");
}

TEST(Utf8Bom, OnlyALeadingMarkIsRemoved) {
  EXPECT_EQ(without_utf8_bom("\xef\xbb\xbf"
                             "0,1\n"),
            "0,1\n");
  EXPECT_EQ(without_utf8_bom("0,1\n"), "0,1\n");
  EXPECT_EQ(without_utf8_bom("0\xef\xbb\xbf"), "0\xef\xbb\xbf");
  EXPECT_EQ(without_utf8_bom("\xef\xbb"), "\xef\xbb");
}

TEST(FileExtension, LowerCaseWithItsDot) {
  EXPECT_EQ(file_extension("model.OBJ"), ".obj");
  EXPECT_EQ(file_extension("dir.v2/heights.Png"), ".png");
  EXPECT_EQ(file_extension("dir.v2/README"), "");
  EXPECT_EQ(file_extension(".hidden"), "");
  EXPECT_EQ(file_extension("archive.tar.GZ"), ".gz");
}

TEST(ImageSizeText, ParsesWidthByHeight) {
  auto size = parse_image_size("640x480", 16384);
  ASSERT_TRUE(size) << size.error().message();
  EXPECT_EQ(size->width, 640);
  EXPECT_EQ(size->height, 480);
  size = parse_image_size("0000064x48", 16384);  // leading zeros are not a larger number
  ASSERT_TRUE(size) << size.error().message();
  EXPECT_EQ(size->width, 64);
  size = parse_image_size("16384X1", 16384);
  ASSERT_TRUE(size) << size.error().message();
  EXPECT_EQ(size->height, 1);
}

TEST(ImageSizeText, EachRefusalSaysItsCause) {
  auto what = [](const std::string& text) {
    auto size = parse_image_size(text, 16384);
    return size ? std::string("accepted") : size.error().message();
  };
  EXPECT_EQ(what(""), "expected WIDTHxHEIGHT such as 640x480, got \"\"");
  EXPECT_EQ(what("64by48"), "expected WIDTHxHEIGHT such as 640x480, got \"64by48\"");
  EXPECT_EQ(what("-64x48"), "expected WIDTHxHEIGHT such as 640x480, got \"-64x48\"");
  EXPECT_EQ(what("64x"), "expected WIDTHxHEIGHT such as 640x480, got \"64x\"");
  EXPECT_EQ(what("64x48\n"), "expected WIDTHxHEIGHT such as 640x480, got \"64x48\\x0A\"");
  EXPECT_EQ(what("0x48"), "0x48 has a side of 0 pixels; each side must be 1 or more");
  EXPECT_EQ(what("16385x48"), "16385x48 is over the limit of 16384 pixels per side");
  EXPECT_EQ(what("99999999999999999999999x1"), "99999999999999999999999x1 is over the limit of 16384 pixels per side");
}

}  // namespace
}  // namespace glint
