// OBJ reading: chunking, the parallel parse, joining chunks in file order,
// index checks, and the material libraries. (About 750 lines: the chunk
// hand-off between threads and the join that renumbers relative indices
// depend on each other's invariants; the per-chunk parser is obj_chunk.cpp.)

#include <glint/io/obj.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <unordered_map>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glint/core/input_file.h>
#include <glint/core/memory.h>
#include <glint/core/parallel.h>
#include <glint/io/mtl.h>

#include "obj_chunk.h"

namespace glint::io {
namespace detail {

std::vector<std::string> format_messages(std::vector<LocatedMessage> messages, const char* data, std::size_t size,
                                         const std::string& name, std::size_t limit, std::size_t dropped) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const LocatedMessage& a, const LocatedMessage& b) { return a.offset < b.offset; });
  std::vector<std::string> out;
  LineCounter lines(data, size);
  for (const LocatedMessage& m : messages) {
    if (out.size() >= limit) {
      ++dropped;
      continue;
    }
    out.push_back(name + ":" + lines.where(m.offset) + ": " + m.what);
  }
  if (dropped > 0) out.push_back(name + ": " + std::to_string(dropped) + " more warnings not shown");
  return out;
}

}  // namespace detail

namespace {

using namespace detail;

constexpr const char* element_word[3] = {"face", "line", "point"};
constexpr const char* attribute_word[3] = {"", "texture coordinate ", "normal "};
constexpr const char* attribute_plural[3] = {"vertices", "texture coordinates", "normals"};

// A file's bytes: mapped read-only, or held in memory.
class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() {
    if (data_ != nullptr) munmap(data_, size_);
    if (fd_ >= 0) ::close(fd_);
  }
  Status open(const std::string& path) {
    auto file = open_regular_file(path);
    if (!file) return file.error();
    const int fd = ::fcntl(::fileno(file->get()), F_DUPFD_CLOEXEC, 0);
    struct stat info {};
    if (fd < 0 || fstat(fd, &info) != 0) {
      if (fd >= 0) ::close(fd);
      return make_error(std::string("cannot open: ") + std::strerror(errno), path);
    }
    size_ = static_cast<std::size_t>(info.st_size);
    if (size_ > 0) {
      void* mapped = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
      if (mapped == MAP_FAILED) {
        ::close(fd);
        size_ = 0;
        return make_error(std::string("cannot map: ") + std::strerror(errno), path);
      }
      data_ = static_cast<char*>(mapped);
    }
    fd_ = fd;
    return {};
  }
  [[nodiscard]] const char* data() const { return data_; }
  [[nodiscard]] std::size_t size() const { return size_; }
  // Copies [offset, offset + bytes) of the file into out. The parse reads the
  // text this way, into a buffer that stays in cache, rather than through the
  // mapping: the kernel copies from its page cache faster than a process can
  // fault, map and later unmap those pages (the mapping serves to place
  // messages, which rarely touches it).
  [[nodiscard]] bool read_at(std::size_t offset, std::size_t bytes, char* out) const {
    while (bytes > 0) {
      const ssize_t got = pread(fd_, out, bytes, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;
      out += got;
      offset += static_cast<std::size_t>(got);
      bytes -= static_cast<std::size_t>(got);
    }
    return true;
  }
  // Drops the resident pages of [0, upto): placing messages reads lines
  // through the mapping.
  void release(std::size_t upto) const {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = upto / page * page;
    if (data_ != nullptr && bytes > 0) madvise(data_, bytes, MADV_DONTNEED);
  }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
  int fd_ = -1;
};

// UTF-16 text (with its byte-order mark) as UTF-8; OBJ keywords are ASCII.
std::string utf16_to_utf8(std::string_view text, bool big_endian) {
  std::string out;
  out.reserve(text.size() / 2);
  for (std::size_t i = 2; i + 1 < text.size(); i += 2) {
    const auto b0 = static_cast<unsigned char>(text[i]), b1 = static_cast<unsigned char>(text[i + 1]);
    char32_t unit = big_endian ? (char32_t(b0) << 8 | b1) : (char32_t(b1) << 8 | b0);
    if (unit >= 0xD800 && unit <= 0xDBFF && i + 3 < text.size()) {
      const auto c0 = static_cast<unsigned char>(text[i + 2]), c1 = static_cast<unsigned char>(text[i + 3]);
      const char32_t low = big_endian ? (char32_t(c0) << 8 | c1) : (char32_t(c1) << 8 | c0);
      if (low >= 0xDC00 && low <= 0xDFFF) {
        unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
        i += 2;
      }
    }
    if (unit < 0x80) {
      out += static_cast<char>(unit);
    } else if (unit < 0x800) {
      out += static_cast<char>(0xC0 | (unit >> 6));
      out += static_cast<char>(0x80 | (unit & 0x3F));
    } else if (unit < 0x10000) {
      out += static_cast<char>(0xE0 | (unit >> 12));
      out += static_cast<char>(0x80 | ((unit >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (unit & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (unit >> 18));
      out += static_cast<char>(0x80 | ((unit >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((unit >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (unit & 0x3F));
    }
  }
  return out;
}

// Chunk boundaries: each chunk starts at a line that does not continue the
// one before it (a line ending in a backslash is joined to the next). The
// text around each boundary is read through `read(offset, bytes, out)`, a
// few KiB per chunk: a scan through the file's mapping made the pages it
// touched resident in the process (about half of a 293 MB file for one
// touch per 256 KiB: the kernel maps more than the page touched), and they
// counted in its peak memory.
//
// The first such line after each multiple of chunk_bytes starts a chunk
// (whether a newline ends a line that continues is seen from the bytes
// before it alone, so each boundary is found on its own). The multiples are
// shared out in runs, a run per thread (finding them took 2 to 4% of a
// two-thread load on one thread); within a run, a multiple that lies
// before the boundary found last is passed over, so a line of any length
// is read at most once per thread. A failed read ends its run's boundaries
// there; reading the chunk that holds that part then reports the failure.
template <class Read>
std::vector<std::size_t> chunk_starts(std::size_t size, std::size_t chunk_bytes, unsigned threads, const Read& read) {
  constexpr std::size_t context = 2;  // the bytes before a '\n' that say whether it ends a continued line
  chunk_bytes = std::max<std::size_t>(chunk_bytes, 1);
  // The first line start after `from` (size when none, or the read failed).
  const auto line_start_after = [&](std::size_t from_offset, std::vector<char>& window) {
    std::size_t p = from_offset;
    while (p < size) {
      const std::size_t from = p - std::min(p, context);
      const std::size_t bytes = std::min(window.size(), size - from);
      if (!read(from, bytes, window.data())) return size;
      const char* w = window.data();
      const void* found = std::memchr(w + (p - from), '\n', bytes - (p - from));
      if (found == nullptr) {
        p = from + bytes;
        continue;
      }
      const std::size_t newline = static_cast<std::size_t>(static_cast<const char*>(found) - w);
      std::size_t before = newline;
      if (before > 0 && w[before - 1] == '\r') --before;
      p = from + newline + 1;
      if (from + before == 0 || w[before - 1] != '\\') return p;
    }
    return size;
  };
  const std::size_t multiples = (size - std::min(size, std::size_t{1})) / chunk_bytes;  // those below size
  std::vector<std::size_t> found(multiples, size);
  const std::size_t runs = std::clamp<std::size_t>(multiples / 64, 1, threads);
  parallel_for(runs, static_cast<unsigned>(runs), [&](std::size_t run) {
    std::vector<char> window(std::size_t{4} << 10);
    std::size_t last = 0;
    for (std::size_t k = multiples * run / runs; k < multiples * (run + 1) / runs; ++k) {
      const std::size_t at = (k + 1) * chunk_bytes;
      found[k] = last > at ? last : line_start_after(at, window);
      last = found[k];
    }
  });
  std::vector<std::size_t> starts{0};
  for (const std::size_t start : found) {
    if (start < size && start > starts.back()) starts.push_back(start);
  }
  starts.push_back(size);
  return starts;
}

// Reserves the most a vector can need for the bytes still to come: the
// pages are only touched as the data arrives, so an overestimate costs
// address space, not memory, and no reallocation copies the data.
template <class T>
void reserve_for(std::vector<T>& v, std::size_t needed, std::size_t remaining_bytes, std::size_t bytes_per_item) {
  if (v.capacity() >= needed) return;
  const std::size_t bound = needed + remaining_bytes / bytes_per_item;
  try {
    v.reserve(bound);
  } catch (const std::bad_alloc&) {
    v.reserve(std::max(needed, v.size() * 2));
  } catch (const std::length_error&) {
    v.reserve(std::max(needed, v.size() * 2));
  }
  // Large outputs are written once, front to back: huge pages make that
  // 512 times fewer page faults (the kernel zeroes 2 MiB at a time).
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from, std::size_t remaining_bytes, std::size_t bytes_per_item) {
  if (from.empty()) return;
  reserve_for(to, to.size() + from.size(), remaining_bytes, bytes_per_item);
  to.insert(to.end(), from.begin(), from.end());
}

// The output arrays a chunk's join appends to, in this order: positions,
// texcoords, normals, then each element kind's position, texcoord and
// normal indices and sizes. (Weights and colours, rare, are left out.)
constexpr std::size_t output_arrays = 3 + 3 * 4;

// Where one output array's storage lies, as the joining thread last left it.
struct OutputArea {
  char* data = nullptr;
  std::size_t used = 0, bytes = 0;  // its size and capacity, in bytes
};

std::array<OutputArea, output_arrays> output_areas(ObjModel& m) {
  std::array<OutputArea, output_arrays> areas;
  const auto area = [](auto& v) {
    return OutputArea{reinterpret_cast<char*>(v.data()), v.size() * sizeof(v[0]), v.capacity() * sizeof(v[0])};
  };
  areas[0] = area(m.positions);
  areas[1] = area(m.texcoords);
  areas[2] = area(m.normals);
  ObjElements* lists[3] = {&m.faces, &m.lines, &m.points};
  for (std::size_t kind = 0; kind < 3; ++kind) {
    areas[3 + 4 * kind] = area(lists[kind]->position_indices);
    areas[4 + 4 * kind] = area(lists[kind]->texcoord_indices);
    areas[5 + 4 * kind] = area(lists[kind]->normal_indices);
    areas[6 + 4 * kind] = area(lists[kind]->sizes);
  }
  return areas;
}

// The items a chunk's join appends to each output array, and their sizes.
std::array<std::size_t, output_arrays> appended_items(const ChunkResult& chunk) {
  std::array<std::size_t, output_arrays> items{chunk.positions.size(), chunk.texcoords.size(), chunk.normals.size()};
  for (std::size_t kind = 0; kind < 3; ++kind) {
    const std::size_t corners = chunk.elements[kind].indices[position_attribute].size();
    items[3 + 4 * kind] = items[4 + 4 * kind] = items[5 + 4 * kind] = corners;
    items[6 + 4 * kind] = chunk.elements[kind].sizes.size();
  }
  return items;
}
constexpr std::array<std::size_t, output_arrays> output_item_bytes{
    sizeof(glm::vec3), sizeof(glm::vec2), sizeof(glm::vec3), 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4};

// A byte range of an output array that a chunk's join will write.
struct OutputRange {
  OutputArea area;
  std::size_t from = 0, to = 0;
};

// Faults in the pages of a range before the join writes it, so that the
// kernel clears them in the thread that parsed the chunk: the join runs on
// one thread at a time, and its first touch of fresh pages was most of its
// work. MADV_POPULATE_WRITE changes no byte, so a range of storage that the
// join has since moved (a reallocation) is harmless; a kernel without it
// (before Linux 5.14) refuses, and the join faults the pages as before.
void prefault(const OutputRange& range) {
  if (range.area.data == nullptr || range.to > range.area.bytes || range.to <= range.from) return;
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(range.area.data + range.from) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(range.area.data + range.to);
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
}

// Returns the untouched pages past an output array's last item, up to its
// huge page's end, to the kernel: a huge page is cleared and counted whole
// once touched, so an array that has stopped growing would keep up to 2 MiB
// it never uses. Past its size an array holds no items, so nothing is lost;
// were it to grow again, those pages are faulted in again, 4 KiB at a time.
void release_huge_page_tail(const OutputArea& area) {
  constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto data = reinterpret_cast<std::uintptr_t>(area.data);
  const std::uintptr_t from = (data + area.used + page - 1) & ~(page - 1);
  const std::uintptr_t to = std::min((data + area.used + huge_page - 1) & ~(huge_page - 1),
                                     (data + area.bytes) & ~(page - 1));
  if (area.data != nullptr && to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
}

// Keeps an output array's last huge page from being cleared and counted
// whole when its end will fall early in it: when a chunk's range first
// reaches into a 2 MiB page where, at that chunk's density of items, the
// array will end (`estimated_end`, bytes), that page is given 4 KiB pages.
// A guess, only for memory: if the array grows past that page after all,
// the page was faulted in 4 KiB at a time, and nothing else differs.
void avoid_partial_last_huge_page(const OutputArea& area, std::size_t from, std::size_t to,
                                  std::size_t estimated_end) {
  constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
  if (area.data == nullptr || to > area.bytes || to <= from) return;
  const auto data = reinterpret_cast<std::uintptr_t>(area.data);
  const std::uintptr_t last = (data + to - 1) & ~(huge_page - 1);
  const bool fresh = from == 0 || last > ((data + from - 1) & ~(huge_page - 1));
  // Only whole 2 MiB pages of the array are given huge pages (advise_huge_pages).
  if (!fresh || last < data || last + huge_page > data + area.bytes) return;
  if (data + estimated_end < last || data + estimated_end >= last + huge_page) return;
  madvise(reinterpret_cast<void*>(last), huge_page, MADV_NOHUGEPAGE);
}

// Where an array that holds `items` after a chunk of `chunk_bytes` that
// added `added` will end, if the `remaining` bytes hold items as densely.
std::size_t estimated_end(std::size_t items, std::size_t added, std::size_t chunk_bytes, std::size_t remaining,
                          std::size_t item_bytes) {
  const double density = chunk_bytes > 0 ? static_cast<double>(added) / static_cast<double>(chunk_bytes) : 0.0;
  return (items + static_cast<std::size_t>(density * static_cast<double>(remaining))) * item_bytes;
}

// The largest index of each element kind and attribute, kept so that the
// check after the join scans the index arrays only when one is out of
// range: positions hold their largest index, texture coordinates and
// normals their largest index + 1 (wrapping, so that an absent one,
// no_index, counts as 0), as Reader::bad_index compares them.
struct IndexBounds {
  std::uint32_t bound[3][3] = {};  // by ElementKind, then Attribute

  void include(ElementKind kind, Attribute attribute, std::uint32_t index) {
    std::uint32_t& b = bound[kind][attribute];
    b = std::max(b, attribute == position_attribute ? index : static_cast<std::uint32_t>(index + 1u));
  }
};

// A chunk's bounds, taken by the thread that parsed it, while the chunk is
// in its cache (the check's scan of the joined arrays ran on one thread).
// Relative indices are 0 here until the join sets them, and it includes them.
IndexBounds index_bounds(const ChunkResult& chunk) {
  IndexBounds bounds;
  for (std::size_t kind = 0; kind < 3; ++kind) {
    for (std::size_t a = 0; a < 3; ++a) {
      std::uint32_t b = 0;
      if (a == position_attribute) {
        for (const std::uint32_t index : chunk.elements[kind].indices[a]) b = std::max(b, index);  // vectorised
      } else {
        for (const std::uint32_t index : chunk.elements[kind].indices[a]) b = std::max(b, index + 1u);
      }
      bounds.bound[kind][a] = b;
    }
  }
  return bounds;
}

struct ChunkBases {
  std::size_t begin = 0, end = 0;
  std::size_t vertex_base[3] = {0, 0, 0};  // by Attribute
  std::size_t corner_base[3] = {0, 0, 0};  // by ElementKind
};

// An index found bad after the chunks are joined (out of range, or a
// relative one reaching before the first vertex).
struct BadCorner {
  ElementKind kind;
  Attribute attribute;
  std::size_t corner;  // global corner slot
};

// Written for a relative index that reaches before the first vertex: never a
// valid index, since counts stay below no_index - 1.
constexpr std::uint32_t before_first = no_index - 1;

class Reader {
 public:
  Reader(const char* data, std::size_t size, std::string name, const ObjOptions& options, const MappedFile* mapped)
      : data_(data),
        size_(size),
        name_(std::move(name)),
        options_(options),
        mapped_(mapped),
        skip_(options.on_bad_element == BadElementPolicy::skip) {}

  Result<ObjModel> run(const std::string& base_dir);

 private:
  Status merge(const ChunkResult& chunk, const IndexBounds& chunk_bounds, ChunkBases& bases);
  Status check_indices();
  bool bad_index(Attribute attribute, std::uint32_t index) const;
  // Checks one element kind's indices: the first bad one (fail policy), or
  // none after dropping or repairing the bad ones (skip policy).
  std::optional<LocatedMessage> check_kind(ElementKind kind);
  LocatedMessage describe(const BadCorner& bad);
  void drop_elements(ElementKind kind, const std::vector<bool>& bad);
  Status read_materials(const std::string& base_dir);
  Error error_at(std::size_t offset, const std::string& what) const {
    LineCounter lines(data_, size_);
    return make_error(what, name_ + ":" + lines.where(offset));
  }

  const char* data_;
  std::size_t size_;
  std::string name_;
  const ObjOptions& options_;
  const MappedFile* mapped_;
  bool skip_;
  ObjModel model_;
  std::vector<ChunkBases> chunks_;
  std::vector<LocatedMessage> warnings_;
  std::size_t dropped_warnings_ = 0;
  std::size_t warned_ = 0;  // index warnings given in full
  std::vector<LocatedMessage> mtllibs_;
  std::size_t unknown_statements_ = 0, first_unknown_offset_ = 0;
  std::vector<std::string> material_names_;
  std::vector<std::string> extra_warnings_;  // already formatted (from the MTL files)
  std::unordered_map<std::string, std::uint32_t> object_ids_, group_ids_, material_ids_;
  ObjRun state_;  // the state where the chunks so far end
  std::size_t parsed_bytes_ = 0;
  IndexBounds bounds_;  // of all the joined indices
  // For prefaulting (guarded by run's mutex): the output arrays' storage
  // after the last join, and the items of the chunks counted so far, the
  // leading chunks that have all been parsed.
  std::array<OutputArea, output_arrays> areas_{};
  std::array<std::size_t, output_arrays> counted_items_{};
  std::size_t counted_ = 0;
  // Whether each output array has grown, and whether its tail was released
  // (once: the first chunk that adds nothing to an array that has grown).
  std::array<bool, output_arrays> grown_{}, released_{};
  bool prefaulting_ = false;  // set by run: more than one thread
};

std::uint32_t resolve_name(std::uint32_t local, std::uint32_t current, const std::vector<std::string>& names,
                           std::unordered_map<std::string, std::uint32_t>& ids, std::vector<std::string>& global) {
  if (local == inherit) return current;
  if (local == no_index) return no_index;
  auto [it, inserted] = ids.try_emplace(names[local], static_cast<std::uint32_t>(global.size()));
  if (inserted) global.push_back(names[local]);
  return it->second;
}

Status Reader::merge(const ChunkResult& chunk, const IndexBounds& chunk_bounds, ChunkBases& bases) {
  ObjModel& m = model_;
  const std::size_t remaining = size_ - std::min(size_, parsed_bytes_);
  bases.vertex_base[position_attribute] = m.positions.size();
  bases.vertex_base[texcoord_attribute] = m.texcoords.size();
  bases.vertex_base[normal_attribute] = m.normals.size();
  // Optional per-vertex arrays appear at their first use, filled with defaults before it.
  const bool has_weights = !m.weights.empty() || !chunk.weights.empty();
  const bool has_colors = !m.colors.empty() || !chunk.colors.empty();
  if (has_weights && m.weights.empty()) m.weights.assign(m.positions.size(), 1.0f);
  if (has_colors && m.colors.empty()) m.colors.assign(m.positions.size(), glm::vec3(1.0f));
  if (!prefaulting_) {
    // On one thread the join is the first to touch the outputs' pages.
    const std::array<std::size_t, output_arrays> adding = appended_items(chunk);
    const std::array<OutputArea, output_arrays> before = output_areas(m);
    for (std::size_t a = 0; a < output_arrays; ++a) {
      const std::size_t to = before[a].used + adding[a] * output_item_bytes[a];
      avoid_partial_last_huge_page(before[a], before[a].used, to,
                                   estimated_end(to / output_item_bytes[a], adding[a], bases.end - bases.begin,
                                                 remaining, output_item_bytes[a]));
    }
  }
  // Minimum bytes per item bound the reservations: "v 1 2 3\n", "vt 1\n", "vn 1 2 3\n", "f 1 2 3\n".
  append(m.positions, chunk.positions, remaining, 8);
  if (has_weights) {
    if (chunk.weights.empty()) {
      m.weights.resize(m.positions.size(), 1.0f);
    } else {
      append(m.weights, chunk.weights, remaining, 8);
    }
  }
  if (has_colors) {
    if (chunk.colors.empty()) {
      m.colors.resize(m.positions.size(), glm::vec3(1.0f));
    } else {
      append(m.colors, chunk.colors, remaining, 8);
    }
  }
  append(m.texcoords, chunk.texcoords, remaining, 5);
  append(m.normals, chunk.normals, remaining, 9);
  if (m.positions.size() >= no_index || m.texcoords.size() >= no_index || m.normals.size() >= no_index) {
    return make_error("more than 4294967294 vertices, texture coordinates or normals", name_);
  }

  // Every name is kept in first-use order, also those no element uses (an `o` with no faces).
  for (const std::string& n : chunk.object_names) resolve_name(0, 0, {n}, object_ids_, m.objects);
  for (const std::string& n : chunk.group_names) resolve_name(0, 0, {n}, group_ids_, m.groups);
  for (const std::string& n : chunk.material_names) resolve_name(0, 0, {n}, material_ids_, material_names_);

  const std::uint32_t object_start = state_.object, group_start = state_.group, material_start = state_.material,
                      smoothing_start = state_.smoothing;
  ObjElements* lists[3] = {&m.faces, &m.lines, &m.points};
  for (int kind = 0; kind < 3; ++kind) {
    const ChunkElements& from = chunk.elements[kind];
    ObjElements& to = *lists[kind];
    const std::size_t corner_base = to.position_indices.size();
    const std::size_t element_base = to.sizes.size();
    bases.corner_base[kind] = corner_base;
    if (from.sizes.empty()) continue;
    append(to.position_indices, from.indices[position_attribute], remaining, 2);
    std::vector<std::uint32_t>* optional[2] = {&to.texcoord_indices, &to.normal_indices};
    for (int a = 1; a < 3; ++a) {
      std::vector<std::uint32_t>& list = *optional[a - 1];
      const auto& source = from.indices[a];
      if (list.empty() && source.empty()) continue;
      if (list.empty()) list.assign(corner_base, no_index);
      if (source.empty()) {
        reserve_for(list, to.position_indices.size(), remaining, 2);
        list.resize(to.position_indices.size(), no_index);
      } else {
        append(list, source, remaining, 2);
      }
    }
    append(to.sizes, from.sizes, remaining, 8);
    if (to.position_indices.size() >= no_index || to.sizes.size() >= no_index) {
      return make_error(std::string("more than 4294967294 ") + element_word[kind] + " corners", name_);
    }
    for (const RelativeIndex& r : from.relative) {
      const std::int64_t target = static_cast<std::int64_t>(bases.vertex_base[r.attribute]) + r.local;
      const std::size_t slot = corner_base + r.corner;
      std::vector<std::uint32_t>& list = r.attribute == position_attribute   ? to.position_indices
                                         : r.attribute == texcoord_attribute ? to.texcoord_indices
                                                                             : to.normal_indices;
      list[slot] = target < 0 ? before_first : static_cast<std::uint32_t>(target);
      bounds_.include(static_cast<ElementKind>(kind), r.attribute, list[slot]);
    }
    for (int a = 0; a < 3; ++a) {
      bounds_.include(static_cast<ElementKind>(kind), static_cast<Attribute>(a),
                      a == position_attribute ? chunk_bounds.bound[kind][a] : chunk_bounds.bound[kind][a] - 1u);
    }
    for (const ChunkRun& run : from.runs) {
      ObjRun resolved;
      resolved.first_element = static_cast<std::uint32_t>(element_base + run.first_element);
      resolved.object = resolve_name(run.object, object_start, chunk.object_names, object_ids_, m.objects);
      resolved.group = resolve_name(run.group, group_start, chunk.group_names, group_ids_, m.groups);
      resolved.material =
          resolve_name(run.material, material_start, chunk.material_names, material_ids_, material_names_);
      resolved.smoothing = run.smoothing == inherit ? smoothing_start : run.smoothing;
      if (!to.runs.empty()) {
        const ObjRun& last = to.runs.back();
        if (last.object == resolved.object && last.group == resolved.group && last.material == resolved.material &&
            last.smoothing == resolved.smoothing) {
          continue;
        }
      }
      to.runs.push_back(resolved);
    }
  }
  const ChunkRun& end_state = chunk.final_state;
  state_.object = resolve_name(end_state.object, object_start, chunk.object_names, object_ids_, m.objects);
  state_.group = resolve_name(end_state.group, group_start, chunk.group_names, group_ids_, m.groups);
  state_.material =
      resolve_name(end_state.material, material_start, chunk.material_names, material_ids_, material_names_);
  state_.smoothing = end_state.smoothing == inherit ? smoothing_start : end_state.smoothing;

  // Files written as all vertices, then all faces (Blender's way) stop
  // growing the vertex arrays for good at the first chunk of faces.
  const std::array<std::size_t, output_arrays> items = appended_items(chunk);
  const std::array<OutputArea, output_arrays> areas = output_areas(m);
  for (std::size_t a = 0; a < output_arrays; ++a) {
    if (items[a] > 0) {
      grown_[a] = true;
    } else if (grown_[a] && !released_[a]) {
      released_[a] = true;
      release_huge_page_tail(areas[a]);
    }
  }

  warnings_.insert(warnings_.end(), chunk.warnings.begin(), chunk.warnings.end());
  dropped_warnings_ += chunk.dropped_warnings;
  mtllibs_.insert(mtllibs_.end(), chunk.mtllibs.begin(), chunk.mtllibs.end());
  if (chunk.unknown_statements > 0 && unknown_statements_ == 0) first_unknown_offset_ = chunk.first_unknown_offset;
  unknown_statements_ += chunk.unknown_statements;
  return {};
}

// Re-reads the chunk holding a bad corner to say where it was written.
LocatedMessage Reader::describe(const BadCorner& bad) {
  std::size_t chunk = 0;
  while (chunk + 1 < chunks_.size() && chunks_[chunk + 1].corner_base[bad.kind] <= bad.corner) ++chunk;
  const ChunkBases& bases = chunks_[chunk];
  ChunkParser parser(skip_, 0);
  ChunkResult result;
  parser.locate(data_ + bases.begin, data_ + bases.end, bases.begin,
                {bad.kind, static_cast<std::uint32_t>(bad.corner - bases.corner_base[bad.kind])}, result);
  // The token is "v/vt/vn"; name the part that is wrong.
  std::string index = result.located_token;
  for (int part = 0; part < bad.attribute; ++part) {
    const std::size_t slash = index.find('/');
    index = slash == std::string::npos ? std::string() : index.substr(slash + 1);
  }
  index = index.substr(0, index.find('/'));
  const std::size_t count = bad.attribute == position_attribute   ? model_.positions.size()
                            : bad.attribute == texcoord_attribute ? model_.texcoords.size()
                                                                  : model_.normals.size();
  std::string what;
  if (!index.empty() && index[0] == '-') {
    const std::size_t before = bases.vertex_base[bad.attribute] + result.located_before[bad.attribute];
    what = std::string(element_word[bad.kind]) + " " + attribute_word[bad.attribute] + "index " + index +
           " reaches before the first of the " + std::to_string(before) + " " + attribute_plural[bad.attribute] +
           " defined above it";
  } else {
    what = std::string(element_word[bad.kind]) + " " + attribute_word[bad.attribute] + "index " + index +
           " is out of range (the file has " + std::to_string(count) + " " + attribute_plural[bad.attribute] + ")";
  }
  return {result.located ? result.located_offset : bases.begin, what};
}

void Reader::drop_elements(ElementKind kind, const std::vector<bool>& bad) {
  ObjElements& e = kind == face_kind ? model_.faces : kind == line_kind ? model_.lines : model_.points;
  std::size_t read_corner = 0, write_corner = 0, write_element = 0;
  std::vector<ObjRun> runs;
  std::size_t run = 0;
  for (std::size_t i = 0; i < e.sizes.size(); ++i) {
    while (run < e.runs.size() && e.runs[run].first_element <= i) {
      ObjRun moved = e.runs[run++];
      moved.first_element = static_cast<std::uint32_t>(write_element);
      if (!runs.empty() && runs.back().first_element == moved.first_element) runs.pop_back();
      runs.push_back(moved);
    }
    const std::size_t n = e.sizes[i];
    if (!bad[i]) {
      for (std::size_t c = 0; c < n; ++c) {
        e.position_indices[write_corner + c] = e.position_indices[read_corner + c];
        if (!e.texcoord_indices.empty()) e.texcoord_indices[write_corner + c] = e.texcoord_indices[read_corner + c];
        if (!e.normal_indices.empty()) e.normal_indices[write_corner + c] = e.normal_indices[read_corner + c];
      }
      e.sizes[write_element++] = static_cast<std::uint32_t>(n);
      write_corner += n;
    }
    read_corner += n;
  }
  e.sizes.resize(write_element);
  e.position_indices.resize(write_corner);
  if (!e.texcoord_indices.empty()) e.texcoord_indices.resize(write_corner);
  if (!e.normal_indices.empty()) e.normal_indices.resize(write_corner);
  while (!runs.empty() && runs.back().first_element >= write_element) runs.pop_back();
  e.runs = std::move(runs);
}

bool Reader::bad_index(Attribute attribute, std::uint32_t index) const {
  // For texcoords and normals no_index + 1 wraps to 0, so absent ones pass.
  const std::size_t count = attribute == position_attribute   ? model_.positions.size()
                            : attribute == texcoord_attribute ? model_.texcoords.size()
                                                              : model_.normals.size();
  const auto limit = static_cast<std::uint32_t>(count);
  return attribute == position_attribute ? index >= limit : static_cast<std::uint32_t>(index + 1u) > limit;
}

std::optional<LocatedMessage> Reader::check_kind(ElementKind kind) {
  ObjElements& e = kind == face_kind ? model_.faces : kind == line_kind ? model_.lines : model_.points;
  std::vector<std::uint32_t>* arrays[3] = {&e.position_indices, &e.texcoord_indices, &e.normal_indices};
  bool any_bad = false;
  for (int a = 0; a < 3; ++a) {
    const std::uint32_t bound = bounds_.bound[kind][a];
    any_bad |= a == position_attribute ? bad_index(position_attribute, bound)
                                       : bad_index(static_cast<Attribute>(a), bound - 1u);
  }
  if (!any_bad) return std::nullopt;
  // Corners of one kind are stored in file order, so the first bad slot is
  // the earliest in the file; with the skip policy every one is handled.
  std::vector<bool> bad_elements(skip_ ? e.count() : 0, false);
  std::size_t corner = 0;
  for (std::size_t element = 0; element < e.count(); ++element) {
    for (std::size_t c = corner; c < corner + e.sizes[element]; ++c) {
      for (int a = 0; a < 3; ++a) {
        std::vector<std::uint32_t>& list = *arrays[a];
        if (list.empty() || !bad_index(static_cast<Attribute>(a), list[c])) continue;
        const BadCorner bad{kind, static_cast<Attribute>(a), c};
        if (!skip_) return describe(bad);
        if (warned_++ < options_.max_warnings) {
          LocatedMessage m = describe(bad);
          // A bad texcoord or normal index loses only that attribute; a bad
          // position index loses the element.
          m.what += a == position_attribute ? "; skipped" : "; ignored";
          warnings_.push_back(std::move(m));
        } else {
          ++dropped_warnings_;
        }
        if (a == position_attribute) {
          bad_elements[element] = true;
        } else {
          list[c] = no_index;
        }
      }
    }
    corner += e.sizes[element];
  }
  drop_elements(kind, bad_elements);
  return std::nullopt;
}

Status Reader::check_indices() {
  std::optional<LocatedMessage> first;
  for (const ElementKind kind : {face_kind, line_kind, point_kind}) {
    std::optional<LocatedMessage> error = check_kind(kind);
    if (error && (!first || error->offset < first->offset)) first = std::move(error);
  }
  if (first) return error_at(first->offset, first->what);
  return {};
}

Status Reader::read_materials(const std::string& base_dir) {
  namespace fs = std::filesystem;
  std::vector<geometry::MeshMaterial> library;
  std::vector<std::string> warnings;
  std::vector<std::string> folders{base_dir};
  folders.insert(folders.end(), options_.material_search_paths.begin(), options_.material_search_paths.end());
  // The first folder where the name exists (as a file or anything else: what
  // is not a regular file is refused by name below, not passed over).
  auto find = [&](const std::string& file) -> std::string {
    for (const std::string& folder : folders) {
      const fs::path candidate =
          fs::path(file).is_absolute() || folder.empty() ? fs::path(file) : fs::path(folder) / file;
      std::error_code ec;
      if (fs::exists(candidate, ec)) return candidate.string();
    }
    return {};
  };
  for (const LocatedMessage& mtllib : options_.read_materials ? mtllibs_ : std::vector<LocatedMessage>{}) {
    // "mtllib a.mtl b.mtl" names several files; a name with spaces is one
    // file when the whole text names an existing one.
    std::vector<std::string> files;
    if (!find(mtllib.what).empty()) {
      files.push_back(mtllib.what);
    } else {
      std::size_t i = 0;
      const std::string& text = mtllib.what;
      while (i < text.size()) {
        while (i < text.size() && is_blank(text[i])) ++i;
        std::size_t j = i;
        while (j < text.size() && !is_blank(text[j])) ++j;
        if (j > i) files.push_back(text.substr(i, j - i));
        i = j;
      }
    }
    for (const std::string& file : files) {
      const std::string path = find(file);
      if (path.empty()) {
        warnings_.push_back(
            {mtllib.offset, "material library " + quote_path(file) + " not found; its materials use the default"});
        continue;
      }
      if (!options_.confine_to.empty() && !is_inside_folder(path, options_.confine_to)) {
        return error_at(mtllib.offset, "material library " + quote_path(file) + " " +
                                           outside_confinement(options_.confine_to, base_dir, "the model's folder"));
      }
      if (Status regular = check_regular_file(path); !regular) {
        warnings_.push_back({mtllib.offset, "material library " + quote_path(file) + ": " + regular.error().what +
                                                "; its materials use the default"});
        continue;
      }
      if (std::find(model_.material_libraries.begin(), model_.material_libraries.end(), path) !=
          model_.material_libraries.end()) {
        continue;
      }
      MtlOptions mtl_options;
      mtl_options.skip_bad_statements = skip_;
      mtl_options.max_warnings = options_.max_warnings;
      mtl_options.confine_to = options_.confine_to;
      Result<std::vector<geometry::MeshMaterial>> materials = read_mtl(path, warnings, mtl_options);
      if (!materials) {
        // A broken library fails the load, or with the skip policy is a warning.
        if (!skip_) return materials.error();
        warnings.push_back(materials.error().message() + "; its materials use the default");
        continue;
      }
      model_.material_libraries.push_back(path);
      library.insert(library.end(), materials->begin(), materials->end());
    }
  }
  // Materials named by usemtl come first, in the order the runs index them.
  std::vector<bool> used(library.size(), false);
  for (const std::string& name : material_names_) {
    auto it = std::find_if(library.begin(), library.end(), [&](const auto& m) { return m.name == name; });
    if (it == library.end()) {
      geometry::MeshMaterial fallback;
      fallback.name = name;
      model_.materials.push_back(fallback);
      if (options_.read_materials)
        warnings.push_back(name_ + ": material " + quote(name) + " is not defined; using the default");
    } else {
      used[static_cast<std::size_t>(it - library.begin())] = true;
      model_.materials.push_back(*it);
    }
  }
  for (std::size_t i = 0; i < library.size(); ++i) {
    if (!used[i]) model_.materials.push_back(library[i]);
  }
  extra_warnings_ = std::move(warnings);
  return {};
}

Result<ObjModel> Reader::run(const std::string& base_dir) {
  // Where the text starts in the file (after a byte-order mark).
  const std::size_t text_offset = mapped_ != nullptr ? static_cast<std::size_t>(data_ - mapped_->data()) : 0;
  const auto read_text = [&](std::size_t offset, std::size_t bytes, char* out) {
    if (mapped_ != nullptr) return mapped_->read_at(text_offset + offset, bytes, out);
    std::memcpy(out, data_ + offset, bytes);
    return true;
  };
  const unsigned requested_threads = options_.threads == 0 ? hardware_threads() : options_.threads;
  const std::vector<std::size_t> starts = chunk_starts(size_, options_.chunk_bytes, requested_threads, read_text);
  const std::size_t chunk_count = starts.size() - 1;
  // A thread per 4 chunks at most: for fewer, starting threads costs more
  // than they save (the shared models' spot.obj, 2 chunks: 6.5-7.7 ms on 2
  // threads, 2.1-2.6 ms on one).
  const unsigned threads = static_cast<unsigned>(std::clamp<std::size_t>(chunk_count / 4, 1, requested_threads));
  // One parallel loop over all the chunks (a loop per batch left the other
  // thread spinning in OpenMP's barrier while one thread joined the batch).
  // Chunk i is parsed into slot i % slots once the chunk that held the slot
  // before it is joined; whichever thread finds the next chunk in file order
  // ready joins it, and the chunks after it as they become ready, while the
  // other threads go on parsing. Joining in file order keeps the result the
  // same for any thread count, and the slots bound the memory in flight.
  // One thread parses and joins in turn, so it needs one slot. With more,
  // a thread that finds no free slot waits until the oldest chunk, which
  // another thread may still be parsing, is joined: with one slot beyond a
  // chunk per thread, a thread that the kernel put aside for a moment (for
  // another process on a shared machine) soon stopped the other one too,
  // and two threads ran no faster than one. About 1 MiB of text in parsed
  // chunks beyond one per thread absorbs that, for about 2 MiB of memory.
  constexpr std::size_t slack_bytes = std::size_t{1} << 20;
  const std::size_t slack_slots =
      std::max<std::size_t>(1, slack_bytes / std::max<std::size_t>(options_.chunk_bytes, 1));
  const std::size_t slots = std::min(chunk_count, threads == 1 ? std::size_t{1} : threads + slack_slots);
  std::vector<ChunkResult> results(slots);
  // Each parsing thread's parser and copy of its chunk, taken from this pool
  // (a chunk's text is needed only while it is parsed).
  struct Worker {
    ChunkParser parser;
    std::vector<char> buffer;
  };
  std::vector<std::unique_ptr<Worker>> workers;
  for (unsigned t = 0; t < threads; ++t) {
    workers.push_back(std::make_unique<Worker>(Worker{ChunkParser(skip_, options_.max_warnings), {}}));
  }
  std::vector<Worker*> idle_workers;
  for (const auto& worker : workers) idle_workers.push_back(worker.get());
  // Per slot, the bounds of its chunk's indices (see IndexBounds).
  std::vector<IndexBounds> slot_bounds(slots);
  chunks_.resize(chunk_count);
  constexpr std::size_t not_ready = std::numeric_limits<std::size_t>::max();
  std::mutex mutex;
  std::condition_variable slot_freed;
  std::vector<std::size_t> ready(slots, not_ready);   // the chunk each slot holds, parsed and prefaulted
  std::vector<std::size_t> parsed(slots, not_ready);  // the chunk each slot holds, parsed
  // With one thread the join follows each parse anyway; with more, each
  // thread faults in its chunks' output pages and the join only copies.
  const bool prefaulting = threads > 1;
  prefaulting_ = prefaulting;
  std::size_t joined = 0;
  bool joining = false, stop = false;
  Status status;

  // Joins the ready chunks in file order; only one thread at a time does.
  const auto join_ready = [&] {
    while (true) {
      std::size_t chunk = 0;
      {
        const std::lock_guard lock(mutex);
        if (stop || joined == chunk_count || ready[joined % slots] != joined) {
          joining = false;
          return;
        }
        chunk = joined;
      }
      const ChunkResult& result = results[chunk % slots];
      ChunkBases& bases = chunks_[chunk];
      bases.begin = starts[chunk];
      bases.end = starts[chunk + 1];
      parsed_bytes_ = bases.end;
      Status joined_status = result.failed ? Status(error_at(result.error.offset, result.error.what))
                                           : merge(result, slot_bounds[chunk % slots], bases);
      {
        const std::lock_guard lock(mutex);
        ready[chunk % slots] = not_ready;
        joined = chunk + 1;
        if (prefaulting) areas_ = output_areas(model_);
        if (!joined_status) {
          status = std::move(joined_status);
          stop = true;
        }
      }
      slot_freed.notify_all();
    }
  };
  parallel_for(chunk_count, threads, [&](std::size_t i) {
    const std::size_t slot = i % slots;
    {
      std::unique_lock lock(mutex);
      slot_freed.wait(lock, [&] { return stop || joined + slots > i; });
      if (stop) return;
    }
    const std::size_t bytes = starts[i + 1] - starts[i];
    Worker* worker = nullptr;
    {
      const std::lock_guard lock(mutex);
      worker = idle_workers.back();
      idle_workers.pop_back();
    }
    if (mapped_ != nullptr) {
      std::vector<char>& buffer = worker->buffer;
      buffer.resize(bytes);
      if (mapped_->read_at(text_offset + starts[i], bytes, buffer.data())) {
        worker->parser.parse(buffer.data(), buffer.data() + bytes, starts[i], results[slot]);
      } else {
        results[slot].clear();
        results[slot].failed = true;
        results[slot].error = {starts[i], "cannot read this part of the file (it shrank, or an I/O error)"};
      }
    } else {
      worker->parser.parse(data_ + starts[i], data_ + starts[i + 1], starts[i], results[slot]);
    }
    {
      const std::lock_guard lock(mutex);
      idle_workers.push_back(worker);
    }
    slot_bounds[slot] = index_bounds(results[slot]);
    if (prefaulting) {
      // A chunk's output ranges are known once every chunk before it is
      // parsed: count the leading parsed chunks, then fault their ranges in.
      std::vector<OutputRange> ranges;
      {
        const std::lock_guard lock(mutex);
        parsed[slot] = i;
        for (; counted_ < chunk_count && parsed[counted_ % slots] == counted_; ++counted_) {
          const std::array<std::size_t, output_arrays> items = appended_items(results[counted_ % slots]);
          const std::size_t chunk_bytes = starts[counted_ + 1] - starts[counted_];
          const std::size_t remaining = size_ - starts[counted_ + 1];
          for (std::size_t a = 0; a < output_arrays; ++a) {
            const std::size_t from = counted_items_[a] * output_item_bytes[a];
            counted_items_[a] += items[a];
            if (items[a] == 0) continue;
            const std::size_t to = counted_items_[a] * output_item_bytes[a];
            avoid_partial_last_huge_page(
                areas_[a], from, to,
                estimated_end(counted_items_[a], items[a], chunk_bytes, remaining, output_item_bytes[a]));
            ranges.push_back({areas_[a], from, to});
          }
        }
      }
      for (const OutputRange& range : ranges) prefault(range);
    }
    {
      const std::lock_guard lock(mutex);
      ready[slot] = i;
      if (joining) return;
      joining = true;
    }
    join_ready();
  });
  GLINT_TRY(status);
  results.clear();
  workers.clear();
  // Text with no OBJ statement in it is some other file: its lines are not
  // repeated in messages, which would show what it holds.
  const ObjModel& m = model_;
  if (unknown_statements_ > 0 && m.positions.empty() && m.texcoords.empty() && m.normals.empty() &&
      m.faces.count() == 0 && m.lines.count() == 0 && m.points.count() == 0 && m.objects.empty() && m.groups.empty() &&
      material_names_.empty() && mtllibs_.empty()) {
    return error_at(first_unknown_offset_, "not an OBJ file: this line is no OBJ statement, nor is any other");
  }
  GLINT_TRY(check_indices());
  GLINT_TRY(read_materials(base_dir));
  model_.warnings =
      format_messages(std::move(warnings_), data_, size_, name_, options_.max_warnings, dropped_warnings_);
  model_.warnings.insert(model_.warnings.end(), extra_warnings_.begin(), extra_warnings_.end());
  if (mapped_ != nullptr) mapped_->release(text_offset + size_);
  return std::move(model_);
}

Result<ObjModel> parse_text(std::string_view text, const std::string& name, const ObjOptions& options,
                            const std::string& base_dir, const MappedFile* mapped) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  if (text.size() >= 2 && ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0xFF && byte(1) == 0xFE))) {
    const std::string utf8 = utf16_to_utf8(text, byte(0) == 0xFE);
    return parse_text(utf8, name, options, base_dir, nullptr);
  }
  if (text.size() >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) text.remove_prefix(3);
  Reader reader(text.data(), text.size(), name, options, mapped);
  return reader.run(base_dir);
}

}  // namespace

Result<ObjModel> parse_obj(std::string_view text, const std::string& name, const ObjOptions& options,
                           const std::string& base_dir) {
  return parse_text(text, name, options, base_dir, nullptr);
}

Result<ObjModel> read_obj(const std::string& path, const ObjOptions& options) {
  MappedFile file;
  GLINT_TRY(file.open(path));
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parse_text(std::string_view(file.data(), file.size()), path, options, folder, &file);
}

}  // namespace glint::io
