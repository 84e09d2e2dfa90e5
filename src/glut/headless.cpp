// The event script of the headless GLUT's run controls (<glint/glut/headless.h>).
// It depends on GLUT's constants only, so that the Mesa side of the tests
// (tests/gl/mesa_capture.cpp) compiles it too and runs the same script.
#include <glint/glut/headless.h>

#include <GL/freeglut.h>

#include <cstdlib>
#include <sstream>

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

using Kind = ScriptedEvent::Kind;

bool parse_button(const std::string& word, int& button) {
  if (word == "left") button = GLUT_LEFT_BUTTON;
  else if (word == "middle") button = GLUT_MIDDLE_BUTTON;
  else if (word == "right") button = GLUT_RIGHT_BUTTON;
  else return false;
  return true;
}

bool parse_number(const std::string& word, int& value) {
  char* end = nullptr;
  const long n = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || n < -100000 || n > 100000) return false;
  value = int(n);
  return true;
}

// The events of a <...> command with words (its name first); false for a malformed one.
bool parse_command(const std::vector<std::string>& w, std::vector<ScriptedEvent>& out) {
  const std::string& name = w[0];
  const auto numbers = [&](std::size_t from, std::initializer_list<int*> values) {
    if (w.size() != from + values.size()) return false;
    std::size_t i = from;
    for (int* v : values)
      if (!parse_number(w[i++], *v)) return false;
    return true;
  };
  ScriptedEvent e;
  if (name == "press" || name == "release" || name == "click") {
    if (w.size() < 2 || !parse_button(w[1], e.button) || !numbers(2, {&e.x, &e.y})) return false;
    e.kind = Kind::mouse;
    e.state = name == "release" ? GLUT_UP : GLUT_DOWN;
    out.push_back(e);
    if (name == "click") {
      e.state = GLUT_UP;
      out.push_back(e);
    }
    return true;
  }
  if (name == "drag") {
    int x2 = 0, y2 = 0;
    if (w.size() < 2 || !parse_button(w[1], e.button) || !numbers(2, {&e.x, &e.y, &x2, &y2})) return false;
    e.kind = Kind::mouse;
    e.state = GLUT_DOWN;
    out.push_back(e);
    ScriptedEvent move{};
    move.kind = Kind::motion;
    move.x = x2;
    move.y = y2;
    out.push_back(move);
    e.state = GLUT_UP;
    e.x = x2;
    e.y = y2;
    out.push_back(e);
    return true;
  }
  if (name == "move") {
    if (!numbers(1, {&e.x, &e.y})) return false;
    e.kind = Kind::motion;
    out.push_back(e);
    return true;
  }
  if (name == "wheel") {
    if (w.size() < 2 || (w[1] != "up" && w[1] != "down") || !numbers(2, {&e.x, &e.y})) return false;
    e.kind = Kind::wheel;
    e.direction = w[1] == "up" ? 1 : -1;
    out.push_back(e);
    return true;
  }
  if (name == "reshape") {
    if (!numbers(1, {&e.width, &e.height}) || e.width < 1 || e.height < 1) return false;
    e.kind = Kind::reshape;
    out.push_back(e);
    return true;
  }
  if (w.size() != 1) return false;
  if (name == "hide" || name == "show") {
    e.kind = Kind::visibility;
    e.state = name == "show" ? GLUT_VISIBLE : GLUT_NOT_VISIBLE;
  } else if (name == "enter" || name == "leave") {
    e.kind = Kind::entry;
    e.state = name == "enter" ? GLUT_ENTERED : GLUT_LEFT;
  } else {
    const NamedKey* found = nullptr;
    for (const NamedKey& k : named_keys)
      if (name == k.name) found = &k;
    if (found == nullptr) return false;
    e.kind = found->key < 0 ? Kind::wait : found->special ? Kind::special : Kind::key;
    e.key = found->key;
  }
  out.push_back(e);
  return true;
}

}  // namespace

Result<std::vector<ScriptedEvent>> parse_script(const std::string& script) {
  std::vector<ScriptedEvent> events;
  for (std::size_t i = 0; i < script.size(); ++i) {
    if (script[i] != '<') {
      ScriptedEvent e;
      e.key = static_cast<unsigned char>(script[i]);
      events.push_back(e);
      continue;
    }
    const auto close = script.find('>', i);
    if (close == std::string::npos) return make_error("unclosed '<' at character " + std::to_string(i + 1));
    const std::string command = script.substr(i + 1, close - i - 1);
    std::istringstream split(command);
    std::vector<std::string> words;
    for (std::string word; split >> word;) words.push_back(word);
    if (words.size() <= 1 && (words.empty() || !parse_command(words, events)))
      return make_error("unknown key <" + command + "> (write <lt> for a '<')");
    if (words.size() > 1 && !parse_command(words, events))
      return make_error("malformed <" + command +
                        "> (expected press, release or click B X Y, drag B X1 Y1 X2 Y2, move X Y, wheel up|down X Y "
                        "or reshape W H, with B left, middle or right)");
    i = close;
  }
  return events;
}

}  // namespace glint::glut
