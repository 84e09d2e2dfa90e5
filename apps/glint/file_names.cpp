#include "file_names.h"

#include <glint/core/text.h>

namespace glint::cli {

std::string extension_of(const std::string& path) { return file_extension(path); }

}  // namespace glint::cli
