#include "obj_chunk.h"

#include <algorithm>
#include <cstring>

namespace glint::io::detail {
namespace {

constexpr const char* element_word[3] = {"face", "line", "point"};
constexpr std::size_t minimum_corners[3] = {3, 2, 1};
constexpr std::size_t prefetch_distance = 1024;

// Statements real exporters write that glint does not use (free-form
// geometry, display attributes, tinyobjloader's extensions).
bool is_ignored_keyword(std::string_view keyword) {
  static constexpr std::string_view ignored[] = {
      "vp",     "cstype", "deg",        "bmat",      "step",  "curv",  "curv2", "surf",     "parm",     "trim",
      "hole",   "scrv",   "sp",         "end",       "con",   "mg",    "bevel", "c_interp", "d_interp", "lod",
      "usemap", "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "call",  "csh",      "vw",       "t"};
  return std::find(std::begin(ignored), std::end(ignored), keyword) != std::end(ignored);
}

std::string number_problem(NumberStatus status, std::string_view token, const char* what) {
  switch (status) {
    case NumberStatus::missing: return std::string("expected ") + what;
    case NumberStatus::not_finite: return quote(token) + " is not a finite number";
    case NumberStatus::too_large: return quote(token) + " is too large for a float";
    default: return "malformed number " + quote(token);
  }
}

}  // namespace

void ChunkResult::clear() {
  positions.clear();
  weights.clear();
  colors.clear();
  texcoords.clear();
  normals.clear();
  for (auto& e : elements) e.clear();
  object_names.clear();
  group_names.clear();
  material_names.clear();
  mtllibs.clear();
  final_state = {};
  warnings.clear();
  dropped_warnings = 0;
  unknown_statements = 0;
  first_unknown_offset = 0;
  failed = false;
  error = {};
  located = false;
  located_offset = 0;
  located_token.clear();
}

void ChunkParser::parse(const char* begin, const char* end, std::size_t offset, ChunkResult& out) {
  run<false>(begin, end, offset, out);
}

void ChunkParser::locate(const char* begin, const char* end, std::size_t offset, CornerTarget target,
                         ChunkResult& out) {
  target_ = target;
  run<true>(begin, end, offset, out);
}

void ChunkParser::warn(std::size_t offset, std::string what) {
  if (out_->warnings.size() < max_warnings_) {
    out_->warnings.push_back({offset, std::move(what)});
  } else {
    ++out_->dropped_warnings;
  }
}

bool ChunkParser::problem(const char* at, std::string what) {
  if (skip_bad_) {
    warn(offset_of(at), std::move(what) + "; skipped");
    return true;
  }
  out_->failed = true;
  out_->error = {offset_of(at), std::move(what)};
  return false;
}

void ChunkParser::add_run(ChunkElements& elements) {
  ChunkRun run = state_;
  run.first_element = static_cast<std::uint32_t>(elements.sizes.size());
  elements.runs.push_back(run);
  elements.run_version = state_version_;
}

template <bool Locate>
void ChunkParser::run(const char* begin, const char* end, std::size_t offset, ChunkResult& out) {
  out.clear();
  chunk_begin_ = begin;
  chunk_offset_ = offset;
  out_ = &out;
  state_ = {};
  state_version_ = 1;
  object_ids_.clear();
  group_ids_.clear();
  material_ids_.clear();
  keywords_.clear();
  other_keywords_ = {};

  const char* p = begin;
  while (p < end) {
    // The text is read once, front to back, from pages just mapped: the
    // hardware prefetcher stops at each 4 KiB page, so ask for the lines
    // ahead (a hint; it never faults, even past the end of the mapping).
    __builtin_prefetch(p + prefetch_distance);
    skip_blanks(p, end);
    if (p >= end) break;
    const char* statement = p;
    const char c = *p;
    const char next = p + 1 < end ? p[1] : '\n';
    const bool next_blank = is_blank(next) || next == '\n';
    bool keep_going = true;
    if (c == '\n') {
      ++p;
      continue;
    } else if (c == '#') {
      p = line_end(p, end);
    } else if (c == 'v' && next_blank) {
      p += 1;
      const char* stop = line_end(p, end);
      if (parse_plain_vertex(p, end, stop)) {
        p = stop;
      } else {
        keep_going = parse_vertex(p, end, statement);
      }
    } else if (c == 'v' && (next == 't' || next == 'n') && p + 2 <= end &&
               (p + 2 == end || is_blank(p[2]) || p[2] == '\n')) {
      p += 2;
      float values[3] = {0.0f, 0.0f, 0.0f};
      const char* stop = line_end(p, end);
      const bool texcoord = next == 't';
      if (parse_plain_floats(p, end, stop, texcoord ? 2 : 3, values)) {
        p = stop;
      } else if (texcoord) {
        keep_going = parse_vector(p, end, 1, 2, values, "a texture coordinate u [v [w]]");
      } else {
        keep_going = parse_vector(p, end, 3, 0, values, "a normal x y z");
      }
      if (texcoord) {
        out.texcoords.emplace_back(values[0], values[1]);
      } else {
        out.normals.emplace_back(values[0], values[1], values[2]);
      }
    } else if ((c == 'f' || c == 'l' || c == 'p') && next_blank) {
      p += 1;
      const ElementKind kind = c == 'f' ? face_kind : (c == 'l' ? line_kind : point_kind);
      const char* stop = Locate ? nullptr : line_end(p, end);
      if (!Locate && parse_plain_element(p, end, stop, kind)) {
        p = stop;
      } else {
        keep_going = parse_element<Locate>(p, end, kind, statement);
      }
      if constexpr (Locate) {
        if (out.located) return;
      }
    } else {
      const char* word_end = p;
      while (word_end < end && !is_blank(*word_end) && *word_end != '\n') ++word_end;
      const std::string_view keyword(p, static_cast<std::size_t>(word_end - p));
      p = word_end;
      if (keyword == "o") {
        set_name(p, end, out.object_names, object_ids_, state_.object);
      } else if (keyword == "g") {
        set_name(p, end, out.group_names, group_ids_, state_.group);
      } else if (keyword == "usemtl") {
        set_name(p, end, out.material_names, material_ids_, state_.material);
      } else if (keyword == "s") {
        keep_going = parse_smoothing(p, end);
      } else if (keyword == "mtllib") {
        skip_blanks(p, end);
        const char* start = p;
        const char* stop = line_end(p, end);
        while (stop > start && is_blank(stop[-1])) --stop;
        if (stop == start) {
          warn(offset_of(statement), "mtllib names no file");
        } else {
          out.mtllibs.push_back({offset_of(statement), std::string(start, static_cast<std::size_t>(stop - start))});
        }
        p = stop;
      } else {
        note_keyword(keyword, statement);
      }
    }
    if (!keep_going) break;
    skip_statement(p, end);
  }
  out.final_state = state_;
  for (const KeywordSeen& seen : keywords_) {
    if (!is_ignored_keyword(seen.keyword)) {
      if (out.unknown_statements == 0 || seen.first_offset < out.first_unknown_offset)
        out.first_unknown_offset = seen.first_offset;
      out.unknown_statements += seen.count;
    }
    const std::string count = std::to_string(seen.count) + (seen.count == 1 ? " statement" : " statements");
    std::string what = is_ignored_keyword(seen.keyword)
                           ? quote(seen.keyword) + " is not supported; " + count + " ignored"
                           : "unknown statement " + quote(seen.keyword) + "; " + count + " ignored";
    warn(seen.first_offset, std::move(what));
  }
  if (other_keywords_.count > 0) {
    out.unknown_statements += other_keywords_.count;
    warn(other_keywords_.first_offset,
         std::to_string(other_keywords_.count) + " more statements of other unknown kinds ignored");
  }
}

void ChunkParser::note_keyword(std::string_view keyword, const char* statement) {
  // Looked up without building a string, so repeated statements allocate nothing.
  for (KeywordSeen& seen : keywords_) {
    if (seen.keyword == keyword) {
      seen.count += 1;
      return;
    }
  }
  const std::size_t offset = offset_of(statement);
  if (keywords_.size() < 64) {
    keywords_.push_back({std::string(keyword), 1, offset});
  } else if (other_keywords_.count++ == 0) {
    other_keywords_.first_offset = offset;
  }
}

bool ChunkParser::parse_plain_floats(const char* p, const char* end, const char* stop, int count, float* values) {
  const char* q = p;
  for (int i = 0; i < count; ++i) {
    if (q >= end || !is_blank(*q)) return false;
    while (q < end && is_blank(*q)) ++q;
    if (!parse_short_decimal(q, end, q, values[i])) return false;
  }
  while (q < end && is_blank(*q)) ++q;
  return q == stop;
}

bool ChunkParser::parse_plain_vertex(const char* p, const char* end, const char* stop) {
  ChunkResult& out = *out_;
  if (!out.weights.empty() || !out.colors.empty()) return false;
  float values[3];
  if (!parse_plain_floats(p, end, stop, 3, values)) return false;
  out.positions.emplace_back(values[0], values[1], values[2]);
  return true;
}

bool ChunkParser::parse_plain_element(const char* p, const char* end, const char* stop, ElementKind kind) {
  constexpr std::size_t max_corners = 16;
  std::uint32_t values[3][max_corners];
  const char* q = p;
  std::size_t corners = 0;
  unsigned form = 0;  // bit a set: attribute a is given (the same for every corner)
  while (true) {
    while (q < end && is_blank(*q)) ++q;
    if (q == stop) break;
    if (corners == max_corners) return false;
    unsigned present = 1;
    std::uint64_t index = 0;
    if (read_digits(q, end, index) == 0 || index == 0 || index >= no_index_value) return false;
    values[position_attribute][corners] = static_cast<std::uint32_t>(index - 1);
    if (q < end && *q == '/') {
      ++q;
      if (q < end && *q != '/') {
        if (read_digits(q, end, index) == 0 || index == 0 || index >= no_index_value) return false;
        values[texcoord_attribute][corners] = static_cast<std::uint32_t>(index - 1);
        present |= 1u << texcoord_attribute;
      }
      if (q < end && *q == '/') {
        ++q;
        if (read_digits(q, end, index) == 0 || index == 0 || index >= no_index_value) return false;
        values[normal_attribute][corners] = static_cast<std::uint32_t>(index - 1);
        present |= 1u << normal_attribute;
      } else if (present == 1) {
        return false;  // "7/" is left to the general loop's message
      }
    }
    if ((corners > 0 && present != form) || !(q >= end || is_blank(*q) || *q == '\n')) return false;
    form = present;
    ++corners;
  }
  if (corners < minimum_corners[kind]) return false;
  ChunkElements& elements = out_->elements[kind];
  auto& positions = elements.indices[position_attribute];
  const std::size_t first_corner = positions.size();
  // One push_back per corner: inlined, unlike a range insert of a few values.
  for (std::size_t c = 0; c < corners; ++c) positions.push_back(values[position_attribute][c]);
  for (const Attribute attribute : {texcoord_attribute, normal_attribute}) {
    auto& list = elements.indices[attribute];
    if (form & (1u << attribute)) {
      if (list.size() != first_corner) list.resize(first_corner, no_index_value);  // the corners before the first use
      for (std::size_t c = 0; c < corners; ++c) list.push_back(values[attribute][c]);
    } else if (!list.empty()) {
      list.resize(first_corner + corners, no_index_value);
    }
  }
  if (elements.run_version != state_version_) add_run(elements);
  elements.sizes.push_back(static_cast<std::uint32_t>(corners));
  return true;
}

bool ChunkParser::parse_vector(const char*& p, const char* end, int required, int optional, float* values,
                               const char* what) {
  for (int i = 0; i < required + optional; ++i) {
    skip_blanks(p, end);
    const char* token = p;
    const NumberStatus status = parse_float(p, end, values[i]);
    if (status == NumberStatus::ok) continue;
    if (status == NumberStatus::missing && i >= required) return true;
    if (status != NumberStatus::malformed) values[i] = 0.0f;
    if (!problem(token, number_problem(status, token_at(token, end), what))) return false;
    // Skip mode keeps the value (its valid prefix, or 0) so later indices stay right.
    while (!ends_token(p, end)) ++p;
  }
  skip_blanks(p, end);
  if (!at_statement_end(p, end)) {
    return problem(p, "unexpected " + quote(token_at(p, end)) + " after " + what);
  }
  return true;
}

bool ChunkParser::parse_vertex(const char*& p, const char* end, const char* statement) {
  float values[7] = {0, 0, 0, 0, 0, 0, 0};
  int count = 0;
  bool keep_going = true;
  while (count < 7) {
    skip_blanks(p, end);
    if (at_statement_end(p, end)) break;
    const char* token = p;
    const NumberStatus status = parse_float(p, end, values[count]);
    if (status != NumberStatus::ok) {
      if (status != NumberStatus::malformed) values[count] = 0.0f;
      keep_going = problem(token, number_problem(status, token_at(token, end), "a vertex coordinate"));
      if (!keep_going) return false;
      while (!ends_token(p, end)) ++p;
    }
    ++count;
  }
  skip_blanks(p, end);
  if (count < 3 || count == 5 || count == 7 || !at_statement_end(p, end)) {
    std::string what = "a vertex has x y z, optionally w or r g b";
    what += count < 3 ? " (this one has " + std::to_string(count) + " numbers)" : " (this one has more)";
    if (!problem(statement, what)) return false;
    if (count < 3) count = 3;
  }
  ChunkResult& out = *out_;
  out.positions.emplace_back(values[0], values[1], values[2]);
  const bool has_weight = count == 4;
  const bool has_color = count >= 6;
  // The optional arrays start at their first use, with defaults for the vertices before.
  if (has_weight || !out.weights.empty()) {
    out.weights.resize(out.positions.size() - 1, 1.0f);
    out.weights.push_back(has_weight ? values[3] : 1.0f);
  }
  if (has_color || !out.colors.empty()) {
    out.colors.resize(out.positions.size() - 1, glm::vec3(1.0f));
    out.colors.push_back(has_color ? glm::vec3(values[3], values[4], values[5]) : glm::vec3(1.0f));
  }
  return true;
}

template <bool Locate>
bool ChunkParser::parse_element(const char*& p, const char* end, ElementKind kind, const char* statement) {
  ChunkResult& out = *out_;
  ChunkElements& elements = out.elements[kind];
  auto& positions = elements.indices[position_attribute];
  const std::size_t first_corner = positions.size();
  const std::size_t first_relative = elements.relative.size();
  const bool had_texcoords = !elements.indices[texcoord_attribute].empty();
  const bool had_normals = !elements.indices[normal_attribute].empty();
  const std::size_t local_counts[3] = {out.positions.size(), out.texcoords.size(), out.normals.size()};
  const char* bad_at = nullptr;
  std::string bad_what;

  while (true) {
    skip_blanks(p, end);
    if (at_statement_end(p, end)) break;
    const char* token = p;
    const auto corner = static_cast<std::uint32_t>(positions.size());
    if constexpr (Locate) {
      if (kind == target_.kind && corner == target_.corner) {
        out.located = true;
        out.located_offset = offset_of(token);
        out.located_token = std::string(token_at(token, end));
        for (int a = 0; a < 3; ++a) out.located_before[a] = local_counts[a];
        return true;
      }
    }
    std::uint32_t values[3] = {no_index_value, no_index_value, no_index_value};
    for (int attribute = 0; attribute < 3; ++attribute) {
      if (attribute > 0) {
        if (p >= end || *p != '/') break;
        ++p;
        if (attribute == 1 && p < end && *p == '/') continue;  // v//vn
      }
      const char* number = p;
      const bool negative = p < end && *p == '-';
      if (negative) ++p;
      std::uint64_t magnitude = 0;
      if (read_digits(p, end, magnitude) == 0) {
        bad_at = number;
        bad_what = std::string("expected a ") + element_word[kind] + " index, found " + quote(token_at(token, end));
        break;
      }
      if (magnitude == 0) {
        bad_at = number;
        bad_what = "index 0 is invalid (OBJ indices start at 1; negative ones count back from the last)";
        break;
      }
      if (magnitude >= no_index_value) {
        bad_at = number;
        bad_what = "index " + quote(token_at(number, end)) + " is too large";
        break;
      }
      if (negative) {
        values[attribute] = 0;
        elements.relative.push_back(
            {corner, static_cast<Attribute>(attribute),
             static_cast<std::int64_t>(local_counts[attribute]) - static_cast<std::int64_t>(magnitude)});
      } else {
        values[attribute] = static_cast<std::uint32_t>(magnitude - 1);
      }
    }
    if (bad_at == nullptr && !ends_token(p, end)) {
      bad_at = token;
      bad_what = std::string("malformed ") + element_word[kind] + " corner " + quote(token_at(token, end)) +
                 " (expected v, v/vt, v//vn or v/vt/vn)";
    }
    if (bad_at != nullptr) break;
    positions.push_back(values[0]);
    for (int attribute = 1; attribute < 3; ++attribute) {
      auto& list = elements.indices[attribute];
      if (values[attribute] == no_index_value && list.empty()) continue;
      list.resize(corner, no_index_value);  // fills the corners before the first use
      list.push_back(values[attribute]);
    }
  }
  const std::size_t corners = positions.size() - first_corner;
  if (bad_at == nullptr && corners < minimum_corners[kind]) {
    bad_at = statement;
    bad_what = std::string("a ") + element_word[kind] + " needs at least " + std::to_string(minimum_corners[kind]) +
               (kind == point_kind ? " vertex" : " vertices") + "; this one has " + std::to_string(corners);
  }
  if (bad_at != nullptr) {
    for (auto& list : elements.indices) {
      if (list.size() > first_corner) list.resize(first_corner);
    }
    // An attribute first used by the dropped element is absent again.
    if (!had_texcoords) elements.indices[texcoord_attribute].clear();
    if (!had_normals) elements.indices[normal_attribute].clear();
    elements.relative.resize(first_relative);
    return problem(bad_at, std::move(bad_what));
  }
  if (elements.run_version != state_version_) add_run(elements);
  elements.sizes.push_back(static_cast<std::uint32_t>(corners));
  return true;
}

void ChunkParser::set_name(const char*& p, const char* end, std::vector<std::string>& names,
                           std::unordered_map<std::string, std::uint32_t>& ids, std::uint32_t& field) {
  // Names may hold spaces (usemtl, o) and a group statement lists names:
  // runs of blanks become single spaces, so "g back  cube" is "back cube".
  scratch_.clear();
  skip_blanks(p, end);
  while (!at_statement_end(p, end)) {
    if (const std::size_t n = continuation_length(p, end)) {
      p += n;
      if (!scratch_.empty() && scratch_.back() != ' ') scratch_ += ' ';
      continue;
    }
    if (is_blank(*p)) {
      if (!scratch_.empty() && scratch_.back() != ' ') scratch_ += ' ';
    } else {
      scratch_ += *p;
    }
    ++p;
  }
  while (!scratch_.empty() && scratch_.back() == ' ') scratch_.pop_back();
  std::uint32_t id = no_index_value;
  if (!scratch_.empty()) {
    auto [it, inserted] = ids.try_emplace(scratch_, static_cast<std::uint32_t>(names.size()));
    if (inserted) names.push_back(scratch_);
    id = it->second;
  }
  if (field != id) {
    field = id;
    ++state_version_;
  }
}

bool ChunkParser::parse_smoothing(const char*& p, const char* end) {
  skip_blanks(p, end);
  std::uint32_t group = 0;
  const std::string_view token = token_at(p, end);
  if (token == "off") {
    p += 3;
  } else {
    std::uint64_t value = 0;
    const char* digits = p;
    while (p < end && *p >= '0' && *p <= '9' && p - digits < 10)
      value = value * 10 + static_cast<std::uint64_t>(*p++ - '0');
    if (p == digits || !ends_token(p, end) || value >= inherit) {
      return problem(digits, "expected a smoothing group number or 'off' after 's', found " + quote(token));
    }
    group = static_cast<std::uint32_t>(value);
  }
  if (state_.smoothing != group) {
    state_.smoothing = group;
    ++state_version_;
  }
  return true;
}

}  // namespace glint::io::detail
