#include <glint/io/mtl.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <glint/core/file.h>
#include <glint/core/input_file.h>

#include "obj_text.h"

namespace glint::io {
namespace {

using namespace detail;

// Texture statements, in their usual spelling (matched without regard to case).
constexpr std::string_view texture_keywords[] = {
    "map_Ka", "map_Kd", "map_Ks", "map_Ke", "map_Ns", "map_d",  "map_Tr", "map_bump", "bump",      "disp",
    "decal",  "refl",   "norm",   "map_Pr", "map_Pm", "map_Ps", "map_Pc", "map_Pcr",  "map_aniso", "map_Ni"};
// Statements glint reads but has no use for (kept out of the warnings).
constexpr std::string_view quiet_keywords[] = {"Ni", "Tf",  "sharpness", "Pr",     "Pm", "Ps",
                                               "Pc", "Pcr", "aniso",     "anisor", "Kt"};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// How many arguments each texture option takes (-o, -s, -t take 1 to 3 numbers).
int option_arguments(std::string_view option, bool& up_to_three) {
  up_to_three = option == "-o" || option == "-s" || option == "-t";
  if (up_to_three) return 3;
  if (option == "-mm") return 2;
  if (option == "-blendu" || option == "-blendv" || option == "-boost" || option == "-texres" || option == "-clamp" ||
      option == "-bm" || option == "-imfchan" || option == "-type" || option == "-cc") {
    return 1;
  }
  return -1;
}

bool is_number(std::string_view token) {
  float value = 0.0f;
  const char* p = token.data();
  return parse_float(p, token.data() + token.size(), value) == NumberStatus::ok && p == token.data() + token.size();
}

class MtlParser {
 public:
  MtlParser(std::string_view text, const std::string& name, const std::string& base_dir,
            std::vector<std::string>& warnings, const MtlOptions& options)
      : text_(text), name_(name), base_dir_(base_dir), warnings_(warnings), options_(options) {}

  Result<std::vector<geometry::MeshMaterial>> run();

 private:
  // Reads 1 or 3 colour components ("Kd 0.5" is grey).
  bool read_color(const char*& p, const char* end, glm::vec3& color);
  bool read_number(const char*& p, const char* end, float& value, const char* what);
  bool read_texture(const char*& p, const char* end, const char* statement, std::string_view keyword);
  bool problem(const char* at, const std::string& what) {
    if (!options_.skip_bad_statements) {
      error_ = LocatedMessage{static_cast<std::size_t>(at - text_.data()), what};
      failed_ = true;
      return false;
    }
    messages_.push_back({static_cast<std::size_t>(at - text_.data()), what + "; skipped"});
    return true;
  }
  geometry::MeshMaterial* current(const char* at) {
    if (materials_.empty()) {
      problem(at, "a material statement before the first newmtl");
      return nullptr;
    }
    return &materials_.back();
  }

  std::string_view text_;
  const std::string& name_;
  const std::string& base_dir_;
  std::vector<std::string>& warnings_;
  const MtlOptions& options_;
  std::vector<geometry::MeshMaterial> materials_;
  std::vector<LocatedMessage> messages_;
  bool failed_ = false;
  LocatedMessage error_;
};

bool MtlParser::read_number(const char*& p, const char* end, float& value, const char* what) {
  skip_blanks(p, end);
  const char* token = p;
  const NumberStatus status = parse_float(p, end, value);
  if (status == NumberStatus::ok) return true;
  const std::string text(token_at(token, end));
  std::string message = status == NumberStatus::missing      ? std::string("expected ") + what
                        : status == NumberStatus::not_finite ? quote(text) + " is not a finite number"
                        : status == NumberStatus::too_large  ? quote(text) + " is too large for a float"
                                                             : "malformed number " + quote(text);
  problem(token, message);
  return false;
}

bool MtlParser::read_color(const char*& p, const char* end, glm::vec3& color) {
  skip_blanks(p, end);
  const std::string_view first = token_at(p, end);
  if (first == "spectral") {
    messages_.push_back({static_cast<std::size_t>(p - text_.data()), "spectral colours are not supported; ignored"});
    return true;
  }
  if (first == "xyz") p += 3;  // CIE XYZ components, taken as they are
  glm::vec3 value{0.0f};
  if (!read_number(p, end, value.x, "a colour r [g b]")) return false;
  skip_blanks(p, end);
  if (at_statement_end(p, end)) {
    color = glm::vec3(value.x);
    return true;
  }
  if (!read_number(p, end, value.y, "g b after r") || !read_number(p, end, value.z, "b after r g")) return false;
  color = value;
  return true;
}

bool MtlParser::read_texture(const char*& p, const char* end, const char* statement, std::string_view keyword) {
  geometry::MeshMaterial* material = current(statement);
  if (material == nullptr) return true;
  // Options ("-s 2 2 1", "-clamp on") may come before or after the file
  // name; the other words, joined by single spaces, are the name.
  std::vector<std::string_view> tokens;
  while (true) {
    skip_blanks(p, end);
    if (p >= end || *p == '\n') break;
    const char* q = p;
    while (q < end && !is_blank(*q) && *q != '\n') ++q;
    tokens.emplace_back(p, static_cast<std::size_t>(q - p));
    p = q;
  }
  std::string options, file;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    bool up_to_three = false;
    const int arguments = tokens[i].size() > 1 && tokens[i][0] == '-' && !is_number(tokens[i])
                              ? option_arguments(tokens[i], up_to_three)
                              : -1;
    if (arguments < 0) {
      if (!file.empty()) file += ' ';
      file += tokens[i];
      continue;
    }
    if (!options.empty()) options += ' ';
    options += tokens[i];
    for (int a = 0; a < arguments && i + 1 < tokens.size(); ++a) {
      if (up_to_three && a > 0 && !is_number(tokens[i + 1])) break;
      options += ' ';
      options += tokens[++i];
    }
  }
  if (file.empty()) return problem(statement, std::string(keyword) + " names no texture file");
  std::string key(keyword);
  for (std::string_view known : texture_keywords) {
    if (equal_ignoring_case(known, keyword)) key = known;
  }
  namespace fs = std::filesystem;
  const fs::path path(file);
  material->maps[key] = {path.is_absolute() || base_dir_.empty() ? file : (fs::path(base_dir_) / path).string(),
                         options};
  return true;
}

Result<std::vector<geometry::MeshMaterial>> MtlParser::run() {
  const char* p = text_.data();
  const char* end = p + text_.size();
  if (text_.size() >= 3 && static_cast<unsigned char>(p[0]) == 0xEF && static_cast<unsigned char>(p[1]) == 0xBB &&
      static_cast<unsigned char>(p[2]) == 0xBF) {
    p += 3;
  }
  while (p < end && !failed_) {
    skip_blanks(p, end);
    if (p >= end) break;
    if (*p == '\n' || *p == '#') {
      skip_statement(p, end);
      continue;
    }
    const char* statement = p;
    const char* word_end = p;
    while (word_end < end && !is_blank(*word_end) && *word_end != '\n') ++word_end;
    const std::string_view keyword(p, static_cast<std::size_t>(word_end - p));
    p = word_end;
    bool ok = true;
    if (keyword == "newmtl") {
      skip_blanks(p, end);
      const char* stop = line_end(p, end);
      const char* name_end = stop;
      while (name_end > p && is_blank(name_end[-1])) --name_end;
      geometry::MeshMaterial material;
      material.name.assign(p, static_cast<std::size_t>(name_end - p));
      if (material.name.empty()) ok = problem(statement, "newmtl needs a material name");
      if (ok && !material.name.empty()) materials_.push_back(std::move(material));
      p = stop;
    } else if (keyword == "Ka" || keyword == "Kd" || keyword == "Ks" || keyword == "Ke") {
      geometry::MeshMaterial* m = current(statement);
      glm::vec3 unused;
      glm::vec3& target = m == nullptr      ? unused
                          : keyword == "Ka" ? m->ambient
                          : keyword == "Kd" ? m->diffuse
                          : keyword == "Ks" ? m->specular
                                            : m->emission;
      ok = m == nullptr ? !failed_ : read_color(p, end, target) || !failed_;
    } else if (keyword == "Ns" || keyword == "d" || keyword == "Tr" || keyword == "illum") {
      geometry::MeshMaterial* m = current(statement);
      float value = 0.0f;
      if (m == nullptr) {
        ok = !failed_;
      } else if (read_number(p, end, value, "a number")) {
        if (keyword == "Ns") m->shininess = value;
        if (keyword == "d") m->opacity = value;
        if (keyword == "Tr") m->opacity = 1.0f - value;  // Tr is transparency, 1 - d
        if (keyword == "illum") {
          if (value < 0.0f || value > 10.0f || value != static_cast<float>(static_cast<int>(value))) {
            ok = problem(statement, "illum must be a whole number from 0 to 10");
          } else {
            m->illum = static_cast<int>(value);
          }
        }
      } else {
        ok = !failed_;
      }
    } else if (std::any_of(std::begin(texture_keywords), std::end(texture_keywords),
                           [&](std::string_view k) { return equal_ignoring_case(k, keyword); }) ||
               (keyword.size() > 4 && equal_ignoring_case(keyword.substr(0, 4), "map_"))) {
      ok = read_texture(p, end, statement, keyword);
    } else if (materials_.empty()) {
      // Before any newmtl, an unknown word means this is some other file
      // (mtllib naming ../../etc/passwd): no line of it is repeated.
      error_ = LocatedMessage{static_cast<std::size_t>(statement - text_.data()),
                              "not a material library: this line is no MTL statement"};
      failed_ = true;
    } else if (std::find(std::begin(quiet_keywords), std::end(quiet_keywords), keyword) == std::end(quiet_keywords)) {
      messages_.push_back(
          {static_cast<std::size_t>(statement - text_.data()), "unknown statement " + quote(keyword) + " ignored"});
    }
    if (!ok || failed_) break;
    skip_statement(p, end);
  }
  if (failed_) {
    LineCounter lines(text_.data(), text_.size());
    return make_error(error_.what, name_ + ":" + lines.where(error_.offset));
  }
  std::vector<std::string> formatted =
      format_messages(std::move(messages_), text_.data(), text_.size(), name_, options_.max_warnings, 0);
  warnings_.insert(warnings_.end(), formatted.begin(), formatted.end());
  return std::move(materials_);
}

}  // namespace

Result<std::vector<geometry::MeshMaterial>> parse_mtl(std::string_view text, const std::string& name,
                                                      const std::string& base_dir, std::vector<std::string>& warnings,
                                                      const MtlOptions& options) {
  MtlParser parser(text, name, base_dir, warnings, options);
  return parser.run();
}

Result<std::vector<geometry::MeshMaterial>> read_mtl(const std::string& path, std::vector<std::string>& warnings,
                                                     const MtlOptions& options) {
  // Material libraries are small; a limit keeps a wrong file from filling memory.
  constexpr std::size_t max_bytes = std::size_t{256} << 20;
  Result<std::string> text = read_file(path, max_bytes);
  if (!text) return text.error();
  const std::string folder = std::filesystem::path(path).parent_path().string();
  Result<std::vector<geometry::MeshMaterial>> materials = parse_mtl(*text, path, folder, warnings, options);
  if (!materials) return materials;
  for (const geometry::MeshMaterial& material : *materials) {
    for (const auto& [key, map] : material.maps) {
      const std::string texture =
          "texture " + quote_path(map.file) + " (" + key + " of material " + quote(material.name) + ")";
      if (!options.confine_to.empty() && !is_inside_folder(map.file, options.confine_to))
        return make_error(texture + " " + outside_confinement(options.confine_to, folder, "the model's folder"), path);
      std::error_code ec;
      if (!std::filesystem::exists(map.file, ec)) {
        warnings.push_back(path + ": " + texture + " not found");
      } else if (Status readable = check_regular_file(map.file); !readable) {
        warnings.push_back(path + ": " + texture + ": " + readable.error().what);
      }
    }
  }
  return materials;
}

}  // namespace glint::io
