// The key script of the headless GLUT's run controls (<glint/glut/headless.h>).
#include <glint/glut/headless.h>

#include <GL/freeglut.h>

namespace glint::glut {
namespace {

struct NamedKey {
  const char* name;
  bool special;
  int key;
};
constexpr NamedKey named_keys[] = {
    {"left", true, GLUT_KEY_LEFT},
    {"right", true, GLUT_KEY_RIGHT},
    {"up", true, GLUT_KEY_UP},
    {"down", true, GLUT_KEY_DOWN},
    {"pageup", true, GLUT_KEY_PAGE_UP},
    {"pagedown", true, GLUT_KEY_PAGE_DOWN},
    {"home", true, GLUT_KEY_HOME},
    {"end", true, GLUT_KEY_END},
    {"insert", true, GLUT_KEY_INSERT},
    {"f1", true, GLUT_KEY_F1},
    {"f2", true, GLUT_KEY_F2},
    {"f3", true, GLUT_KEY_F3},
    {"f4", true, GLUT_KEY_F4},
    {"f5", true, GLUT_KEY_F5},
    {"f6", true, GLUT_KEY_F6},
    {"f7", true, GLUT_KEY_F7},
    {"f8", true, GLUT_KEY_F8},
    {"f9", true, GLUT_KEY_F9},
    {"f10", true, GLUT_KEY_F10},
    {"f11", true, GLUT_KEY_F11},
    {"f12", true, GLUT_KEY_F12},
    {"space", false, ' '},
    {"esc", false, 27},
    {"enter", false, 13},
    {"tab", false, 9},
    {"backspace", false, 8},
    {"delete", false, 127},
    {"lt", false, '<'},
    {"wait", false, -1},
};

}  // namespace

Result<std::vector<ScriptedKey>> parse_keys(const std::string& script) {
  std::vector<ScriptedKey> keys;
  for (std::size_t i = 0; i < script.size(); ++i) {
    if (script[i] != '<') {
      keys.push_back({false, static_cast<unsigned char>(script[i])});
      continue;
    }
    const auto close = script.find('>', i);
    if (close == std::string::npos) return make_error("unclosed '<' at character " + std::to_string(i + 1));
    const std::string name = script.substr(i + 1, close - i - 1);
    const NamedKey* found = nullptr;
    for (const NamedKey& k : named_keys)
      if (name == k.name) found = &k;
    if (found == nullptr) return make_error("unknown key <" + name + "> (write <lt> for a '<')");
    keys.push_back({found->special, found->key});
    i = close;
  }
  return keys;
}

}  // namespace glint::glut
