// EXR keyframes: what glint writes, read back channel by channel through
// OpenEXR itself; files written the way Fraktaler-3 and Kalles Fraktaler
// write them, read by glint; bad files refused.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <glint/color/palette.h>
#include <glint/color/srgb.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>
#include <glint/media/exr.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

namespace Imf = OPENEXR_IMF_NAMESPACE;
using escape::EscapeField;
using escape::never_escaped;

escape::EscapeParams small_view() {
  escape::EscapeParams params;
  params.width = 96;
  params.height = 64;
  params.max_iterations = 200;
  params.view = {"-0.75", "0.1", "1.5"};
  params.smooth = params.distance = params.phase = true;
  return params;
}

struct Written {
  EscapeField field;
  Image8 image;
  std::string path;
  std::string view_text;
};

Written write_small(const std::string& name) {
  const escape::EscapeParams params = small_view();
  auto field = escape::render_escape_time(params);
  EXPECT_TRUE(field) << field.error().message();
  auto palette = color::named_palette("fire", 256);
  auto image = escape::color_field8(*field, *palette, {});
  EXPECT_TRUE(image);
  Written w{std::move(*field), std::move(*image), scratch_path(name),
            escape::format_location({params.view, params.max_iterations})};
  Status s = media::write_escape_exr(w.path, w.field, w.image, w.view_text);
  EXPECT_TRUE(s) << s.error().message();
  return w;
}

template <class T>
std::vector<T> read_channel(Imf::InputFile& file, const char* name, Imf::PixelType type) {
  const Imath::Box2i window = file.header().dataWindow();
  const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
  std::vector<T> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  Imf::FrameBuffer frame;
  frame.insert(name, Imf::Slice::Make(type, values.data(), window));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  return values;
}

TEST(MediaExr, ChannelsAndAttributesAsKallesFraktalerAndFraktaler3NameThem) {
  const Written w = write_small("exr-channels.exr");
  Imf::InputFile file(w.path.c_str());
  const Imf::Header& header = file.header();
  std::vector<std::pair<std::string, Imf::PixelType>> channels;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
    channels.emplace_back(it.name(), it.channel().type);
  const std::vector<std::pair<std::string, Imf::PixelType>> expected = {
      {"B", Imf::HALF},   {"DEX", Imf::FLOAT}, {"DEY", Imf::FLOAT}, {"G", Imf::HALF},          {"N", Imf::UINT},
      {"NF", Imf::FLOAT}, {"R", Imf::HALF},    {"T", Imf::FLOAT},   {"glint.count", Imf::UINT}};
  EXPECT_EQ(channels, expected);  // OpenEXR lists them by name
  const auto* iterations = header.findTypedAttribute<Imf::IntAttribute>("Iterations");
  const auto* bias = header.findTypedAttribute<Imf::IntAttribute>("IterationsBias");
  ASSERT_NE(iterations, nullptr);
  ASSERT_NE(bias, nullptr);
  EXPECT_EQ(iterations->value(), 200);
  EXPECT_EQ(bias->value(), 1024);
  const auto* glint_text = header.findTypedAttribute<Imf::StringAttribute>("glint");
  const auto* kf_text = header.findTypedAttribute<Imf::StringAttribute>("KallesFraktaler2+");
  ASSERT_NE(glint_text, nullptr);
  ASSERT_NE(kf_text, nullptr);
  EXPECT_EQ(glint_text->value(), "Re: -0.75\nIm: 0.1\nZoom: 1.5\nIterations: 200\n");
  EXPECT_EQ(kf_text->value(), glint_text->value());
  EXPECT_EQ(header.dataWindow().max.x, 95);
  EXPECT_EQ(header.dataWindow().max.y, 63);
}

TEST(MediaExr, EveryChannelHoldsTheFieldAsTheToolsDefineIt) {
  const Written w = write_small("exr-values.exr");
  const EscapeField& f = w.field;
  Imf::InputFile file(w.path.c_str());
  const auto n = read_channel<std::uint32_t>(file, "N", Imf::UINT);
  const auto nf = read_channel<float>(file, "NF", Imf::FLOAT);
  const auto t = read_channel<float>(file, "T", Imf::FLOAT);
  const auto dex = read_channel<float>(file, "DEX", Imf::FLOAT);
  const auto dey = read_channel<float>(file, "DEY", Imf::FLOAT);
  const auto r = read_channel<half>(file, "R", Imf::HALF);
  const auto b = read_channel<half>(file, "B", Imf::HALF);
  const auto count = read_channel<std::uint32_t>(file, "glint.count", Imf::UINT);
  EXPECT_EQ(count, f.counts);
  std::size_t inside = 0, outside = 0, whole_is_count = 0;
  for (std::size_t i = 0; i < f.counts.size(); ++i) {
    EXPECT_EQ(static_cast<float>(r[i]),
              static_cast<float>(half(static_cast<float>(color::srgb_to_linear(w.image.samples[3 * i] / 255.0)))));
    EXPECT_EQ(static_cast<float>(b[i]),
              static_cast<float>(half(static_cast<float>(color::srgb_to_linear(w.image.samples[3 * i + 2] / 255.0)))));
    if (f.counts[i] == never_escaped) {
      ++inside;
      EXPECT_EQ(n[i], 0xffffffffu);
      EXPECT_EQ(nf[i], 0.0f);
      EXPECT_EQ(t[i], 0.0f);
      EXPECT_EQ(dex[i], 0.0f);
      EXPECT_EQ(dey[i], 0.0f);
      continue;
    }
    ++outside;
    ASSERT_EQ(n[i], static_cast<std::uint32_t>(std::floor(f.smooth[i])) + 1024u) << i;
    // N + NF - IterationsBias is glint's continuous count, exactly.
    EXPECT_EQ(static_cast<float>(static_cast<double>(n[i]) + nf[i] - 1024.0), f.smooth[i]) << i;
    EXPECT_GE(nf[i], 0.0f);
    EXPECT_LT(nf[i], 1.0f);
    if (n[i] - 1024u == f.counts[i]) ++whole_is_count;
    EXPECT_EQ(t[i], f.phase[i]);
    EXPECT_GE(t[i], 0.0f);
    EXPECT_LT(t[i], 1.0f);
    EXPECT_EQ(static_cast<float>(std::hypot(static_cast<double>(dex[i]), static_cast<double>(dey[i]))), f.distance[i])
        << i;
  }
  EXPECT_GT(inside, 500u);
  EXPECT_GT(outside, 3000u);
  // mu's whole part is the escape count for most pixels, not all (radius 2).
  EXPECT_GT(static_cast<double>(whole_is_count), 0.6 * static_cast<double>(outside));
  EXPECT_LT(whole_is_count, outside);
}

// T is arg z at the escape in turns, z iterated here from the pixel's c.
TEST(MediaExr, PhaseIsTheEscapedZsArgumentInTurns) {
  const Written w = write_small("exr-phase.exr");
  const escape::EscapeParams p = small_view();
  const double s = 4.0 / (1.5 * p.height);
  int checked = 0;
  for (int y = 0; y < p.height; y += 7) {
    for (int x = 0; x < p.width; x += 5) {
      const std::size_t i = static_cast<std::size_t>(y) * p.width + static_cast<std::size_t>(x);
      if (w.field.counts[i] == never_escaped) continue;
      const double cr = -0.75 + (x + 0.5 - p.width / 2.0) * s, ci = 0.1 + (p.height / 2.0 - y - 0.5) * s;
      double zr = cr, zi = ci;
      std::uint32_t n = 1;
      while (zr * zr + zi * zi <= 4) {
        const double t = zr * zr - zi * zi + cr;
        zi = 2 * zr * zi + ci;
        zr = t;
        ++n;
      }
      ASSERT_EQ(n, w.field.counts[i]);
      double turns = std::atan2(zi, zr) / (2 * std::numbers::pi);
      turns -= std::floor(turns);
      EXPECT_NEAR(w.field.phase[i], turns, 1e-6) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

// The directional estimate points away from the set: outward, for pixels
// well outside it, from the middle of the view.
TEST(MediaExr, DirectionalDistancePointsAwayFromTheSet) {
  escape::EscapeParams params;
  params.width = params.height = 64;
  params.view = {"0", "0", "0.5"};  // |c| up to 4
  params.smooth = params.distance = params.phase = true;
  auto field = escape::render_escape_time(params);
  ASSERT_TRUE(field);
  auto image = escape::color_field8(*field, *color::named_palette("grey", 256), {});
  const std::string path = scratch_path("exr-direction.exr");
  ASSERT_TRUE(media::write_escape_exr(path, *field, *image, ""));
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().findTypedAttribute<Imf::StringAttribute>("glint"), nullptr);
  const auto dex = read_channel<float>(file, "DEX", Imf::FLOAT);
  const auto dey = read_channel<float>(file, "DEY", Imf::FLOAT);
  int outward = 0, far = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double rx = x + 0.5 - 32, ry = y + 0.5 - 32;  // y down, as DEY
      if (std::hypot(rx, ry) < 20) continue;              // |c| > 2.5
      const std::size_t i = static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x);
      ++far;
      if (dex[i] * rx + dey[i] * ry > 0.7 * std::hypot(dex[i], dey[i]) * std::hypot(rx, ry)) ++outward;
    }
  }
  EXPECT_GT(far, 1000);
  EXPECT_GT(outward, far * 95 / 100);
}

TEST(MediaExr, GlintsReaderGivesBackTheField) {
  const Written w = write_small("exr-roundtrip.exr");
  auto read = media::read_escape_exr(w.path);
  ASSERT_TRUE(read) << read.error().message();
  EXPECT_EQ(read->field.width, 96);
  EXPECT_EQ(read->field.height, 64);
  EXPECT_EQ(read->field.max_iterations, 200u);
  EXPECT_EQ(read->bias, 1024);
  EXPECT_EQ(read->view_text, w.view_text);
  EXPECT_EQ(read->not_calculated, 0u);
  EXPECT_EQ(read->field.counts, w.field.counts);
  EXPECT_EQ(read->field.smooth, w.field.smooth);
  EXPECT_EQ(read->field.distance, w.field.distance);
  EXPECT_EQ(read->field.phase, w.field.phase);
}

// A file written as Fraktaler-3's image_raw::save_exr writes one: R G B
// HALF, N UINT (count + 1024, all ones unescaped), NF T DEX DEY FLOAT, the
// Fraktaler3 and KallesFraktaler2+ texts, Iterations and IterationsBias.
// With split, N0 and N1 as both tools write counts past 32 bits, and
// Iterations as a string.
struct ToolFile {
  std::vector<std::uint32_t> n0, n1;
  std::vector<float> nf, t, dex, dey;
  std::vector<half> rgb;
};

void write_tool_file(const std::string& path, int width, int height, ToolFile& f, bool split, bool iterations_as_text) {
  Imf::Header header(width, height);
  header.insert("Fraktaler3", Imf::StringAttribute("program = \"fraktaler-3\"\n"));
  header.insert("KallesFraktaler2+", Imf::StringAttribute("Re: -0.75\r\nIm: 0\r\nZoom: 1\r\nIterations: 100\r\n"));
  if (iterations_as_text)
    header.insert("Iterations", Imf::StringAttribute("100"));
  else
    header.insert("Iterations", Imf::IntAttribute(100));
  header.insert("IterationsBias", Imf::IntAttribute(1024));
  Imf::FrameBuffer frame;
  const std::size_t row = static_cast<std::size_t>(width);
  auto add = [&](const char* name, Imf::PixelType type, void* data, std::size_t stride) {
    header.channels().insert(name, Imf::Channel(type));
    frame.insert(name, Imf::Slice(type, static_cast<char*>(data), stride, stride * row));
  };
  f.rgb.assign(3 * row * static_cast<std::size_t>(height), half(0.25f));
  add("R", Imf::HALF, f.rgb.data(), 3 * sizeof(half));
  add("G", Imf::HALF, f.rgb.data() + 1, 3 * sizeof(half));
  add("B", Imf::HALF, f.rgb.data() + 2, 3 * sizeof(half));
  add(split ? "N0" : "N", Imf::UINT, f.n0.data(), 4);
  if (split) add("N1", Imf::UINT, f.n1.data(), 4);
  add("NF", Imf::FLOAT, f.nf.data(), 4);
  add("T", Imf::FLOAT, f.t.data(), 4);
  add("DEX", Imf::FLOAT, f.dex.data(), 4);
  add("DEY", Imf::FLOAT, f.dey.data(), 4);
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(height);
}

ToolFile tool_pixels() {
  // Pixels: escaped at 5 (NF 0.25), unescaped, escaped at 99 (NF 0.75), not calculated.
  ToolFile f;
  f.n0 = {1024 + 5, 0xffffffffu, 1024 + 99, 0};
  f.n1 = {0, 0xffffffffu, 0, 0};
  f.nf = {0.25f, 0, 0.75f, 0};
  f.t = {0.5f, 0, 0.125f, 0};
  f.dex = {3, 0, -0.6f, 0};
  f.dey = {4, 0, 0.8f, 0};
  return f;
}

TEST(MediaExr, ReadsFraktaler3sFiles) {
  ToolFile f = tool_pixels();
  const std::string path = scratch_path("exr-f3.exr");
  write_tool_file(path, 2, 2, f, false, false);
  auto read = media::read_escape_exr(path);
  ASSERT_TRUE(read) << read.error().message();
  const EscapeField& field = read->field;
  EXPECT_EQ(field.counts, (std::vector<std::uint32_t>{5, never_escaped, 99, never_escaped}));
  EXPECT_EQ(field.smooth, (std::vector<float>{5.25f, 0, 99.75f, 0}));
  EXPECT_EQ(field.distance, (std::vector<float>{5, 0, 1, 0}));
  EXPECT_EQ(field.phase, (std::vector<float>{0.5f, 0, 0.125f, 0}));
  EXPECT_EQ(field.max_iterations, 100u);
  EXPECT_EQ(read->not_calculated, 1u);
  EXPECT_EQ(read->view_text, "Re: -0.75\r\nIm: 0\r\nZoom: 1\r\nIterations: 100\r\n");
}

TEST(MediaExr, ReadsSplitCountsAndTextIterations) {
  ToolFile f = tool_pixels();
  const std::string path = scratch_path("exr-kf-split.exr");
  write_tool_file(path, 2, 2, f, true, true);
  auto read = media::read_escape_exr(path);
  ASSERT_TRUE(read) << read.error().message();
  EXPECT_EQ(read->field.counts, (std::vector<std::uint32_t>{5, never_escaped, 99, never_escaped}));
  EXPECT_EQ(read->field.max_iterations, 100u);

  f.n1[2] = 1;  // 2^32 + 99 iterations: beyond glint's counts
  write_tool_file(path, 2, 2, f, true, true);
  auto refused = media::read_escape_exr(path);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message().find("beyond glint's 32-bit counts"), std::string::npos)
      << refused.error().message();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string refusal(const std::string& path, std::size_t max_pixels = escape::max_image_pixels) {
  auto read = media::read_escape_exr(path, max_pixels);
  return read ? "" : read.error().message();
}

TEST(MediaExr, RefusesBadFiles) {
  const Written w = write_small("exr-good.exr");
  const std::string bytes = read_bytes(w.path);

  const std::string text = scratch_path("exr-not.exr");
  write_bytes(text, "Re: 0\nIm: 0\n");
  EXPECT_NE(refusal(text).find("not a readable EXR file"), std::string::npos) << refusal(text);
  EXPECT_NE(refusal(scratch_path("exr-absent.exr")).find("exr-absent.exr"), std::string::npos);

  const std::string truncated = scratch_path("exr-truncated.exr");
  write_bytes(truncated, bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(refusal(truncated).find("truncated"), std::string::npos) << refusal(truncated);
  write_bytes(truncated, bytes.substr(0, 200));  // inside the header
  EXPECT_NE(refusal(truncated), "");

  // No counts: an ordinary RGB image.
  ToolFile f = tool_pixels();
  const std::string rgb_only = scratch_path("exr-rgb.exr");
  {
    Imf::Header header(2, 2);
    header.channels().insert("R", Imf::Channel(Imf::HALF));
    Imf::FrameBuffer frame;
    f.rgb.assign(4, half(1.0f));
    frame.insert("R", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(f.rgb.data()), sizeof(half), 2 * sizeof(half)));
    Imf::OutputFile out(rgb_only.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(2);
  }
  EXPECT_NE(refusal(rgb_only).find("expected a UINT channel N"), std::string::npos) << refusal(rgb_only);

  // A header claiming 100000 x 100000 pixels: refused before any pixel memory.
  std::string huge = bytes;
  const std::string key = std::string("dataWindow") + '\0' + "box2i" + '\0';
  const std::size_t at = huge.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::int32_t big = 99999;
  huge.replace(at + key.size() + 4 + 8, 4, reinterpret_cast<const char*>(&big), 4);
  huge.replace(at + key.size() + 4 + 12, 4, reinterpret_cast<const char*>(&big), 4);
  const std::string huge_path = scratch_path("exr-huge.exr");
  write_bytes(huge_path, huge);
  EXPECT_NE(refusal(huge_path).find("100000x100000"), std::string::npos) << refusal(huge_path);
  EXPECT_NE(refusal(w.path, 1000).find("more than 1000 pixels"), std::string::npos) << refusal(w.path, 1000);
}

}  // namespace
}  // namespace glint::test
