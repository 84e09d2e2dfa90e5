#pragma once
// The benchmark's generated OBJ files: a 2000-column height-field grid, all
// vertices first, then triangles, as Blender writes them. The same size
// gives the same bytes on every run (printf of values computed from the
// grid position only); the files are written at benchmark time, never stored.

#include <string>

namespace glint::bench {

enum class GridKind { positions, full };  // `v` + `f a b c`; or `v`, `vt`, `vn` + `f a/a/a b/b/b c/c/c`

// Writes the grid, sized to about target_mb megabytes (10^6 bytes), to path;
// returns false (errno set) when the file cannot be written.
bool write_grid_obj(const std::string& path, double target_mb, GridKind kind);

}  // namespace glint::bench
