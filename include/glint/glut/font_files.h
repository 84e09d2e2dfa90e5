#pragma once
// Where the headless GLUT finds its font files (the X11 PCF fonts of the
// bitmap fonts, the Hershey font of the stroke fonts), in this order:
//   1. $GLINT_DATA_DIR/fonts (GLINT_DATA_DIR names glint's data folder);
//   2. glint's data folder beside the running program's install prefix:
//      <program's folder>/../share/glint/fonts (an installed, relocated tree);
//   3. the data folder of the prefix glint was configured with
//      (CMAKE_INSTALL_PREFIX/CMAKE_INSTALL_DATADIR/glint/fonts);
//   4. the folders where CMake found each font at configure time (the
//      Debian packages' folders), so that a build tree finds them.

#include <string>
#include <vector>

#include <glint/core/result.h>

namespace glint::glut {

inline constexpr const char* data_dir_variable = "GLINT_DATA_DIR";

// glint's data folder beside the running program's install prefix
// (<program's folder>/../share/glint), or "" when the program's path is
// unknown. `glint run` hands its own to the programs it runs as
// $GLINT_DATA_DIR, so they find the fonts of a relocated prefix.
std::string program_data_dir();

// The folders searched for font files, in order (see above).
std::vector<std::string> font_search_path();
// The path of the font file `name` (e.g. "8x13-ISO8859-1.pcf.gz"); the error
// lists every path tried.
Result<std::string> find_font_file(const std::string& name);

}  // namespace glint::glut
