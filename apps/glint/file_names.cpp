#include "file_names.h"

#include <glint/core/text.h>

namespace glint::cli {

std::string extension_of(const std::string& path) { return file_extension(path); }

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
