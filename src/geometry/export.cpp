#include <glint/geometry/export.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include <glint/core/file.h>
#include <glint/core/image.h>
#include <glint/geometry/normals.h>

namespace glint::geometry {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY and STL writers assume a little-endian machine");

void append(std::string& out, const char* format, auto... values) {
  const int n = std::snprintf(nullptr, 0, format, values...);
  if (n <= 0) return;
  const std::size_t start = out.size();
  out.resize(start + std::size_t(n) + 1);
  std::snprintf(out.data() + start, std::size_t(n) + 1, format, values...);
  out.resize(start + std::size_t(n));
}

template <class T>
void append_binary(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

Status check_finite(const Mesh& mesh) {
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return make_error("the mesh has a position that is not a finite number");
  return {};
}

void append_material(std::string& out, const MeshMaterial& m) {
  append(out, "newmtl %s\n", m.name.empty() ? "default" : m.name.c_str());
  append(out, "Ka %.9g %.9g %.9g\n", m.ambient.r, m.ambient.g, m.ambient.b);
  append(out, "Kd %.9g %.9g %.9g\n", m.diffuse.r, m.diffuse.g, m.diffuse.b);
  append(out, "Ks %.9g %.9g %.9g\n", m.specular.r, m.specular.g, m.specular.b);
  append(out, "Ke %.9g %.9g %.9g\n", m.emission.r, m.emission.g, m.emission.b);
  append(out, "Ns %.9g\nd %.9g\nillum %d\n", m.shininess, m.opacity, m.illum);
  // Texture maps as the reader keeps them: the name, its options, the file.
  for (const auto& [name, map] : m.maps) {
    out += name + " ";
    if (!map.options.empty()) out += map.options + " ";
    out += map.file + "\n";
  }
  out += "\n";
}

}  // namespace

Status write_obj(const std::string& path, const Mesh& mesh, const std::string& mtl_name, const MeshMaterial& material) {
  GLINT_TRY(check_finite(mesh));
  if (mtl_name.empty() || mtl_name.find('/') != std::string::npos)
    return make_error("the material file name must be a plain file name", path);
  std::vector<MeshMaterial> materials = mesh.materials;
  if (materials.empty()) materials.push_back(material);
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name.empty()) materials[i].name = "material" + std::to_string(i);

  std::string obj = "# written by glint\n";
  append(obj, "mtllib %s\n", mtl_name.c_str());
  // Vertex colours as the common `v x y z r g b` extension (Blender, MeshLab).
  const bool has_c = mesh.colors.size() == mesh.positions.size();
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (has_c) {
      const glm::vec4& c = mesh.colors[i];
      append(obj, "v %.9g %.9g %.9g %.6g %.6g %.6g\n", p.x, p.y, p.z, c.r, c.g, c.b);
    } else {
      append(obj, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    }
  }
  for (const auto& t : mesh.texcoords) append(obj, "vt %.9g %.9g\n", t.x, t.y);
  for (const auto& n : mesh.normals) append(obj, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
  const bool has_t = !mesh.texcoords.empty(), has_n = !mesh.normals.empty();
  // One face corner: position/texture/normal indices, 1-based.
  auto ref = [&](std::uint32_t i) {
    char text[48];
    const unsigned k = i + 1;
    if (has_t && has_n)
      std::snprintf(text, sizeof text, "%u/%u/%u", k, k, k);
    else if (has_t)
      std::snprintf(text, sizeof text, "%u/%u", k, k);
    else if (has_n)
      std::snprintf(text, sizeof text, "%u//%u", k, k);
    else
      std::snprintf(text, sizeof text, "%u", k);
    return std::string(text);
  };
  std::uint32_t current_material = UINT32_MAX;
  for (const PrimitiveRange& r : mesh.ranges) {
    const std::uint32_t m = r.material < materials.size() ? r.material : 0;
    if (m != current_material) {
      append(obj, "usemtl %s\n", materials[m].name.c_str());
      current_material = m;
    }
    const std::uint32_t* v = mesh.indices.data() + r.first;
    if (is_polygonal(r.type)) {
      Mesh single;
      single.indices.assign(v, v + r.count);
      single.ranges.push_back({r.type, 0, r.count, 0});
      const std::vector<std::uint32_t> tris = triangulate_ranges(single);
      for (std::size_t k = 0; k + 2 < tris.size(); k += 3)
        append(obj, "f %s %s %s\n", ref(tris[k]).c_str(), ref(tris[k + 1]).c_str(), ref(tris[k + 2]).c_str());
    } else if (r.type == Primitive::points) {
      for (std::uint32_t k = 0; k < r.count; ++k) append(obj, "p %u\n", v[k] + 1);
    } else if (r.type == Primitive::lines) {
      for (std::uint32_t k = 0; k + 1 < r.count; k += 2) append(obj, "l %u %u\n", v[k] + 1, v[k + 1] + 1);
    } else if (r.count >= 2) {
      obj += "l";
      for (std::uint32_t k = 0; k < r.count; ++k) append(obj, " %u", v[k] + 1);
      if (r.type == Primitive::line_loop) append(obj, " %u", v[0] + 1);
      obj += "\n";
    }
  }
  std::string mtl = "# written by glint\n";
  for (const auto& m : materials) append_material(mtl, m);

  const std::string mtl_path = (std::filesystem::path(path).parent_path() / mtl_name).string();
  OutputSet files;  // the OBJ and its MTL, or neither
  GLINT_TRY(write_text_file(path, obj));
  GLINT_TRY(write_text_file(mtl_path, mtl));
  return files.commit();
}

Status write_ply(const std::string& path, const Mesh& mesh, PlyFormat format) {
  GLINT_TRY(check_finite(mesh));
  const std::vector<std::uint32_t> tris = triangulate_ranges(mesh);
  const bool has_n = !mesh.normals.empty();
  std::string out = "ply\nformat ";
  out += format == PlyFormat::binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment written by glint\nelement vertex " + std::to_string(mesh.positions.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (has_n) out += "property float nx\nproperty float ny\nproperty float nz\n";
  const bool has_c = mesh.colors.size() == mesh.positions.size();
  if (has_c) out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out += "element face " + std::to_string(tris.size() / 3) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    const glm::vec3 n = has_n ? mesh.normals[i] : glm::vec3(0);
    std::uint8_t rgba[4] = {};
    if (has_c)
      for (int c = 0; c < 4; ++c) rgba[c] = to_unorm8(mesh.colors[i][c]);
    if (format == PlyFormat::ascii) {
      append(out, "%.9g %.9g %.9g", p.x, p.y, p.z);
      if (has_n) append(out, " %.9g %.9g %.9g", n.x, n.y, n.z);
      if (has_c)
        append(out, " %u %u %u %u", unsigned{rgba[0]}, unsigned{rgba[1]}, unsigned{rgba[2]}, unsigned{rgba[3]});
      out += "\n";
    } else {
      for (float x : {p.x, p.y, p.z}) append_binary(out, x);
      if (has_n)
        for (float x : {n.x, n.y, n.z}) append_binary(out, x);
      if (has_c) out.append(reinterpret_cast<const char*>(rgba), 4);
    }
  }
  for (std::size_t k = 0; k + 2 < tris.size(); k += 3) {
    if (format == PlyFormat::ascii) {
      append(out, "3 %u %u %u\n", tris[k], tris[k + 1], tris[k + 2]);
    } else {
      append_binary(out, std::uint8_t{3});
      for (int c = 0; c < 3; ++c) append_binary(out, std::int32_t(tris[k + c]));
    }
  }
  return write_text_file(path, out);
}

Status write_stl(const std::string& path, const Mesh& mesh) {
  GLINT_TRY(check_finite(mesh));
  const std::vector<std::uint32_t> tris = triangulate_ranges(mesh);
  if (tris.empty()) return make_error("the mesh has no filled polygons to write as STL", path);
  if (tris.size() / 3 > std::numeric_limits<std::uint32_t>::max())
    return make_error("too many triangles for STL", path);
  std::string out(80, '\0');
  std::memcpy(out.data(), "binary STL written by glint", 27);
  append_binary(out, std::uint32_t(tris.size() / 3));
  for (std::size_t k = 0; k + 2 < tris.size(); k += 3) {
    const glm::vec3 &a = mesh.positions[tris[k]], &b = mesh.positions[tris[k + 1]], &c = mesh.positions[tris[k + 2]];
    const glm::vec3 n = face_normal(a, b, c);
    for (const glm::vec3& v : {n, a, b, c})
      for (float x : {v.x, v.y, v.z}) append_binary(out, x);
    append_binary(out, std::uint16_t{0});
  }
  return write_text_file(path, out);
}

std::vector<std::vector<glm::dvec2>> mesh_polylines(const Mesh& mesh) {
  std::vector<std::vector<glm::dvec2>> lines;
  for (const PrimitiveRange& r : mesh.ranges) {
    const std::uint32_t* v = mesh.indices.data() + r.first;
    auto at = [&](std::uint32_t k) { return glm::dvec2(mesh.positions[v[k]].x, mesh.positions[v[k]].y); };
    if (r.type == Primitive::lines) {
      for (std::uint32_t k = 0; k + 1 < r.count; k += 2) lines.push_back({at(k), at(k + 1)});
    } else if (r.type == Primitive::line_strip || r.type == Primitive::line_loop) {
      std::vector<glm::dvec2> line;
      for (std::uint32_t k = 0; k < r.count; ++k) line.push_back(at(k));
      if (r.type == Primitive::line_loop && r.count > 0) line.push_back(at(0));
      if (line.size() >= 2) lines.push_back(std::move(line));
    }
  }
  return lines;
}

Status write_svg(const std::string& path, const std::vector<std::vector<glm::dvec2>>& polylines,
                 const SvgOptions& options) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& line : polylines)
    for (const auto& p : line) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return make_error("a point is not a finite number", path);
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
  if (!(x0 <= x1)) return make_error("nothing to draw: no polyline has two points", path);
  const double side = std::max({x1 - x0, y1 - y0, 1e-9});
  const double margin = options.margin * side;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  // SVG's y runs down: drawing (x, -y) keeps GL's y up.
  append(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"%.9g %.9g %.9g %.9g\">\n", x0 - margin, -y1 - margin,
         x1 - x0 + 2 * margin, y1 - y0 + 2 * margin);
  for (const auto& line : polylines) {
    out += "  <polyline fill=\"none\" stroke=\"" + options.stroke + "\"";
    append(out, " stroke-width=\"%.9g\" points=\"", options.stroke_width);
    for (std::size_t i = 0; i < line.size(); ++i)
      append(out, i == 0 ? "%.9g,%.9g" : " %.9g,%.9g", line[i].x, -line[i].y);
    out += "\"/>\n";
  }
  out += "</svg>\n";
  return write_text_file(path, out);
}

}  // namespace glint::geometry
