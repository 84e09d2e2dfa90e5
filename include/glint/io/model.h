#pragma once
// Loading any model into glint's mesh: OBJ through glint's own reader, the
// other formats (PLY, STL, glTF 2, FBX, COLLADA, 3DS, ...) through Assimp.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/io/obj.h>

namespace glint::io {

// What a model holds, as `glint info` shows it.
struct ModelStats {
  std::string format;  // "Wavefront OBJ", or Assimp's format name
  std::size_t vertices = 0, texcoords = 0, normals = 0;
  std::map<std::size_t, std::size_t> faces_by_degree;  // corners -> faces
  std::size_t faces = 0, triangles = 0;                // triangles after triangulation
  std::size_t lines = 0, line_segments = 0, points = 0;
  std::vector<std::string> objects, groups, materials;
  bool has_bounds = false;
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
  std::vector<std::string> warnings;
};

struct LoadedModel {
  geometry::Mesh mesh;
  ModelStats stats;
};

struct LoadOptions {
  ObjOptions obj;
  // Refuse (an error) every file the model names outside `confine_root`:
  // MTL libraries, textures, a glTF's buffers. For input from anyone, as
  // `glint info --confine`, `glint render --confine` and the server read models.
  bool confine = false;
  std::string confine_root;  // with `confine`: the folder to stay in; empty: the model's own folder
};

// Reads MODEL (format chosen by extension; .obj uses glint's reader) and
// converts it into a mesh. Missing MTL or texture files are warnings. Only
// regular files are read: a device, pipe or socket is refused.
Result<LoadedModel> load_model(const std::string& path, const LoadOptions& options = {});

// The statistics of an OBJ model (no conversion needed).
ModelStats obj_stats(const ObjModel& model);

// Converts an OBJ model into glint's mesh: one vertex per distinct
// (position, texcoord, normal) corner; faces triangulated into
// Primitive::triangles ranges (one per run of material/object/group),
// polylines into Primitive::lines, points into Primitive::points.
// Corners without a normal get one from their smoothing group (area-weighted
// average of the group's face normals at that position) or, with smoothing
// off, their face's normal. Faces without usemtl use an appended "default"
// material. Lines and points without normals get GL's initial (0, 0, 1).
// Faces of fewer than 3 corners (read_obj never makes one) are left out.
// Vertices are numbered in first-use order (face corners, then line and
// point corners); faces are filled on up to `threads` threads (0 = all
// cores) and the mesh is the same for any thread count.
geometry::Mesh to_mesh(const ObjModel& model, std::vector<std::string>* warnings = nullptr, unsigned threads = 0);

// Reads a non-OBJ model through Assimp; Assimp's own error text is passed
// on. Not empty, `confine_to` is the folder outside which no file is read.
Result<LoadedModel> import_with_assimp(const std::string& path, const std::string& confine_to = {});

}  // namespace glint::io
