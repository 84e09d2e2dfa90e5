#pragma once
// What the commands read off their output files' names, and how they reserve them.

#include <string>
#include <vector>

#include <glint/core/file.h>

namespace glint::cli {

// The name's extension in lower case, with its dot (".obj"), or "" when none.
std::string extension_of(const std::string& path);

// The MTL file written beside an OBJ, named after the OBJ's stem.
std::string mtl_beside(const std::string& obj_path);

// Adds every non-empty path to `outputs` before the work starts, stopping at
// the first that cannot be written.
Status reserve_outputs(OutputSet& outputs, const std::vector<std::string>& paths);

}  // namespace glint::cli
