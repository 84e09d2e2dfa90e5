#pragma once
// Reading C headers as header_values_test.cpp and link_test.cpp need them:
// the function prototypes of a GL, GLU or GLUT header (name, return type,
// parameters, and whether they are declared only with GL_GLEXT_PROTOTYPES),
// and the numeric #defines.

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace glint::test {

struct Prototype {
  std::string name;
  std::string result;      // the return type
  std::string parameters;  // as written, names included
  bool needs_glext_prototypes = false;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string without_comments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "/*") == 0) {
      const auto end = text.find("*/", i + 2);
      if (end == std::string::npos) break;
      out += ' ';
      i = end + 1;
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      out += '\n';
    } else {
      out += text[i];
    }
  }
  return out;
}

// `text` up to the first line containing `stop` (all of it when `stop` is empty or absent).
inline std::string up_to(const std::string& text, const std::string& stop) {
  if (stop.empty()) return text;
  const auto at = text.find(stop);
  return at == std::string::npos ? text : text.substr(0, at);
}

// The prototypes of functions whose names start gl, glu or glut and a capital.
// Preprocessor lines are followed only to note #ifdef GL_GLEXT_PROTOTYPES;
// typedefs and static (inline) functions are not prototypes.
inline std::vector<Prototype> prototypes(const std::string& text) {
  std::vector<Prototype> found;
  std::istringstream lines(without_comments(text));
  std::vector<bool> glext_only;  // per open #if: is it #ifdef GL_GLEXT_PROTOTYPES?
  const std::regex prototype(
      R"(^\s*(?:GLAPI\s+|FGAPI\s+|extern\s+)?([\s\S]*?)\s*(?:GLAPIENTRY|APIENTRY|FGAPIENTRY)?\s*\b((?:gl|glu|glut)[A-Z]\w*)\s*\(([\s\S]*)\)\s*$)");
  std::string statement, line;
  bool statement_glext = false;
  const auto inside_glext = [&] {
    for (const bool g : glext_only)
      if (g) return true;
    return false;
  };
  while (std::getline(lines, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '#') {
      const std::string directive = line.substr(first);
      if (directive.rfind("#if", 0) == 0) {
        glext_only.push_back(directive.rfind("#ifdef GL_GLEXT_PROTOTYPES", 0) == 0);
      } else if (directive.rfind("#endif", 0) == 0 && !glext_only.empty()) {
        glext_only.pop_back();
      }
      continue;
    }
    for (const char c : line) {
      if (statement.find_first_not_of(" \t\n") == std::string::npos) statement_glext = inside_glext();
      if (c == ';' || c == '{' || c == '}') {
        std::smatch m;
        const bool declaration = statement.find("typedef") == std::string::npos &&
                                 statement.find("static") == std::string::npos && c == ';';
        if (declaration && statement.find("gl") != std::string::npos && statement.find('(') != std::string::npos &&
            std::regex_match(statement, m, prototype))
          found.push_back({m[2], std::regex_replace(std::string(m[1]), std::regex(R"(\s+)"), " "),
                           std::regex_replace(std::string(m[3]), std::regex(R"(\s+)"), " "), statement_glext});
        statement.clear();
      } else {
        statement += c;
      }
    }
    statement += '\n';
  }
  return found;
}

inline std::map<std::string, long long> numeric_defines(const std::string& text) {
  std::map<std::string, long long> values;
  std::istringstream lines(text);
  const std::regex define(R"(^\s*#\s*define\s+(GLU?T?_\w+)\s+(0x[0-9A-Fa-f]+|\d+)\s*(?:/\*.*)?$)");
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_match(line, m, define)) values[m[1]] = std::stoll(m[2], nullptr, 0);
  return values;
}

}  // namespace glint::test
