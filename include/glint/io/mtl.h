#pragma once
// Wavefront MTL reader: newmtl blocks with Ka Kd Ks Ke Ns d Tr illum and the
// map_ statements (map_Kd, map_Ks, map_Ka, map_Ke, map_Ns, map_d, map_bump,
// bump, disp, decal, refl, norm and the PBR map_Pr/Pm/Ps), texture options kept.

#include <string>
#include <string_view>
#include <vector>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>

namespace glint::io {

struct MtlOptions {
  bool skip_bad_statements = false;  // warn and go on instead of failing
  std::size_t max_warnings = 100;
  std::string confine_to;  // not empty: read_mtl refuses a texture outside this folder
};

// Parses MTL text. Texture files are joined to `base_dir` (the MTL file's
// folder) unless absolute; `name` is used in messages. Warnings (unknown
// statements, skipped bad ones) are appended to `warnings`. Text whose first
// statement is not one of MTL's is no material library: the error names the
// line, and nothing the text holds is quoted.
Result<std::vector<geometry::MeshMaterial>> parse_mtl(std::string_view text, const std::string& name,
                                                      const std::string& base_dir, std::vector<std::string>& warnings,
                                                      const MtlOptions& options = {});

// Reads an MTL file (a regular file only). A texture that is missing or not
// a readable regular file is a warning.
Result<std::vector<geometry::MeshMaterial>> read_mtl(const std::string& path, std::vector<std::string>& warnings,
                                                     const MtlOptions& options = {});

}  // namespace glint::io
