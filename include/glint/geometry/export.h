#pragma once
// Writing meshes for other programs (Blender, slicers, viewers):
//  - OBJ with an MTL file beside it for the material (positions, normals,
//    texture coordinates; filled ranges as faces, line ranges as `l`,
//    points as `p`);
//  - PLY, binary little-endian or ASCII (vertex x y z nx ny nz, and red green
//    blue alpha when the mesh has colours; triangles); OBJ writes colours as
//    the common `v x y z r g b` extension;
//  - STL, binary (triangles with their face normals);
//  - SVG for 2D polylines (curves projected on the x-y plane).
// Positions and normals are written exactly as the renderer draws them
// (float values printed with 9 significant digits, which round-trip).
// Files are written atomically: a failed write leaves no partial file.

#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>

namespace glint::geometry {

// Writes `path` (.obj) and, beside it, the material file named by
// `mtl_name` (a file name without folder, e.g. "cube.mtl"). The mesh's
// materials are written, with their texture maps (map_Kd and the rest,
// file names as given); a mesh without any gets `material`.
Status write_obj(const std::string& path, const Mesh& mesh, const std::string& mtl_name,
                 const MeshMaterial& material = {});

enum class PlyFormat { binary, ascii };
Status write_ply(const std::string& path, const Mesh& mesh, PlyFormat format);

// Fails for a mesh with no filled primitives (STL holds triangles only).
Status write_stl(const std::string& path, const Mesh& mesh);

struct SvgOptions {
  double stroke_width = 1.0;  // in user units of the drawing
  std::string stroke = "#000000";
  double margin = 0.05;  // around the drawing, as a share of its larger side
};
// Polylines in the x-y plane (y up, as in GL), scaled into a viewBox.
Status write_svg(const std::string& path, const std::vector<std::vector<glm::dvec2>>& polylines,
                 const SvgOptions& options = {});
// The line ranges of a mesh as polylines (x, y of their positions).
std::vector<std::vector<glm::dvec2>> mesh_polylines(const Mesh& mesh);

}  // namespace glint::geometry
