// `glint terrain` and `glint dimension HEIGHTMAP.png` end to end: every
// output file, the measured dimension of what was written, tiles that join,
// the same bytes for any thread count, and clear errors with exit status 2
// and no file for bad parameters.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

Image16 read_heightmap(const std::string& path) {
  auto image = read_png(path);
  EXPECT_TRUE(image) << path;
  if (!image || !std::holds_alternative<Image16>(*image)) return {};
  return std::get<Image16>(*image);
}

TEST(TerrainCli, WritesViewHeightmapMeshAndColorMap) {
  const std::string view = scratch_path("terrain_view.png"), heights = scratch_path("terrain_heights.png");
  const std::string mesh = scratch_path("terrain_mesh.obj"), colors = scratch_path("terrain_colors.png");
  const CliRun run = run_glint({"terrain", "--size", "129", "--seed", "7", "-o", view, "--image-size", "160x90",
                                "--heightmap", heights, "--mesh", mesh, "--texture", colors});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("129 x 129 samples, seed 7"), std::string::npos) << run.out;

  const Image16 map = read_heightmap(heights);
  ASSERT_EQ(map.width, 129);
  ASSERT_EQ(map.channels, 1);
  EXPECT_EQ(*std::min_element(map.samples.begin(), map.samples.end()), 0);
  EXPECT_EQ(*std::max_element(map.samples.begin(), map.samples.end()), 65535);

  auto color_image = read_png(colors);
  ASSERT_TRUE(color_image);
  const Image8& color = std::get<Image8>(*color_image);
  EXPECT_EQ(color.width, 129);
  EXPECT_EQ(color.channels, 3);

  auto picture = read_png(view);
  ASSERT_TRUE(picture);
  const Image8& image = std::get<Image8>(*picture);
  EXPECT_EQ(image.width, 160);
  EXPECT_EQ(image.height, 90);
  // Sky at the top, land in the middle.
  EXPECT_GT(image.pixel(5, 2)[2], image.pixel(5, 2)[0]);
  EXPECT_NE(image.pixel(80, 60)[0], image.pixel(5, 2)[0]);

  std::ifstream obj(mesh);
  std::string line;
  std::size_t vertices = 0, faces = 0;
  bool library = false;
  while (std::getline(obj, line)) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
    library = library || line.find("mtllib terrain_mesh.mtl") != std::string::npos;
  }
  EXPECT_EQ(vertices, 129u * 129u);
  EXPECT_EQ(faces, 128u * 128u * 2u);
  EXPECT_TRUE(library);
  auto material = read_file(scratch_path("terrain_mesh.mtl"));
  ASSERT_TRUE(material);
  EXPECT_NE(material->find("map_Kd terrain_colors.png"), std::string::npos) << *material;
}

TEST(TerrainCli, DimensionOfTheWrittenHeightmapIsTheOneAsked) {
  const std::string heights = scratch_path("terrain_d23.png");
  ASSERT_EQ(run_glint({"terrain", "--method", "spectral", "--dimension", "2.3", "--size", "257", "--seed", "2",
                       "--heightmap", heights})
                .exit_status,
            0);
  const CliRun run = run_glint({"dimension", heights});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("257 x 257 16-bit heightmap"), std::string::npos) << run.out;
  const auto at = run.out.find("D = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(run.out.substr(at + 4)), 2.3, 0.1) << run.out;
  EXPECT_NE(run.out.find("(madogram over"), std::string::npos) << run.out;
  const auto cross = run.out.find("cross-check: D = ");
  ASSERT_NE(cross, std::string::npos) << run.out;
  EXPECT_NEAR(std::stod(run.out.substr(cross + 17)), 2.3, 0.1) << run.out;
  EXPECT_NE(run.out.find("(power spectrum over"), std::string::npos) << run.out;
}

TEST(TerrainCli, TilesHeightmapsJoinAtTheirEdges) {
  const std::string west = scratch_path("tile_0_0.png"), east = scratch_path("tile_1_0.png");
  for (const auto& [tile, path] : {std::pair{"0,0", west}, std::pair{"1,0", east}})
    ASSERT_EQ(
        run_glint({"terrain", "--method", "midpoint", "--size", "65", "--tile", tile, "--heightmap", path}).exit_status,
        0);
  const Image16 a = read_heightmap(west), b = read_heightmap(east);
  ASSERT_EQ(a.width, 65);
  ASSERT_EQ(b.width, 65);
  for (int y = 0; y < 65; ++y) EXPECT_EQ(a.pixel(64, y)[0], b.pixel(0, y)[0]) << "row " << y;
}

// The grid in one process (tests/cluster runs it over MPI ranks): every
// tile's heightmap, the index, and the edges shared between the tiles.
TEST(TerrainCli, TileGridWritesEveryTileAndItsIndex) {
  const std::string folder = scratch_path("terrain_grid");
  std::filesystem::remove_all(folder);
  const CliRun run = run_glint({"terrain", "--method", "midpoint", "--size", "33", "--tiles", "2x3", "--no-mesh", "-o",
                                folder});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("2 x 3 tiles of 33 x 33 samples"), std::string::npos) << run.out;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 7);
  auto index = read_file(folder + "/tiles.json");
  ASSERT_TRUE(index);
  EXPECT_NE(index->find("\"columns\": 2,\n  \"rows\": 3,"), std::string::npos) << *index;
  EXPECT_EQ(index->find("\"mesh\""), std::string::npos) << *index;
  for (int y = 0; y < 3; ++y) {
    const Image16 west = read_heightmap(folder + "/height-0-" + std::to_string(y) + ".png");
    const Image16 east = read_heightmap(folder + "/height-1-" + std::to_string(y) + ".png");
    ASSERT_EQ(west.width, 33);
    ASSERT_EQ(east.width, 33);
    for (int row = 0; row < 33; ++row) EXPECT_EQ(west.pixel(32, row)[0], east.pixel(0, row)[0]) << y << " " << row;
    EXPECT_NE(west.pixel(31, 16)[0], east.pixel(1, 16)[0]);
    if (y == 0) continue;
    const Image16 north = read_heightmap(folder + "/height-0-" + std::to_string(y - 1) + ".png");
    for (int x = 0; x < 33; ++x) EXPECT_EQ(north.pixel(x, 32)[0], west.pixel(x, 0)[0]) << y << " " << x;
  }
}

TEST(TerrainCli, SameBytesForAnyThreadCount) {
  const std::string one = scratch_path("terrain_t1.png"), two = scratch_path("terrain_t2.png");
  for (const auto& [threads, path] : {std::pair{"1", one}, std::pair{"2", two}})
    ASSERT_EQ(
        run_glint({"terrain", "--size", "65", "--image-size", "96x64", "--threads", threads, "-o", path}).exit_status,
        0);
  auto a = read_file(one), b = read_file(two);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

TEST(TerrainCli, BadParametersAreOneClearLineAndNoFile) {
  const std::string out = scratch_path("terrain_bad.png");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--dimension", "3"}, "--dimension: must be in (2, 3)"},
      {{"--dimension", "1.9"}, "--dimension"},
      {{"--size", "9000"}, "--size: must be in [2, 8193]"},
      {{"--size", "5000"}, "--size: a view or mesh of 5000^2 vertices is over the limit of 4097^2"},
      {{"--method", "midpoint", "--size", "100"}, "--size: midpoint needs a size of 2^k + 1"},
      {{"--method", "plasma"}, "--method: expected fbm, spectral"},
      {{"--sea-level", "-0.1"}, "--sea-level"},
      {{"--method", "spectral", "--tile", "1,0"}, "--tile: tiles that join need the fbm or midpoint method"},
      {{"--tile", "one"}, "--tile: expected two whole numbers"},
      {{"--shape", "missing.png"}, "--shape"},
      {{"--shape", "0,1;1"}, "--shape: every row of control heights needs the same number of values"},
      {{"--method", "midpoint", "--shape", "0,1,0;1,3,1;0,1,0", "--size", "64"},
       "--size: midpoint refines a square shape"},
      {{"--mesh", scratch_path("terrain_bad.stl")}, "--mesh: the mesh must end in .obj or .ply"},
      {{"--image-size", "0x10"}, "--image-size"},
      {{"--tiles", "3y2"}, "--tiles"},
      {{"--tiles", "2x2", "--method", "spectral"}, "--tiles: tiles that join need the fbm or midpoint method"},
      {{"--tiles", "2x2", "--tile", "1,0"}, "--tiles: writes heightmaps and meshes into the folder -o names"},
      {{"--tiles", "2x2", "--size", "5000"}, "--size: a view or mesh of 5000^2 vertices"},
      {{"--resume"}, "--no-mesh and --resume go with --tiles"},
  };
  for (const auto& [extra, message] : cases) {
    std::filesystem::remove(out);
    std::vector<std::string> args = {"terrain", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    if (std::find(extra.begin(), extra.end(), "--size") == extra.end()) args.insert(args.end(), {"--size", "65"});
    const CliRun run = run_glint(args);
    EXPECT_EQ(run.exit_status, 2) << extra.front();
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << extra.front();
  }
  const CliRun nothing = run_glint({"terrain", "--size", "65"});
  EXPECT_EQ(nothing.exit_status, 2);
  EXPECT_NE(nothing.err.find("nothing to write"), std::string::npos);
}

TEST(TerrainCli, OversizedShapeImageIsRefusedBeforeItsPixelsAreRead) {
  const std::string big = scratch_path("terrain_big_shape.png");
  ASSERT_TRUE(write_png(big, Image8(300, 300, 1)));
  const CliRun run = run_glint({"terrain", "--size", "65", "--shape", big, "--heightmap", scratch_path("unused.png")});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("at most 65536 of them (256 x 256), got 300 x 300"), std::string::npos) << run.err;
}

TEST(DimensionCli, HeightmapErrorsAreClear) {
  const std::string flat = scratch_path("flat_heightmap.png");
  Image16 image(64, 64, 1);
  ASSERT_TRUE(write_png(flat, image));
  const CliRun run = run_glint({"dimension", flat});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("do not change"), std::string::npos) << run.err;
  const CliRun method = run_glint({"dimension", flat, "--method", "box"});
  EXPECT_EQ(method.exit_status, 2);
  EXPECT_NE(method.err.find("auto, madogram, variogram or spectrum"), std::string::npos) << method.err;
}

}  // namespace
}  // namespace glint::test
