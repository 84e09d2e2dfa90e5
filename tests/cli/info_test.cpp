// glint info MODEL [--json]: end to end on the shared models and small broken files.

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

std::string model(const std::string& name) { return shared_dir() + "/models/" + name; }

std::string write(const std::string& name, const std::string& text) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(CliInfo, JsonHasTheDocumentedKeysAndCountsOfTheWalls) {
  CliRun run = run_glint({"info", source_dir() + "/tests/data/models/walls.obj", "--json"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  for (const char* key : {"vertices", "texcoords", "normals", "faces", "triangles", "lines", "points", "objects",
                          "groups", "materials", "bounds", "warnings"}) {
    EXPECT_TRUE(info.contains(key)) << key;
  }
  EXPECT_EQ(info["vertices"], 8);
  EXPECT_EQ(info["faces"], 5);
  EXPECT_EQ(info["faces_by_degree"]["4"], 5);
  EXPECT_EQ(info["triangles"], 10);
  EXPECT_EQ(info["objects"].size(), 5u);
  EXPECT_EQ(info["objects"][0], "floor");
  EXPECT_EQ(info["materials"].size(), 3u);
  EXPECT_EQ(info["bounds"]["max"][1], 1.0f);
  EXPECT_TRUE(info["warnings"].empty());
}

TEST(CliInfoShared, JsonHasTheDocumentedKeysAndCounts) {
  GLINT_REQUIRE_SHARED();
  CliRun run = run_glint({"info", model("cornell_box/cornell_box.obj"), "--json"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  for (const char* key : {"vertices", "texcoords", "normals", "faces", "triangles", "lines", "points", "objects",
                          "groups", "materials", "bounds", "warnings"}) {
    EXPECT_TRUE(info.contains(key)) << key;
  }
  EXPECT_EQ(info["vertices"], 76);
  EXPECT_EQ(info["faces"], 18);
  EXPECT_EQ(info["faces_by_degree"]["4"], 18);
  EXPECT_EQ(info["triangles"], 36);
  EXPECT_EQ(info["objects"].size(), 9u);
  EXPECT_EQ(info["objects"][0], "floor");
  EXPECT_EQ(info["materials"].size(), 5u);
  EXPECT_EQ(info["bounds"]["max"][1], 548.8f);
  EXPECT_TRUE(info["warnings"].empty());
}

TEST(CliInfoShared, TextListsCountsAndWarnings) {
  GLINT_REQUIRE_SHARED();
  CliRun run = run_glint({"info", model("suzanne/suzanne.obj")});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("vertices     507\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("faces        500 (32 triangles, 468 quads)\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("triangles    968 after triangulation\n"), std::string::npos) << run.out;

  const std::string missing = write("info_missing_mtl.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  run = run_glint({"info", missing});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("warnings     1\n  " + missing + ":1:1: material library 'gone.mtl' not found"),
            std::string::npos)
      << run.out;
}

TEST(CliInfo, BrokenFileIsOneLineWithFileLineColumn) {
  const std::string path = write("info_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 905\n");
  CliRun run = run_glint({"info", path});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err, "glint: " + path + ":5:7: face index 905 is out of range (the file has 3 vertices)\n");
  EXPECT_TRUE(run.out.empty());

  run = run_glint({"info", path, "--skip-bad", "--json"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["faces"], 1);
  ASSERT_EQ(info["warnings"].size(), 1u);
  EXPECT_EQ(info["warnings"][0], path + ":5:7: face index 905 is out of range (the file has 3 vertices); skipped");
}

TEST(CliInfo, MissingFileAndOtherFormats) {
  CliRun run = run_glint({"info", scratch_path("info_nothing_here.obj")});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err.rfind("glint: " + scratch_path("info_nothing_here.obj") + ": cannot open", 0), 0u) << run.err;

  const std::string stl = write("info_triangle.stl",
                                "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  run = run_glint({"info", stl, "--json"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["triangles"], 1);
  EXPECT_EQ(info["vertices"], 3);
}

}  // namespace
}  // namespace glint::test
