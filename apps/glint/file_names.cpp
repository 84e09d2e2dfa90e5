#include "file_names.h"

#include <cctype>
#include <filesystem>

namespace glint::cli {

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string mtl_beside(const std::string& obj_path) {
  const std::filesystem::path obj(obj_path);
  return (obj.parent_path() / (obj.stem().string() + ".mtl")).string();
}

Status reserve_outputs(OutputSet& outputs, const std::vector<std::string>& paths) {
  for (const std::string& path : paths)
    if (!path.empty()) GLINT_TRY(outputs.add(path));
  return {};
}

}  // namespace glint::cli
