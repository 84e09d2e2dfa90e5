// ObjModel -> geometry::Mesh: shared corners become shared vertices,
// polygons are triangulated, and missing normals come from smoothing groups.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <optional>

#include <sys/mman.h>
#include <unistd.h>

#include <glm/geometric.hpp>

#include <glint/core/memory.h>
#include <glint/core/parallel.h>
#include <glint/io/model.h>
#include <glint/io/triangulate.h>

namespace glint::io {
namespace {

// How a corner's normal is chosen.
enum class NormalSource : std::uint8_t { from_file, from_smoothing_group, from_face, gl_default };

constexpr std::uint32_t none = 0xffffffffu;
// Faces handled together by one parallel task (their corners and indices are contiguous).
constexpr std::size_t faces_per_block = 16384;

// Reserves `reserve` elements and asks for transparent huge pages on the
// storage before it is first touched: the kernel then clears 2 MiB per fault
// instead of faulting in every 4 KiB page. Untouched capacity costs nothing.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t reserve) {
  v.reserve(reserve);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

template <class T>
void size_exactly(std::vector<T>& v, std::size_t reserve, std::size_t size, const T& value = T()) {
  reserve_huge(v, reserve);
  v.resize(size, value);
}

// The bytes a reserved vector will hold once resized to `size`.
struct ByteRange {
  const void* begin = nullptr;
  std::size_t bytes = 0;
};
template <class T>
ByteRange first_bytes(const std::vector<T>& v, std::size_t size) {
  return {v.data(), size * sizeof(T)};
}

// Faults in the pages of reserved (not yet written) storage on all threads:
// the kernel clears each new page at its first touch, and for a mesh of
// hundreds of megabytes that clearing, done by the one thread resizing the
// vectors, was most of the conversion's time. Only a hint: without
// MADV_POPULATE_WRITE (Linux 5.14) the pages fault when they are written.
void prefault(std::initializer_list<ByteRange> ranges, unsigned threads) {
#ifdef MADV_POPULATE_WRITE
  constexpr std::uintptr_t piece = std::uintptr_t{8} << 20;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  std::vector<std::pair<std::uintptr_t, std::uintptr_t>> pieces;
  for (const ByteRange& range : ranges) {
    if (range.bytes < piece) continue;  // small outputs: not worth starting threads for
    const auto begin = reinterpret_cast<std::uintptr_t>(range.begin);
    const std::uintptr_t end = begin + range.bytes;
    for (std::uintptr_t at = begin / page * page; at < end; at += piece)
      pieces.emplace_back(at, std::min(end, at + piece));
  }
  parallel_for(pieces.size(), threads, [&](std::size_t i) {
    madvise(reinterpret_cast<void*>(pieces[i].first), pieces[i].second - pieces[i].first, MADV_POPULATE_WRITE);
  });
#else
  (void)ranges;
  (void)threads;
#endif
}

// A vertex other corners may share: corners with the same position,
// texcoord and normal choice. Vertices of one position form a list from
// first_shared_[position], so finding a corner's vertex reads a few entries
// instead of hashing.
struct SharedVertex {
  std::uint32_t next = none;  // the next shared vertex with the same position
  std::uint32_t texcoord = none;
  std::uint32_t which = 0;  // the file normal, or the smoothing entry
  NormalSource source = NormalSource::from_file;
  std::uint32_t vertex = 0;  // its mesh vertex
};

// A (position, smoothing group) pair and the sum of its faces' normals.
struct SmoothingEntry {
  std::uint32_t next = none;  // the next entry with the same position
  std::uint32_t group = 0;
};

std::size_t triangle_indices(std::size_t corners) { return corners >= 3 ? 3 * (corners - 2) : 0; }

struct FaceBlock {
  std::size_t first_face = 0, first_corner = 0, first_index = 0, first_run = 0;
};

class MeshBuilder {
 public:
  MeshBuilder(const ObjModel& model, std::vector<std::string>* warnings, unsigned threads)
      : model_(model), warnings_(warnings), threads_(threads) {
    has_texcoords_ = !model.faces.texcoord_indices.empty() || !model.lines.texcoord_indices.empty() ||
                     !model.points.texcoord_indices.empty();
    has_colors_ = !model.colors.empty();
  }

  geometry::Mesh build();

 private:
  // The mesh vertex of a corner, and whether this corner is its first use.
  std::pair<std::uint32_t, bool> assign(std::uint32_t position, std::uint32_t texcoord, NormalSource source,
                                        std::uint32_t which);
  std::uint32_t smoothing_entry(std::uint32_t position, std::uint32_t group) const;
  void set_vertex(std::uint32_t vertex, std::uint32_t position, std::uint32_t texcoord, const glm::vec3& normal);
  void smoothing_normals();
  void assign_face_corners();
  void fill_faces();
  void polylines(const ObjElements& elements, geometry::Primitive type);
  void open_range(geometry::Primitive type, const ObjRun& run, std::size_t index_count);

  const ObjModel& model_;
  std::vector<std::string>* warnings_;
  unsigned threads_;
  bool has_texcoords_ = false, has_colors_ = false;
  std::uint32_t vertex_count_ = 0;
  std::vector<std::uint32_t> first_shared_;  // by position; empty until a corner can be shared
  std::vector<SharedVertex> shared_;
  std::vector<std::uint32_t> first_smoothing_;  // by position; empty without smoothing groups
  std::vector<SmoothingEntry> smoothing_;
  std::vector<glm::vec3> smooth_sums_;         // by smoothing entry, normalised once summed
  std::vector<std::uint8_t> corner_is_first_;  // whether the face corner is its vertex's first use
  std::vector<FaceBlock> blocks_;
  std::size_t face_indices_ = 0;
  geometry::Mesh mesh_;
  std::vector<std::uint32_t> range_objects_, range_groups_;
  bool uses_default_material_ = false;
};

std::pair<std::uint32_t, bool> MeshBuilder::assign(std::uint32_t position, std::uint32_t texcoord, NormalSource source,
                                                   std::uint32_t which) {
  // Flat-shaded corners are never shared with another face.
  if (source == NormalSource::from_face) return {vertex_count_++, true};
  if (first_shared_.empty()) {
    // Every corner could be a vertex of its own; the pages of the bound that
    // are never reached are never touched.
    size_exactly(first_shared_, model_.positions.size(), model_.positions.size(), none);
    reserve_huge(shared_, model_.faces.corner_count() + model_.lines.corner_count() + model_.points.corner_count());
  }
  std::uint32_t* link = &first_shared_[position];
  while (*link != none) {
    const SharedVertex& s = shared_[*link];
    if (s.texcoord == texcoord && s.which == which && s.source == source) return {s.vertex, false};
    link = &shared_[*link].next;
  }
  *link = static_cast<std::uint32_t>(shared_.size());
  shared_.push_back({none, texcoord, which, source, vertex_count_});
  return {vertex_count_++, true};
}

std::uint32_t MeshBuilder::smoothing_entry(std::uint32_t position, std::uint32_t group) const {
  for (std::uint32_t e = first_smoothing_[position]; e != none; e = smoothing_[e].next) {
    if (smoothing_[e].group == group) return e;
  }
  return none;
}

void MeshBuilder::set_vertex(std::uint32_t vertex, std::uint32_t position, std::uint32_t texcoord,
                             const glm::vec3& normal) {
  mesh_.positions[vertex] = model_.positions[position];
  mesh_.normals[vertex] = normal;
  if (has_texcoords_) mesh_.texcoords[vertex] = texcoord == no_index ? glm::vec2(0.0f) : model_.texcoords[texcoord];
  if (has_colors_) mesh_.colors[vertex] = glm::vec4(model_.colors[position], 1.0f);
}

const ObjRun& run_of(const ObjElements& e, std::size_t element, std::size_t& run) {
  while (run + 1 < e.runs.size() && e.runs[run + 1].first_element <= element) ++run;
  return e.runs[run];
}

void MeshBuilder::open_range(geometry::Primitive type, const ObjRun& run, std::size_t index_count) {
  std::uint32_t material = run.material;
  if (material == no_index) {
    uses_default_material_ = true;
    material = static_cast<std::uint32_t>(model_.materials.size());
  }
  if (!mesh_.ranges.empty()) {
    const geometry::PrimitiveRange& last = mesh_.ranges.back();
    if (last.type == type && last.material == material && range_objects_.back() == run.object &&
        range_groups_.back() == run.group && last.first + last.count == index_count) {
      return;  // continues the same range
    }
  }
  mesh_.ranges.push_back({type, static_cast<std::uint32_t>(index_count), 0, material});
  range_objects_.push_back(run.object);
  range_groups_.push_back(run.group);
}

// Sums each smoothing group's face normals (Newell vectors, so weighted by
// area) at every position a corner without a file normal uses. The sums
// run in file order, so they do not depend on the thread count.
void MeshBuilder::smoothing_normals() {
  const ObjElements& f = model_.faces;
  std::vector<glm::vec3> polygon;
  std::size_t corner = 0, run = 0;
  for (std::size_t e = 0; e < f.count(); ++e) {
    const std::size_t n = f.sizes[e];
    const std::uint32_t group = f.runs.empty() ? 0 : run_of(f, e, run).smoothing;
    bool needed = false;
    for (std::size_t c = 0; c < n && group != 0; ++c) {
      needed |= f.normal_indices.empty() || f.normal_indices[corner + c] == no_index;
    }
    if (needed) {
      if (first_smoothing_.empty()) first_smoothing_.assign(model_.positions.size(), none);
      polygon.clear();
      for (std::size_t c = 0; c < n; ++c) polygon.push_back(model_.positions[f.position_indices[corner + c]]);
      const glm::vec3 normal = newell_normal(polygon);
      for (std::size_t c = 0; c < n; ++c) {
        if (!f.normal_indices.empty() && f.normal_indices[corner + c] != no_index) continue;
        const std::uint32_t position = f.position_indices[corner + c];
        std::uint32_t* link = &first_smoothing_[position];
        while (*link != none && smoothing_[*link].group != group) link = &smoothing_[*link].next;
        if (*link == none) {
          *link = static_cast<std::uint32_t>(smoothing_.size());
          smoothing_.push_back({none, group});
          smooth_sums_.emplace_back(0.0f);
        }
        smooth_sums_[*link] += normal;
      }
    }
    corner += n;
  }
  for (glm::vec3& sum : smooth_sums_) {
    const float length = glm::length(sum);
    sum = length > 0.0f ? sum / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

// The sequential pass: numbers the vertices in first-use order (the order is
// part of the result, so it cannot depend on how the faces are split), and
// lays out the ranges and each block's first corner and index. A face of n
// corners has 3 (n - 2) >= n indices: its corners' vertices are kept in the
// first n of them until the parallel pass writes its triangles there.
void MeshBuilder::assign_face_corners() {
  const ObjElements& f = model_.faces;
  const bool has_texcoords = !f.texcoord_indices.empty(), has_normals = !f.normal_indices.empty();
  std::size_t corner = 0, indices = 0, run = 0;
  for (std::size_t e = 0; e < f.count(); ++e) {
    const std::size_t n = f.sizes[e];
    const std::size_t previous_run = run;
    const ObjRun& state = run_of(f, e, run);
    if (e % faces_per_block == 0) blocks_.push_back({e, corner, indices, run});
    if (e == 0 || run != previous_run) open_range(geometry::Primitive::triangles, state, indices);
    if (n < 3) {  // no triangles (the reader never makes such a face): no vertices either
      corner += n;
      continue;
    }
    for (std::size_t k = corner; k < corner + n; ++k) {
      const std::uint32_t position = f.position_indices[k];
      const std::uint32_t texcoord = has_texcoords ? f.texcoord_indices[k] : no_index;
      const std::uint32_t normal = has_normals ? f.normal_indices[k] : no_index;
      std::pair<std::uint32_t, bool> assigned;
      if (normal != no_index) {
        assigned = assign(position, texcoord, NormalSource::from_file, normal);
      } else if (state.smoothing != 0) {
        assigned =
            assign(position, texcoord, NormalSource::from_smoothing_group, smoothing_entry(position, state.smoothing));
      } else {
        assigned = assign(position, texcoord, NormalSource::from_face, 0);
      }
      mesh_.indices[indices + (k - corner)] = assigned.first;
      corner_is_first_[k] = assigned.second ? 1 : 0;
    }
    mesh_.ranges.back().count += static_cast<std::uint32_t>(triangle_indices(n));
    indices += triangle_indices(n);
    corner += n;
  }
}

// The parallel pass: each block of faces writes its own vertices (those
// whose first use it holds) and its own triangles' indices.
void MeshBuilder::fill_faces() {
  const ObjElements& f = model_.faces;
  std::vector<std::size_t> fanned(blocks_.size(), 0);
  parallel_for(blocks_.size(), threads_, [&](std::size_t b) {
    const std::size_t face_end = std::min(f.count(), blocks_[b].first_face + faces_per_block);
    std::size_t corner = blocks_[b].first_corner, index = blocks_[b].first_index, run = blocks_[b].first_run;
    std::vector<glm::vec3> polygon;
    std::vector<std::uint32_t> local, vertices;
    const bool has_texcoords = !f.texcoord_indices.empty(), has_normals = !f.normal_indices.empty();
    for (std::size_t e = blocks_[b].first_face; e < face_end; ++e) {
      const std::size_t n = f.sizes[e];
      const std::uint32_t* corner_vertex = mesh_.indices.data() + index;
      if (n < 3) {
        corner += n;
        continue;
      }
      polygon.clear();
      for (std::size_t c = 0; c < n; ++c) polygon.push_back(model_.positions[f.position_indices[corner + c]]);
      bool writes_vertices = false;
      for (std::size_t c = 0; c < n; ++c) writes_vertices |= corner_is_first_[corner + c] != 0;
      if (writes_vertices) {
        const std::uint32_t smoothing = f.runs.empty() ? 0 : run_of(f, e, run).smoothing;
        std::optional<glm::vec3> face_normal;  // only flat-shaded corners need it
        for (std::size_t k = corner; k < corner + n; ++k) {
          if (corner_is_first_[k] == 0) continue;
          const std::uint32_t position = f.position_indices[k];
          const std::uint32_t texcoord = has_texcoords ? f.texcoord_indices[k] : no_index;
          const std::uint32_t normal = has_normals ? f.normal_indices[k] : no_index;
          glm::vec3 value;
          if (normal != no_index) {
            value = model_.normals[normal];
          } else if (smoothing != 0) {
            value = smooth_sums_[smoothing_entry(position, smoothing)];
          } else {
            if (!face_normal) {
              const glm::vec3 sum = newell_normal(polygon);
              const float length = glm::length(sum);
              face_normal = length > 0.0f ? sum / length : glm::vec3(0.0f, 0.0f, 1.0f);
            }
            value = *face_normal;
          }
          set_vertex(corner_vertex[k - corner], position, texcoord, value);
        }
      }
      if (n > 3) {  // a triangle's indices are its corners already
        local.clear();
        if (!triangulate_polygon(polygon, local)) ++fanned[b];
        vertices.assign(corner_vertex, corner_vertex + n);
        for (std::size_t i = 0; i < local.size(); ++i) mesh_.indices[index + i] = vertices[local[i]];
      }
      index += triangle_indices(n);
      corner += n;
    }
  });
  std::size_t total = 0;
  for (const std::size_t count : fanned) total += count;
  if (total > 0 && warnings_ != nullptr) {
    warnings_->push_back(std::to_string(total) + " concave faces were too large to ear-clip and were fanned");
  }
}

void MeshBuilder::polylines(const ObjElements& elements, geometry::Primitive type) {
  std::size_t corner = 0, run = 0;
  std::vector<std::uint32_t> ids;
  for (std::size_t e = 0; e < elements.count(); ++e) {
    const std::size_t n = elements.sizes[e];
    open_range(type, run_of(elements, e, run), mesh_.indices.size());
    ids.clear();
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t k = corner + c;
      const std::uint32_t position = elements.position_indices[k];
      const std::uint32_t texcoord = elements.texcoord_indices.empty() ? no_index : elements.texcoord_indices[k];
      const std::uint32_t normal = elements.normal_indices.empty() ? no_index : elements.normal_indices[k];
      // GL's current normal starts as (0, 0, 1).
      const auto [vertex, first] = normal != no_index ? assign(position, texcoord, NormalSource::from_file, normal)
                                                      : assign(position, texcoord, NormalSource::gl_default, 0);
      if (first) {
        mesh_.positions.emplace_back();
        mesh_.normals.emplace_back();
        if (has_texcoords_) mesh_.texcoords.emplace_back();
        if (has_colors_) mesh_.colors.emplace_back();
        set_vertex(vertex, position, texcoord, normal != no_index ? model_.normals[normal] : glm::vec3(0, 0, 1));
      }
      ids.push_back(vertex);
    }
    if (type == geometry::Primitive::lines) {
      for (std::size_t i = 0; i + 1 < n; ++i) {
        mesh_.indices.push_back(ids[i]);
        mesh_.indices.push_back(ids[i + 1]);
      }
      mesh_.ranges.back().count += static_cast<std::uint32_t>(2 * (n - 1));
    } else {
      mesh_.indices.insert(mesh_.indices.end(), ids.begin(), ids.end());
      mesh_.ranges.back().count += static_cast<std::uint32_t>(n);
    }
    corner += n;
  }
}

// Objects and groups become named runs of consecutive ranges.
void add_parts(const std::vector<std::uint32_t>& ids, const std::vector<std::string>& names,
               std::vector<geometry::MeshPart>& parts) {
  for (std::size_t r = 0; r < ids.size();) {
    std::size_t end = r + 1;
    while (end < ids.size() && ids[end] == ids[r]) ++end;
    if (ids[r] != no_index) {
      parts.push_back({names[ids[r]], static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(end - r)});
    }
    r = end;
  }
}

geometry::Mesh MeshBuilder::build() {
  smoothing_normals();
  // Line and point corners add at most one vertex and two indices each.
  const std::size_t other_corners = model_.lines.corner_count() + model_.points.corner_count();
  for (const std::uint32_t n : model_.faces.sizes) face_indices_ += triangle_indices(n);
  reserve_huge(mesh_.indices, face_indices_ + 2 * other_corners);
  reserve_huge(corner_is_first_, model_.faces.corner_count());
  prefault({first_bytes(mesh_.indices, face_indices_), first_bytes(corner_is_first_, model_.faces.corner_count())},
           threads_);
  mesh_.indices.resize(face_indices_);
  corner_is_first_.resize(model_.faces.corner_count());
  assign_face_corners();
  const std::size_t vertex_capacity = vertex_count_ + other_corners;
  reserve_huge(mesh_.positions, vertex_capacity);
  reserve_huge(mesh_.normals, vertex_capacity);
  if (has_texcoords_) reserve_huge(mesh_.texcoords, vertex_capacity);
  if (has_colors_) reserve_huge(mesh_.colors, vertex_capacity);
  prefault({first_bytes(mesh_.positions, vertex_count_), first_bytes(mesh_.normals, vertex_count_),
            first_bytes(mesh_.texcoords, has_texcoords_ ? vertex_count_ : 0),
            first_bytes(mesh_.colors, has_colors_ ? vertex_count_ : 0)},
           threads_);
  mesh_.positions.resize(vertex_count_);
  mesh_.normals.resize(vertex_count_);
  if (has_texcoords_) mesh_.texcoords.resize(vertex_count_);
  if (has_colors_) mesh_.colors.resize(vertex_count_);
  fill_faces();
  corner_is_first_ = {};
  polylines(model_.lines, geometry::Primitive::lines);
  polylines(model_.points, geometry::Primitive::points);
  mesh_.materials = model_.materials;
  if (uses_default_material_) {
    geometry::MeshMaterial fallback;
    fallback.name = "default";
    mesh_.materials.push_back(fallback);
  }
  add_parts(range_objects_, model_.objects, mesh_.objects);
  add_parts(range_groups_, model_.groups, mesh_.groups);
  return std::move(mesh_);
}

}  // namespace

geometry::Mesh to_mesh(const ObjModel& model, std::vector<std::string>* warnings, unsigned threads) {
  MeshBuilder builder(model, warnings, threads);
  return builder.build();
}

ModelStats obj_stats(const ObjModel& model) {
  ModelStats stats;
  stats.format = "Wavefront OBJ";
  stats.vertices = model.positions.size();
  stats.texcoords = model.texcoords.size();
  stats.normals = model.normals.size();
  for (const std::uint32_t n : model.faces.sizes) {
    stats.faces_by_degree[n] += 1;
    stats.triangles += n - 2;
  }
  stats.faces = model.faces.count();
  stats.lines = model.lines.count();
  for (const std::uint32_t n : model.lines.sizes) stats.line_segments += n - 1;
  stats.points = model.points.corner_count();
  stats.objects = model.objects;
  stats.groups = model.groups;
  for (const geometry::MeshMaterial& m : model.materials) stats.materials.push_back(m.name);
  if (!model.positions.empty()) {
    stats.has_bounds = true;
    stats.bounds_min = stats.bounds_max = model.positions.front();
    for (const glm::vec3& p : model.positions) {
      stats.bounds_min = glm::min(stats.bounds_min, p);
      stats.bounds_max = glm::max(stats.bounds_max, p);
    }
  }
  stats.warnings = model.warnings;
  return stats;
}

}  // namespace glint::io
