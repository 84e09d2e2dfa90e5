#pragma once
// Wavefront OBJ reader. The file is parsed in parallel over chunks that end
// on line boundaries; each chunk fills its own arrays (no per-line
// allocation, numbers through fast_float) and the chunks are joined in file
// order, so the result is the same for any thread count or chunk size.
// ObjModel is what the file says, with every index resolved and checked;
// to_mesh (model.h) turns it into glint's mesh.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>

namespace glint::io {

// An absent attribute index (a corner written `v` or `v//vn` has no texcoord).
inline constexpr std::uint32_t no_index = 0xffffffffu;

// What to do with an element that cannot be used (a face index out of
// range, a face with fewer than 3 vertices, a malformed number): stop with
// an error, or leave it out (vertex lines keep their slot so later indices
// stay right) and add a warning.
enum class BadElementPolicy { fail, skip };

struct ObjOptions {
  BadElementPolicy on_bad_element = BadElementPolicy::fail;
  unsigned threads = 0;                            // at most; 0 = all cores (one thread per 4 chunks at most)
  std::size_t chunk_bytes = 128u << 10;            // parallel work unit (tests use tiny ones)
  bool read_materials = true;                      // read the mtllib files
  std::vector<std::string> material_search_paths;  // folders tried after the OBJ's own
  std::size_t max_warnings = 100;                  // warnings kept in full; the rest are counted
  // Not empty: an mtllib file or texture outside this folder (after "..",
  // "." and symbolic links are resolved) is an error, and nothing of it is read.
  std::string confine_to;
};

// The state an element was written under: indices into ObjModel::materials,
// objects and groups (no_index before the first usemtl / o / g), and the
// smoothing group (0 = off).
struct ObjRun {
  std::uint32_t first_element = 0;
  std::uint32_t material = no_index;
  std::uint32_t object = no_index;
  std::uint32_t group = no_index;
  std::uint32_t smoothing = 0;
};

// Faces, polylines or point sets, in file order. Element e has sizes[e]
// corners, stored consecutively in the index arrays (0-based indices).
struct ObjElements {
  std::vector<std::uint32_t> position_indices;  // one per corner
  std::vector<std::uint32_t> texcoord_indices;  // empty, or one per corner (no_index where absent)
  std::vector<std::uint32_t> normal_indices;    // empty, or one per corner (no_index where absent)
  std::vector<std::uint32_t> sizes;             // corners of each element
  std::vector<ObjRun> runs;                     // ordered by first_element; the first starts at 0

  [[nodiscard]] std::size_t count() const { return sizes.size(); }
  [[nodiscard]] std::size_t corner_count() const { return position_indices.size(); }
};

struct ObjModel {
  std::vector<glm::vec3> positions;
  std::vector<float> weights;        // empty, or each `v`'s optional w (1 where absent)
  std::vector<glm::vec3> colors;     // empty, or each `v`'s r g b extension (1 1 1 where absent)
  std::vector<glm::vec2> texcoords;  // u v (an optional w is read and dropped)
  std::vector<glm::vec3> normals;    // as written, not renormalised
  ObjElements faces;                 // `f`
  ObjElements lines;                 // `l` polylines
  ObjElements points;                // `p`
  std::vector<std::string> objects;  // `o` names, first-use order
  std::vector<std::string> groups;   // `g` name lists (single spaces between names)
  // Materials named by `usemtl` (first-use order, a default where no library
  // defines the name), then the libraries' other materials. Texture paths
  // are resolved against the folder of the MTL file that names them.
  std::vector<geometry::MeshMaterial> materials;
  std::vector<std::string> material_libraries;  // the MTL files read
  std::vector<std::string> warnings;            // "file:line:column: what"
};

// Reads an OBJ file (memory-mapped; pages already parsed are released as
// the parse moves on) and the MTL files it names.
Result<ObjModel> read_obj(const std::string& path, const ObjOptions& options = {});

// Parses OBJ text held in memory. `name` is used in messages; mtllib files
// are looked up relative to `base_dir` when options.read_materials is set.
Result<ObjModel> parse_obj(std::string_view text, const std::string& name, const ObjOptions& options = {},
                           const std::string& base_dir = {});

}  // namespace glint::io
