// Every model in ../shared/models loads, with the counts tinyobjloader and
// Assimp report for it where those two agree.

#include <filesystem>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include <glint/io/model.h>

#include "support/image_compare.h"

namespace glint::io {
namespace {

namespace fs = std::filesystem;

std::string models_dir() { return test::source_dir() + "/../shared/models"; }

struct Counts {
  bool loaded = false;
  std::size_t vertices = 0, texcoords = 0, normals = 0;
  std::size_t faces = 0, corners = 0, lines = 0, points = 0;
};

Counts glint_counts(const ObjModel& m) {
  return {true,
          m.positions.size(),
          m.texcoords.size(),
          m.normals.size(),
          m.faces.count(),
          m.faces.corner_count(),
          m.lines.count(),
          m.points.corner_count()};
}

Counts tinyobj_counts(const std::string& path) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  Counts c;
  c.loaded = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(),
                              (fs::path(path).parent_path().string() + "/").c_str(), false);
  c.vertices = attrib.vertices.size() / 3;
  c.texcoords = attrib.texcoords.size() / 2;
  c.normals = attrib.normals.size() / 3;
  for (const tinyobj::shape_t& s : shapes) {
    c.faces += s.mesh.num_face_vertices.size();
    c.corners += s.mesh.indices.size();
    c.lines += s.lines.num_line_vertices.size();
    c.points += s.points.indices.size();
  }
  return c;
}

Counts assimp_counts(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  Counts c;
  c.loaded = scene != nullptr;
  if (scene == nullptr) return c;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) {
      const unsigned n = scene->mMeshes[m]->mFaces[f].mNumIndices;
      if (n >= 3) {
        c.faces += 1;
        c.corners += n;
      }
    }
  }
  return c;
}

// Files that are broken on purpose (or by their exporter), and glint's exact
// complaint about each.
const std::map<std::string, std::string> broken_on_purpose{
    {"edge/tinyobjloader/catmark_torus_creases0.obj",
     ":62:3: face normal index 1 is out of range (the file has 0 normals)"},
    {"edge/tinyobjloader/invalid-face-definition.obj", ":15:1: a face needs at least 3 vertices; this one has 1"},
    {"edge/tinyobjloader/invalid-relative-vertex-index.obj",
     ":1:3: face index -4 reaches before the first of the 0 vertices defined above it"},
    {"edge/tinyobjloader/issue-140-zero-face-idx.obj",
     ":16:3: index 0 is invalid (OBJ indices start at 1; negative ones count back from the last)"},
    {"edge/assimp/number_formats.obj", ":11:14: malformed number '3.1+e2'"},
};

TEST(SharedModels, EveryModelLoadsWithThePeersCounts) {
  GLINT_REQUIRE_SHARED();
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(models_dir())) {
    if (entry.path().extension() == ".obj") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 35u) << "shared models missing from " << models_dir();
  std::size_t compared_faces = 0, compared_vertices = 0;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const std::string relative = fs::relative(path, models_dir()).string();
    Result<ObjModel> strict = read_obj(path);
    const auto broken = broken_on_purpose.find(relative);
    ObjOptions skip;
    skip.on_bad_element = BadElementPolicy::skip;
    Result<ObjModel> model = strict;
    if (broken != broken_on_purpose.end()) {
      ASSERT_FALSE(strict.ok());
      EXPECT_EQ(strict.error().message(), path + broken->second);
      model = read_obj(path, skip);  // the skip policy loads what is usable
      ASSERT_TRUE(model.ok()) << model.error().message();
      EXPECT_FALSE(model->warnings.empty());
      continue;  // peers disagree on what a broken file holds
    }
    ASSERT_TRUE(strict.ok()) << strict.error().message();
    const Counts ours = glint_counts(*model);
    if (relative == "edge/assimp/box_UTF16BE.obj") {
      // Neither peer decodes UTF-16 (both read no faces); the box it holds
      // has 8 vertices and 6 quads (as `iconv -f UTF-16` shows).
      EXPECT_EQ(ours.vertices, 8u);
      EXPECT_EQ(ours.faces, 6u);
      EXPECT_EQ(ours.corners, 24u);
      continue;
    }
    const Counts tiny = tinyobj_counts(path);
    const Counts assimp = assimp_counts(path);
    if (tiny.loaded) {
      EXPECT_EQ(ours.vertices, tiny.vertices);
      EXPECT_EQ(ours.texcoords, tiny.texcoords);
      EXPECT_EQ(ours.normals, tiny.normals);
      ++compared_vertices;
    }
    if (tiny.loaded && assimp.loaded && tiny.faces == assimp.faces) {
      EXPECT_EQ(ours.faces, tiny.faces);
      if (tiny.corners == assimp.corners) {
        EXPECT_EQ(ours.corners, tiny.corners);
      }
      ++compared_faces;
    }
    if (tiny.loaded) {
      EXPECT_EQ(ours.lines, tiny.lines);
      EXPECT_EQ(ours.points, tiny.points);
    }
    // The mesh is usable: every index names a vertex.
    const geometry::Mesh mesh = to_mesh(*model);
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
  }
  EXPECT_GE(compared_vertices, 30u);
  EXPECT_GE(compared_faces, 25u);
}

TEST(SharedModels, WellKnownModelsHaveTheirPublishedCounts) {
  GLINT_REQUIRE_SHARED();
  const std::pair<const char*, Counts> known[] = {
      {"stanford-bunny/stanford-bunny.obj", {true, 35947, 0, 0, 69451, 3 * 69451, 0, 0}},
      {"spot/spot.obj", {true, 2930, 3225, 0, 5856, 3 * 5856, 0, 0}},
      {"suzanne/suzanne.obj", {true, 507, 0, 507, 500, 468 * 4 + 32 * 3, 0, 0}},
      {"cornell_box/cornell_box.obj", {true, 76, 0, 0, 18, 72, 0, 0}},
  };
  for (const auto& [file, expected] : known) {
    SCOPED_TRACE(file);
    Result<ObjModel> m = read_obj(models_dir() + "/" + file);
    ASSERT_TRUE(m.ok()) << m.error().message();
    const Counts c = glint_counts(*m);
    EXPECT_EQ(c.vertices, expected.vertices);
    EXPECT_EQ(c.texcoords, expected.texcoords);
    EXPECT_EQ(c.normals, expected.normals);
    EXPECT_EQ(c.faces, expected.faces);
    EXPECT_EQ(c.corners, expected.corners);
  }
  Result<ObjModel> cornell = read_obj(models_dir() + "/cornell_box/cornell_box.obj");
  ASSERT_TRUE(cornell.ok());
  EXPECT_EQ(cornell->objects.size(), 9u);
  EXPECT_EQ(cornell->materials.size(), 5u);
  EXPECT_EQ(cornell->material_libraries.size(), 1u);
}

}  // namespace
}  // namespace glint::io
