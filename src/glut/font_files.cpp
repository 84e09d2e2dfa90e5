#include <glint/glut/font_files.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <system_error>

namespace glint::glut {
namespace {

// Relative to the install prefix, as GNUInstallDirs' CMAKE_INSTALL_DATADIR names it.
constexpr std::string_view data_dir_relative = GLINT_DATA_DIR_RELATIVE;

std::filesystem::path program_prefix() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || program.empty()) return {};
  return program.parent_path().parent_path();
}

}  // namespace

std::string program_data_dir() {
  const std::filesystem::path prefix = program_prefix();
  return prefix.empty() ? std::string() : (prefix / data_dir_relative).lexically_normal().string();
}

std::vector<std::string> font_search_path() {
  std::vector<std::string> folders;
  if (const char* data = std::getenv(data_dir_variable); data != nullptr && *data != '\0')
    folders.push_back((std::filesystem::path(data) / "fonts").string());
  if (const std::string data = program_data_dir(); !data.empty())
    folders.push_back((std::filesystem::path(data) / "fonts").string());
  folders.push_back((std::filesystem::path(GLINT_INSTALL_PREFIX) / data_dir_relative / "fonts").string());
  const std::string_view found = GLINT_FONT_FALLBACK_DIRS;
  for (std::size_t start = 0; start < found.size();) {
    const std::size_t end = std::min(found.find(':', start), found.size());
    if (end > start) folders.emplace_back(found.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

Result<std::string> find_font_file(const std::string& name) {
  std::string tried;
  for (const std::string& folder : font_search_path()) {
    const std::filesystem::path path = std::filesystem::path(folder) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return path.string();
    tried += (tried.empty() ? "" : ", ") + path.string();
  }
  return make_error("not found; tried " + tried, name);
}

}  // namespace glint::glut
