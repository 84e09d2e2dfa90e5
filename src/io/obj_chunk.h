#pragma once
// One chunk of an OBJ file parsed on its own: the vertices and elements it
// defines, with indices 0-based and relative ones recorded for fixing once
// the vertex counts of the chunks before it are known. The parser keeps its
// arrays between chunks, so steady-state parsing allocates nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "obj_text.h"

namespace glint::io::detail {

// A run field that the chunk did not set: it carries over from the chunk before.
inline constexpr std::uint32_t inherit = 0xfffffffeu;
// An absent attribute index (the same value as glint::io::no_index).
inline constexpr std::uint32_t no_index_value = 0xffffffffu;

enum Attribute : std::uint8_t { position_attribute = 0, texcoord_attribute = 1, normal_attribute = 2 };
enum ElementKind : std::uint8_t { face_kind = 0, line_kind = 1, point_kind = 2 };

struct ChunkRun {
  std::uint32_t first_element = 0;
  std::uint32_t material = inherit, object = inherit, group = inherit, smoothing = inherit;
};

// A negative (relative) index: the referenced vertex is `local` counted from
// the chunk's first vertex of that attribute (negative = an earlier chunk).
struct RelativeIndex {
  std::uint32_t corner = 0;
  Attribute attribute = position_attribute;
  std::int64_t local = 0;
};

struct ChunkElements {
  std::vector<std::uint32_t> indices[3];  // by Attribute; [1] and [2] empty until used
  std::vector<std::uint32_t> sizes;
  std::vector<ChunkRun> runs;
  std::vector<RelativeIndex> relative;
  std::uint64_t run_version = 0;

  void clear() {
    for (auto& list : indices) list.clear();
    sizes.clear();
    runs.clear();
    relative.clear();
    run_version = 0;
  }
};

// What a statement refers to when a chunk must be re-read to place an error.
struct CornerTarget {
  ElementKind kind = face_kind;
  std::uint32_t corner = 0;  // chunk-local corner slot
};

struct ChunkResult {
  std::vector<glm::vec3> positions;
  std::vector<float> weights;     // empty until a `v` has w
  std::vector<glm::vec3> colors;  // empty until a `v` has r g b
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec3> normals;
  std::array<ChunkElements, 3> elements;  // by ElementKind
  // Names, chunk-local ids in first-use order.
  std::vector<std::string> object_names, group_names, material_names;
  std::vector<LocatedMessage> mtllibs;  // the text after each `mtllib`
  ChunkRun final_state;                 // the state when the chunk ends
  std::vector<LocatedMessage> warnings;
  std::size_t dropped_warnings = 0;
  // Statements of unknown kinds (not those glint knows and ignores), and where the first is.
  std::size_t unknown_statements = 0;
  std::size_t first_unknown_offset = 0;
  bool failed = false;
  LocatedMessage error;
  // Locate mode: where the target corner's token starts, and its text.
  bool located = false;
  std::size_t located_offset = 0;
  std::string located_token;
  std::size_t located_before[3] = {0, 0, 0};  // chunk-local vertices, texcoords, normals above it

  void clear();
};

class ChunkParser {
 public:
  ChunkParser(bool skip_bad, std::size_t max_warnings) : skip_bad_(skip_bad), max_warnings_(max_warnings) {}

  // Parses [begin, end), the text at byte `offset` of the file (messages
  // give file offsets), into out (cleared first).
  void parse(const char* begin, const char* end, std::size_t offset, ChunkResult& out);
  // Re-parses a chunk only to find where a corner was written.
  void locate(const char* begin, const char* end, std::size_t offset, CornerTarget target, ChunkResult& out);

 private:
  template <bool Locate>
  void run(const char* begin, const char* end, std::size_t offset, ChunkResult& out);
  template <bool Locate>
  bool parse_element(const char*& p, const char* end, ElementKind kind, const char* statement);
  // Fast paths for what exporters write, a statement that ends at `stop`
  // (its line's end, found beforehand): `count` short decimals and nothing
  // else; x y z only; corners all of one form with positive indices. Each
  // returns false, having changed nothing, for any other text (a comment or
  // continuation included), which the general parsers below then read and
  // report on. The caller moves on to `stop` itself, so the next statement's
  // work does not wait for this one's digits (the branch is predicted).
  bool parse_plain_floats(const char* p, const char* end, const char* stop, int count, float* values);
  bool parse_plain_vertex(const char* p, const char* end, const char* stop);
  bool parse_plain_element(const char* p, const char* end, const char* stop, ElementKind kind);
  bool parse_vertex(const char*& p, const char* end, const char* statement);
  bool parse_vector(const char*& p, const char* end, int required, int optional, float* values, const char* what);
  void set_name(const char*& p, const char* end, std::vector<std::string>& names,
                std::unordered_map<std::string, std::uint32_t>& ids, std::uint32_t& field);
  bool parse_smoothing(const char*& p, const char* end);
  void note_keyword(std::string_view keyword, const char* statement);
  // Records a problem; returns false when the parse must stop.
  bool problem(const char* at, std::string what);
  void warn(std::size_t offset, std::string what);
  [[nodiscard]] std::size_t offset_of(const char* at) const {
    return chunk_offset_ + static_cast<std::size_t>(at - chunk_begin_);
  }
  void add_run(ChunkElements& elements);

  const char* chunk_begin_ = nullptr;
  std::size_t chunk_offset_ = 0;
  bool skip_bad_;
  std::size_t max_warnings_;
  ChunkResult* out_ = nullptr;
  ChunkRun state_;
  std::uint64_t state_version_ = 1;
  CornerTarget target_;
  std::unordered_map<std::string, std::uint32_t> object_ids_, group_ids_, material_ids_;
  struct KeywordSeen {
    std::string keyword;
    std::size_t count = 0, first_offset = 0;
  };
  std::vector<KeywordSeen> keywords_;  // unused statements: few kinds, so a list
  KeywordSeen other_keywords_;         // beyond the first 64 kinds, counted together
  std::string scratch_;
};

}  // namespace glint::io::detail
