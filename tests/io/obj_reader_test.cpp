// OBJ reader: one small file per edge case, with the numbers it must give.

#include <glint/io/obj.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>

#include <fast_float/fast_float.h>
#include <gtest/gtest.h>

#include "support/image_compare.h"

namespace glint::io {
namespace {

std::string data_path(const std::string& name) { return test::source_dir() + "/tests/io/data/" + name; }

ObjModel parse(const std::string& text, ObjOptions options = {}) {
  Result<ObjModel> model = parse_obj(text, "model.obj", options);
  EXPECT_TRUE(model.ok()) << (model.ok() ? "" : model.error().message());
  return model.ok() ? std::move(model).value() : ObjModel{};
}

std::string parse_error(const std::string& text, ObjOptions options = {}) {
  Result<ObjModel> model = parse_obj(text, "model.obj", options);
  return model.ok() ? std::string("(no error)") : model.error().message();
}

TEST(ObjReader, CoordinatesHaveFastFloatsBitsExactly) {
  // Short decimals take the reader's own path, the rest fast_float's: both
  // must give fast_float's bits. Tokens around the short path's limits
  // (2^24 = 16777216 as the digits, 10 fraction digits), then random ones.
  std::vector<std::string> tokens = {"0",
                                     "-0",
                                     "-0.000000",
                                     ".5",
                                     "-.5",
                                     "5.",
                                     "+1.25",
                                     "16777216",
                                     "16777217",
                                     "16.777216",
                                     "16.777217",
                                     "-1677.7215",
                                     "0.0000000001",
                                     "0.00000000001",
                                     "1234567.8",
                                     "0.1",
                                     "0.3",
                                     "0.7",
                                     "3.4028235e38",
                                     "1e-05",
                                     "007.500",
                                     "123456789012",
                                     "1.23456789012",
                                     "9999999",
                                     "0.9999999",
                                     "8388608.5",
                                     "8388609.5",
                                     "0.33333334",
                                     "2.7182818",
                                     "1E3",
                                     "-2.5e-3"};
  std::mt19937 random(20261213);
  for (int i = 0; i < 60000; ++i) {
    const int whole_digits = static_cast<int>(random() % 9), fraction_digits = static_cast<int>(random() % 12);
    std::string token = random() % 2 ? "-" : "";
    for (int d = 0; d < whole_digits; ++d) token += static_cast<char>('0' + random() % 10);
    if (fraction_digits > 0 || whole_digits == 0) token += '.';
    for (int d = 0; d < std::max(fraction_digits, whole_digits == 0 ? 1 : 0); ++d) {
      token += static_cast<char>('0' + random() % 10);
    }
    tokens.push_back(token);
  }
  while (tokens.size() % 3 != 0) tokens.push_back("1");
  std::string text;
  for (std::size_t i = 0; i < tokens.size(); i += 3)
    text += "v " + tokens[i] + " " + tokens[i + 1] + " " + tokens[i + 2] + "\n";
  const ObjModel m = parse(text);
  ASSERT_EQ(m.positions.size(), tokens.size() / 3);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& token = tokens[i];
    const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
    float expected = 0.0f;
    const fast_float::from_chars_result result = fast_float::from_chars(begin, token.data() + token.size(), expected);
    ASSERT_EQ(result.ptr, token.data() + token.size()) << token;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(m.positions[i / 3][static_cast<int>(i % 3)]),
              std::bit_cast<std::uint32_t>(expected))
        << token;
  }
}

TEST(ObjReader, VerticesWithWeightAndColors) {
  const ObjModel m = parse("v 1 2 3\nv 4 5 6 0.5\nv 7 8 9 0.25 0.5 0.75\n");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], glm::vec3(7, 8, 9));
  ASSERT_EQ(m.weights.size(), 3u);
  EXPECT_EQ(m.weights[0], 1.0f);
  EXPECT_EQ(m.weights[1], 0.5f);
  EXPECT_EQ(m.weights[2], 1.0f);
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::vec3(1.0f));  // vertices without a colour are white
  EXPECT_EQ(m.colors[2], glm::vec3(0.25f, 0.5f, 0.75f));
}

TEST(ObjReader, AllCornerFormatsAndNegativeIndices) {
  const ObjModel m = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1 0.5\nvn 0 0 1\n"
      "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\nf -3/-3/-1 -2/-2/-1 -1/-1/-1\n");
  ASSERT_EQ(m.faces.count(), 5u);
  const std::vector<std::uint32_t> positions{0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
  EXPECT_EQ(m.faces.position_indices, positions);
  const std::vector<std::uint32_t> texcoords{no_index, no_index, no_index, 0, 1, 2, no_index, no_index,
                                             no_index, 0,        1,        2, 0, 1, 2};
  EXPECT_EQ(m.faces.texcoord_indices, texcoords);
  const std::vector<std::uint32_t> normals{no_index, no_index, no_index, no_index, no_index, no_index, 0, 0,
                                           0,        0,        0,        0,        0,        0,        0};
  EXPECT_EQ(m.faces.normal_indices, normals);
  EXPECT_EQ(m.texcoords[2], glm::vec2(0, 1));
}

TEST(ObjReader, PlainAndGeneralStatementsInterleave) {
  // Plain statements take the reader's fast paths, the others (mixed corner
  // forms, a negative index, 17 corners, a continuation, a weight, vt with w,
  // '+', a trailing comment) its general parser: both fill the same arrays.
  std::string seventeen = "f";
  for (int i = 1; i <= 17; ++i) {
    seventeen += ' ';
    seventeen += std::to_string(i);
  }
  std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0 0.5\nv +1 1 0\nvt 0.25 0.5\nvt 1 0 0.5\nvn 0 0 1 # up\nvn 0 \\\n 1 0\n"
      "f 1 2 3\nf 1/1 2/2 3\nf 1//2 2//2 3//2 4//2\nf 1/2/1 -1/1/2 3/2/1\nf 1 \\\n 2 4\n"
      "v 2 0 0\nv 2 1 0\nv 3 0 0\nv 3 1 0\nv 4 0 0\nv 4 1 0\nv 5 0 0\nv 5 1 0\nv 6 0 0\nv 6 1 0\nv 7 0 0\n"
      "v 7 1 0\nv 8 0 0\n";
  text += seventeen;
  text += "\nf 2/1 3/2 4/1 # comment\n";
  const ObjModel m = parse(text);
  ASSERT_EQ(m.positions.size(), 17u);
  EXPECT_EQ(m.positions[3], glm::vec3(1, 1, 0));
  const std::vector<float> weights{1.0f, 1.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f,
                                   1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(m.weights, weights);
  ASSERT_EQ(m.texcoords.size(), 2u);
  EXPECT_EQ(m.texcoords[0], glm::vec2(0.25f, 0.5f));
  EXPECT_EQ(m.texcoords[1], glm::vec2(1, 0));
  ASSERT_EQ(m.normals.size(), 2u);
  EXPECT_EQ(m.normals[1], glm::vec3(0, 1, 0));
  const std::vector<std::uint32_t> sizes{3, 3, 4, 3, 3, 17, 3};
  EXPECT_EQ(m.faces.sizes, sizes);
  std::vector<std::uint32_t> positions{0, 1, 2, 0, 1, 2, 0, 1, 2, 3, 0, 3, 2, 0, 1, 3};
  for (std::uint32_t i = 0; i < 17; ++i) positions.push_back(i);
  positions.insert(positions.end(), {1, 2, 3});
  EXPECT_EQ(m.faces.position_indices, positions);
  const std::uint32_t n = no_index;
  std::vector<std::uint32_t> texcoords{n, n, n, 0, 1, n, n, n, n, n, 1, 0, 1, n, n, n};
  texcoords.insert(texcoords.end(), 17, n);
  texcoords.insert(texcoords.end(), {0, 1, 0});
  EXPECT_EQ(m.faces.texcoord_indices, texcoords);
  std::vector<std::uint32_t> normals{n, n, n, n, n, n, 1, 1, 1, 1, 0, 1, 0, n, n, n};
  normals.insert(normals.end(), 20, n);
  EXPECT_EQ(m.faces.normal_indices, normals);
}

TEST(ObjReader, RelativeIndicesCountFromTheLineTheyAreOn) {
  // -1 on the face after four vertices is vertex 4; after six it is vertex 6.
  const ObjModel m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf -1 -2 -3\nv 2 0 0\nv 2 1 0\nf -1 -2 -3\n");
  const std::vector<std::uint32_t> expected{3, 2, 1, 5, 4, 3};
  EXPECT_EQ(m.faces.position_indices, expected);
}

TEST(ObjReader, LinesAndPoints) {
  const ObjModel m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 1\nl 1 2 3\nl 1/1 2/2\np 1 2 3\np 2\n");
  ASSERT_EQ(m.lines.count(), 2u);
  EXPECT_EQ(m.lines.sizes, (std::vector<std::uint32_t>{3, 2}));
  EXPECT_EQ(m.lines.texcoord_indices, (std::vector<std::uint32_t>{no_index, no_index, no_index, 0, 1}));
  EXPECT_EQ(m.points.sizes, (std::vector<std::uint32_t>{3, 1}));
  EXPECT_EQ(m.points.position_indices, (std::vector<std::uint32_t>{0, 1, 2, 1}));
}

TEST(ObjReader, ObjectsGroupsMaterialsAndSmoothingRuns) {
  const ObjModel m = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "o first\ng a  b\nusemtl red paint\ns 1\nf 1 2 3\nf 1 2 3\n"
      "s off\nf 1 2 3\no second\ng a b\nusemtl blue\nf 1 2 3\n",
      [] {
        ObjOptions o;
        o.read_materials = false;
        return o;
      }());
  EXPECT_EQ(m.objects, (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(m.groups, (std::vector<std::string>{"a b"}));  // runs of blanks become one space
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "red paint");
  ASSERT_EQ(m.faces.runs.size(), 3u);
  EXPECT_EQ(m.faces.runs[0].first_element, 0u);
  EXPECT_EQ(m.faces.runs[0].smoothing, 1u);
  EXPECT_EQ(m.faces.runs[0].object, 0u);
  EXPECT_EQ(m.faces.runs[1].first_element, 2u);
  EXPECT_EQ(m.faces.runs[1].smoothing, 0u);
  EXPECT_EQ(m.faces.runs[2].first_element, 3u);
  EXPECT_EQ(m.faces.runs[2].object, 1u);
  EXPECT_EQ(m.faces.runs[2].group, 0u);
  EXPECT_EQ(m.faces.runs[2].material, 1u);
}

TEST(ObjReader, LineContinuations) {
  const ObjModel m = parse("v 1 \\\n 2 \\\r\n 3\nv 4 5 6\nv 7 8 9\nf 1 \\\n2 3\n");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0], glm::vec3(1, 2, 3));
  EXPECT_EQ(m.faces.sizes, (std::vector<std::uint32_t>{3}));
}

TEST(ObjReader, CrlfBomAndNoFinalNewlineFiles) {
  for (const char* name : {"crlf.obj", "bom.obj", "no_final_newline.obj"}) {
    Result<ObjModel> m = read_obj(data_path(name));
    ASSERT_TRUE(m.ok()) << name << ": " << m.error().message();
    EXPECT_EQ(m->positions.size(), 3u) << name;
    EXPECT_EQ(m->faces.position_indices, (std::vector<std::uint32_t>{0, 1, 2})) << name;
    EXPECT_TRUE(m->warnings.empty()) << name << ": " << m->warnings.front();
  }
}

TEST(ObjReader, Utf16WithByteOrderMark) {
  const std::string utf8 = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::string big_endian = "\xFE\xFF";
  for (char c : utf8) {
    big_endian += '\0';
    big_endian += c;
  }
  const ObjModel m = parse(big_endian);
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.faces.count(), 1u);
}

TEST(ObjReader, NumberFormats) {
  const ObjModel m = parse("v .5 1e-05 -0\nv +1.5 2. 1E2\nv -.25 0.000001e+3 7\n");
  EXPECT_EQ(m.positions[0].x, 0.5f);
  EXPECT_EQ(m.positions[0].y, 1e-05f);
  EXPECT_EQ(m.positions[0].z, 0.0f);
  EXPECT_TRUE(std::signbit(m.positions[0].z));
  EXPECT_EQ(m.positions[1], glm::vec3(1.5f, 2.0f, 100.0f));
  EXPECT_EQ(m.positions[2], glm::vec3(-0.25f, 0.001f, 7.0f));
}

TEST(ObjReader, NonFiniteAndOverflowingNumbersAreRefused) {
  EXPECT_EQ(parse_error("v 0 0 0\nv 1 nan 0\n"), "model.obj:2:5: 'nan' is not a finite number");
  EXPECT_EQ(parse_error("v 0 0 0\nv 1 2 -inf\n"), "model.obj:2:7: '-inf' is not a finite number");
  EXPECT_EQ(parse_error("vn 1e39 0 0\n"), "model.obj:1:4: '1e39' is too large for a float");
  EXPECT_EQ(parse_error("v 1 2 3.1+e2\n"), "model.obj:1:7: malformed number '3.1+e2'");
  EXPECT_EQ(parse_error("v 1 2\n"),
            "model.obj:1:1: a vertex has x y z, optionally w or r g b (this one has 2 numbers)");
}

TEST(ObjReader, FaceIndexOutOfRangeNamesLineAndColumn) {
  Result<ObjModel> m = read_obj(data_path("index_out_of_range.obj"));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message(),
            data_path("index_out_of_range.obj") + ":6:7: face index 9 is out of range (the file has 4 vertices)");
  EXPECT_EQ(parse_error("v 0 0 0\nvt 0 0\nf 1/1 1/2 1/1\n"),
            "model.obj:3:7: face texture coordinate index 2 is out of range (the file has 1 texture coordinates)");
  EXPECT_EQ(parse_error("v 0 0 0\nv 1 1 1\nf -3 1 2\n"),
            "model.obj:3:3: face index -3 reaches before the first of the 2 vertices defined above it");
  EXPECT_EQ(parse_error("v 0 0 0\nf 0 1 1\n"),
            "model.obj:2:3: index 0 is invalid (OBJ indices start at 1; negative ones count back from the last)");
  EXPECT_EQ(parse_error("v 0 0 0\nf 1 1\n"), "model.obj:2:1: a face needs at least 3 vertices; this one has 2");
  EXPECT_EQ(parse_error("v 0 0 0\nf 1 1/x 1\n"), "model.obj:2:7: expected a face index, found '1/x'");
  EXPECT_EQ(parse_error("v 0 0 0\nl 1 1/1/1/1\n"),
            "model.obj:2:5: malformed line corner '1/1/1/1' (expected v, v/vt, v//vn or v/vt/vn)");
}

TEST(ObjReader, EarliestErrorWinsAcrossChunks) {
  ObjOptions options;
  options.chunk_bytes = 8;
  options.threads = 2;
  EXPECT_EQ(parse_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\nf 1 2 3\nl 1 8\n", options),
            "model.obj:5:7: face index 7 is out of range (the file has 3 vertices)");
}

TEST(ObjReader, SkipPolicyDropsBadElementsWithWarnings) {
  ObjOptions options;
  options.on_bad_element = BadElementPolicy::skip;
  const ObjModel m = parse("v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\nf 1 2 9\nf 1 2\nf 3 2 1\n", options);
  ASSERT_EQ(m.positions.size(), 3u);  // the bad vertex keeps its slot
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.faces.position_indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
  EXPECT_EQ(m.faces.runs.size(), 1u);
  const std::vector<std::string> expected{
      "model.obj:3:7: 'nan' is not a finite number; skipped",
      "model.obj:5:7: face index 9 is out of range (the file has 3 vertices); skipped",
      "model.obj:6:1: a face needs at least 3 vertices; this one has 2; skipped"};
  EXPECT_EQ(m.warnings, expected);
}

TEST(ObjReader, ChunkedParallelParseEqualsOneChunk) {
  // State changes, relative indices and continuations cross chunk edges.
  std::string text;
  for (int i = 0; i < 300; ++i) {
    text += "v " + std::to_string(i) + " " + std::to_string(i % 7) + " \\\n 0\nvt 0." + std::to_string(i) + " 1\n";
    if (i % 50 == 0)
      text += "o part" + std::to_string(i / 50) + "\ns " + std::to_string(i % 3) + "\nusemtl m" +
              std::to_string(i % 4) + "\n";
    if (i >= 2) text += "f -1/-1 -2/-2 -3/-3\nl " + std::to_string(i) + " " + std::to_string(i + 1) + "\n";
  }
  ObjOptions one;
  one.read_materials = false;
  one.threads = 1;
  one.chunk_bytes = 1 << 30;
  const ObjModel whole = parse(text, one);
  for (std::size_t chunk : {1u, 13u, 64u, 1000u}) {
    ObjOptions split = one;
    split.threads = 2;
    split.chunk_bytes = chunk;
    const ObjModel parts = parse(text, split);
    EXPECT_EQ(parts.positions, whole.positions) << chunk;
    EXPECT_EQ(parts.texcoords, whole.texcoords) << chunk;
    EXPECT_EQ(parts.faces.position_indices, whole.faces.position_indices) << chunk;
    EXPECT_EQ(parts.faces.texcoord_indices, whole.faces.texcoord_indices) << chunk;
    EXPECT_EQ(parts.lines.position_indices, whole.lines.position_indices) << chunk;
    EXPECT_EQ(parts.objects, whole.objects) << chunk;
    ASSERT_EQ(parts.faces.runs.size(), whole.faces.runs.size()) << chunk;
    for (std::size_t r = 0; r < whole.faces.runs.size(); ++r) {
      EXPECT_EQ(parts.faces.runs[r].first_element, whole.faces.runs[r].first_element);
      EXPECT_EQ(parts.faces.runs[r].material, whole.faces.runs[r].material);
      EXPECT_EQ(parts.faces.runs[r].object, whole.faces.runs[r].object);
      EXPECT_EQ(parts.faces.runs[r].smoothing, whole.faces.runs[r].smoothing);
    }
  }
  EXPECT_EQ(whole.faces.count(), 298u);
  EXPECT_EQ(whole.objects.size(), 6u);
}

TEST(ObjReader, LargeArraysJoinedOnTwoThreadsEqualOneChunk) {
  // Outputs past a 2 MiB huge page: on two threads each chunk's output
  // pages are faulted in ahead of its join, and an array that stops
  // growing (the vertices, once the faces start) gives back its last huge
  // page's unused tail; more vertices after the faces grow it again.
  std::string text;
  const auto add_block = [&](int first, int count) {
    for (int i = first; i < first + count; ++i) {
      text += "v " + std::to_string(i % 1000) + ".25 " + std::to_string(i / 1000) + " -0.5\nvt 0.5 0." +
              std::to_string(i % 97) + "\n";
    }
    for (int i = first + 2; i < first + count; ++i) {
      text += "f " + std::to_string(i - 1) + "/" + std::to_string(i - 1) + " " + std::to_string(i) + "/" +
              std::to_string(i) + " " + std::to_string(i + 1) + "/" + std::to_string(i + 1) + "\n";
    }
  };
  add_block(0, 200000);
  add_block(200000, 30000);
  ObjOptions one;
  one.read_materials = false;
  one.threads = 1;
  one.chunk_bytes = 1 << 30;
  const ObjModel whole = parse(text, one);
  ASSERT_EQ(whole.positions.size(), 230000u);
  EXPECT_EQ(whole.positions[229999], glm::vec3(999.25f, 229.0f, -0.5f));
  EXPECT_EQ(whole.faces.count(), 229996u);
  ObjOptions split = one;
  split.threads = 2;
  split.chunk_bytes = 64 << 10;
  const ObjModel parts = parse(text, split);
  EXPECT_EQ(parts.positions, whole.positions);
  EXPECT_EQ(parts.texcoords, whole.texcoords);
  EXPECT_EQ(parts.faces.position_indices, whole.faces.position_indices);
  EXPECT_EQ(parts.faces.texcoord_indices, whole.faces.texcoord_indices);
  EXPECT_EQ(parts.faces.sizes, whole.faces.sizes);
}

TEST(ObjReader, FileReadInChunksEqualsTheTextWithItsMessages) {
  // read_obj copies each chunk out of the file; the result and the messages'
  // line:column must be those of the same text parsed in memory, also after
  // a UTF-8 byte-order mark (which shifts every file offset by 3).
  std::string text;
  for (int i = 0; i < 400; ++i) {
    text += "v " + std::to_string(i) + ".5 0.25 -1\nvn 0 0 1\n";
    if (i == 250) text += "frobnicate 1\n";
    if (i >= 2)
      text += "f " + std::to_string(i - 1) + "//1 " + std::to_string(i) + "//1 " + std::to_string(i + 1) + "//1\n";
  }
  const std::string bad = text + "f 1 2 999\n";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "glint-obj-chunked-read";
  std::filesystem::create_directories(folder);
  const std::string good_path = (folder / "good.obj").string(), bad_path = (folder / "bad.obj").string();
  std::ofstream(good_path, std::ios::binary) << "\xEF\xBB\xBF" << text;
  std::ofstream(bad_path, std::ios::binary) << "\xEF\xBB\xBF" << bad;
  ObjOptions options;
  options.threads = 2;
  options.chunk_bytes = 100;
  const ObjModel in_memory = parse(text, options);
  Result<ObjModel> from_file = read_obj(good_path, options);
  ASSERT_TRUE(from_file.ok()) << from_file.error().message();
  EXPECT_EQ(from_file->positions, in_memory.positions);
  EXPECT_EQ(from_file->normals, in_memory.normals);
  EXPECT_EQ(from_file->faces.position_indices, in_memory.faces.position_indices);
  EXPECT_EQ(from_file->faces.normal_indices, in_memory.faces.normal_indices);
  ASSERT_EQ(from_file->warnings.size(), 1u);
  EXPECT_EQ(from_file->warnings[0], good_path + ":751:1: unknown statement 'frobnicate'; 1 statement ignored");
  EXPECT_EQ(in_memory.warnings[0], "model.obj:751:1: unknown statement 'frobnicate'; 1 statement ignored");
  Result<ObjModel> failed = read_obj(bad_path, options);
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().message(), bad_path + ":1200:7: face index 999 is out of range (the file has 400 vertices)");
  std::filesystem::remove_all(folder);
}

TEST(ObjReader, ChunkBoundariesReadFromTheFileCrossLongAndContinuedLines) {
  // read_obj finds each chunk's first line by reading 4 KiB windows of the
  // file: a line longer than a window, continuation chains (also \\ + CRLF)
  // whose backslash sits just before a window or chunk edge, must give the
  // chunks the in-memory text gives, and the same model as one chunk.
  std::string text = "# " + std::string(9000, 'x') + "\n";
  for (int i = 0; i < 60; ++i) {
    text += "v " + std::to_string(i) + " \\\r\n 0.5 \\\n \\\n -1\n";
    if (i % 20 == 0) text += "g long" + std::string(5000, 'n') + std::to_string(i) + "\n";
    if (i >= 2) text += "f -1 -2 -3\r\n";
  }
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "glint-obj-chunk-edges";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "edges.obj").string();
  std::ofstream(path, std::ios::binary) << text;
  ObjOptions one;
  one.threads = 1;
  one.chunk_bytes = 1 << 30;
  const ObjModel whole = parse(text, one);
  ASSERT_EQ(whole.positions.size(), 60u);
  EXPECT_EQ(whole.positions[7], glm::vec3(7, 0.5f, -1));
  EXPECT_EQ(whole.faces.count(), 58u);
  EXPECT_EQ(whole.groups.size(), 3u);
  for (std::size_t chunk : {1u, 7u, 4094u, 4095u, 4096u, 4097u, 9003u, 9004u}) {
    ObjOptions split = one;
    split.threads = 2;
    split.chunk_bytes = chunk;
    Result<ObjModel> from_file = read_obj(path, split);
    ASSERT_TRUE(from_file.ok()) << chunk << ": " << from_file.error().message();
    const ObjModel in_memory = parse(text, split);
    for (const ObjModel* m : {static_cast<const ObjModel*>(&*from_file), &in_memory}) {
      EXPECT_EQ(m->positions, whole.positions) << chunk;
      EXPECT_EQ(m->faces.position_indices, whole.faces.position_indices) << chunk;
      EXPECT_EQ(m->groups, whole.groups) << chunk;
      ASSERT_EQ(m->faces.runs.size(), whole.faces.runs.size()) << chunk;
      for (std::size_t r = 0; r < whole.faces.runs.size(); ++r)
        EXPECT_EQ(m->faces.runs[r].group, whole.faces.runs[r].group) << chunk;
    }
  }
  std::filesystem::remove_all(folder);
}

void expect_same_elements(const ObjElements& a, const ObjElements& b, const std::string& where) {
  EXPECT_EQ(a.position_indices, b.position_indices) << where;
  EXPECT_EQ(a.texcoord_indices, b.texcoord_indices) << where;
  EXPECT_EQ(a.normal_indices, b.normal_indices) << where;
  EXPECT_EQ(a.sizes, b.sizes) << where;
  ASSERT_EQ(a.runs.size(), b.runs.size()) << where;
  for (std::size_t r = 0; r < a.runs.size(); ++r) {
    EXPECT_EQ(a.runs[r].first_element, b.runs[r].first_element) << where;
    EXPECT_EQ(a.runs[r].object, b.runs[r].object) << where;
    EXPECT_EQ(a.runs[r].group, b.runs[r].group) << where;
    EXPECT_EQ(a.runs[r].material, b.runs[r].material) << where;
    EXPECT_EQ(a.runs[r].smoothing, b.runs[r].smoothing) << where;
  }
}

TEST(ObjReader, RandomFilesGiveOneResultForAnyThreadsAndChunks) {
  // Texts of every corner form, relative and out-of-range indices, names and
  // continuations, read from a file and from memory on 1, 2, 3 and 7 threads
  // in chunks of odd sizes: the model, the warnings and the error (its
  // line:column included) are those of one chunk on one thread, with both
  // bad-element policies. Bad indices are found from bounds the parsing
  // threads take per chunk, and each thread parses out of its own buffer.
  std::mt19937 random(23);
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "glint-obj-random-threads";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "random.obj").string();
  for (int file = 0; file < 24; ++file) {
    // Indices past the end reach past every vertex the file defines, also
    // those defined below them.
    std::string text = "v 0 0 0\nvt 0 0\nvn 0 0 1\n";
    int positions = 1, texcoords = 1, normals = 1;
    const auto pick = [&](int below) { return static_cast<int>(random() % static_cast<unsigned>(below)); };
    // A third of the files have no bad index, a third some past the end,
    // a third some before the first.
    const int bad_kind = file % 3;
    bool wrote_bad_index = false;
    const auto index = [&](int count) {
      const bool bad = bad_kind != 0 && pick(400) == 0;
      wrote_bad_index |= bad;
      if (bad && bad_kind == 1) return std::to_string(100000 + pick(5));
      if (bad) return "-" + std::to_string(count + 1 + pick(3));
      return pick(4) == 0 ? "-" + std::to_string(1 + pick(count)) : std::to_string(1 + pick(count));
    };
    const int statements = 200 + pick(3000);
    for (int s = 0; s < statements; ++s) {
      const int kind = pick(100);
      if (kind < 30) {
        text += "v " + std::to_string(pick(2000) - 1000) + "." + std::to_string(pick(100)) + " " +
                std::to_string(pick(9)) + (pick(10) == 0 ? " \\\n " : " ") + std::to_string(-pick(50)) + "e-1\n";
        ++positions;
      } else if (kind < 40) {
        text += "vt 0." + std::to_string(pick(1000)) + " " + std::to_string(pick(2)) + "\n";
        ++texcoords;
      } else if (kind < 50) {
        text += "vn 0 " + std::to_string(pick(3) - 1) + " 1\n";
        ++normals;
      } else if (kind < 88) {
        const int form = pick(4), corners = 3 + pick(3);
        text += "f";
        for (int c = 0; c < corners; ++c) {
          text += " " + index(positions);
          if (form == 1) text += "/" + index(texcoords);
          if (form == 2) text += "//" + index(normals);
          if (form == 3) text += "/" + index(texcoords) + "/" + index(normals);
        }
        text += pick(2) == 0 ? "\n" : "\r\n";
      } else if (kind < 92) {
        text += "l " + index(positions) + " " + index(positions) + "\n";
      } else if (kind < 94) {
        text += "p " + index(positions) + "\n";
      } else if (kind < 96) {
        text += "g part" + std::to_string(pick(6)) + "\n";
      } else if (kind < 97) {
        text += "o thing" + std::to_string(pick(4)) + "\n";
      } else if (kind < 98) {
        text += "usemtl m" + std::to_string(pick(3)) + "\n";
      } else if (kind < 99) {
        text += "s " + std::to_string(pick(3)) + "\n";
      } else {
        text += "# " + std::string(static_cast<std::size_t>(pick(300)), 'c') + "\n";
      }
    }
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    for (const BadElementPolicy policy : {BadElementPolicy::fail, BadElementPolicy::skip}) {
      ObjOptions one;
      one.read_materials = false;
      one.on_bad_element = policy;
      one.threads = 1;
      one.chunk_bytes = 1 << 30;
      Result<ObjModel> whole = parse_obj(text, path, one);
      ASSERT_EQ(whole.ok(), policy == BadElementPolicy::skip || !wrote_bad_index) << file;
      if (whole.ok()) {
        EXPECT_EQ(whole->warnings.empty(), !wrote_bad_index) << file;
      }
      for (const unsigned threads : {1u, 2u, 3u, 7u}) {
        ObjOptions split = one;
        split.threads = threads;
        split.chunk_bytes = 1 + static_cast<std::size_t>(pick(3000)) * 2;
        const std::string where = "file " + std::to_string(file) + ", " + std::to_string(threads) +
                                  " threads, chunks of " + std::to_string(split.chunk_bytes);
        for (const Result<ObjModel>& parts : {read_obj(path, split), parse_obj(text, path, split)}) {
          ASSERT_EQ(parts.ok(), whole.ok()) << where;
          if (!whole.ok()) {
            EXPECT_EQ(parts.error().message(), whole.error().message()) << where;
            continue;
          }
          EXPECT_EQ(parts->positions, whole->positions) << where;
          EXPECT_EQ(parts->texcoords, whole->texcoords) << where;
          EXPECT_EQ(parts->normals, whole->normals) << where;
          expect_same_elements(parts->faces, whole->faces, where);
          expect_same_elements(parts->lines, whole->lines, where);
          expect_same_elements(parts->points, whole->points, where);
          EXPECT_EQ(parts->objects, whole->objects) << where;
          EXPECT_EQ(parts->groups, whole->groups) << where;
          EXPECT_EQ(parts->warnings, whole->warnings) << where;
        }
      }
    }
  }
  std::filesystem::remove_all(folder);
}

TEST(ObjReader, UnknownAndUnsupportedStatementsWarnOnce) {
  const ObjModel m = parse("v 0 0 0\ncurv 0 1 1\ncurv 0 1 1\nfrobnicate\n");
  const std::vector<std::string> expected{"model.obj:2:1: 'curv' is not supported; 2 statements ignored",
                                          "model.obj:4:1: unknown statement 'frobnicate'; 1 statement ignored"};
  EXPECT_EQ(m.warnings, expected);
}

TEST(ObjReader, MaterialLibraryAndTexturesResolveBesideTheMtl) {
  Result<ObjModel> m = read_obj(data_path("textured.obj"));
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->materials.size(), 1u);
  const geometry::MeshMaterial& paint = m->materials[0];
  EXPECT_EQ(paint.name, "checker paint");
  EXPECT_EQ(paint.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(paint.diffuse, glm::vec3(0.5f));
  EXPECT_EQ(paint.specular, glm::vec3(0.9f, 0.8f, 0.7f));
  EXPECT_EQ(paint.emission, glm::vec3(0.0f, 0.25f, 0.0f));
  EXPECT_EQ(paint.shininess, 64.0f);
  EXPECT_EQ(paint.opacity, 0.75f);
  EXPECT_EQ(paint.illum, 2);
  ASSERT_EQ(paint.maps.count("map_Kd"), 1u);
  EXPECT_EQ(paint.maps.at("map_Kd").file, data_path("materials/checker.ppm"));
  EXPECT_EQ(paint.maps.at("map_Kd").options, "-s 2 2 1 -clamp on");
  EXPECT_EQ(paint.maps.at("map_Ks").file, data_path("materials/missing specular.png"));
  ASSERT_EQ(m->warnings.size(), 1u);
  EXPECT_EQ(m->warnings[0], data_path("materials/textured.mtl") + ": texture '" +
                                data_path("materials/missing specular.png") +
                                "' (map_Ks of material 'checker paint') not found");
}

TEST(ObjReader, MissingMaterialLibraryIsAWarning) {
  const std::string text = "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  Result<ObjModel> m = parse_obj(text, "model.obj", {}, data_path(""));
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m->materials.size(), 1u);
  EXPECT_EQ(m->materials[0].diffuse, glm::vec3(0.8f));  // the default material
  const std::vector<std::string> expected{
      "model.obj:1:1: material library 'nowhere.mtl' not found; its materials use the default",
      "model.obj: material 'red' is not defined; using the default"};
  EXPECT_EQ(m->warnings, expected);
}

TEST(ObjReader, EmptyAndCommentOnlyFiles) {
  EXPECT_TRUE(parse("").positions.empty());
  const ObjModel m = parse("# nothing here\n\n   \n");
  EXPECT_TRUE(m.positions.empty());
  EXPECT_TRUE(m.warnings.empty());
}

}  // namespace
}  // namespace glint::io
