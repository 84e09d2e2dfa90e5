# The headless GLUT (freeglut's API) on glint's OpenGL: one window that is a
# glint drawable, a main loop on a virtual clock, frames written as PNG files,
# freeglut's shapes and GLUT's fonts.
find_package(ZLIB REQUIRED)  # the X11 PCF fonts are gzip-compressed
glint_module(glut DEPS glint_gl glint::core glint::geometry glint::render PRIVATE_DEPS ZLIB::ZLIB)

# GLUT's fonts, read at run time (see src/glut/font_files.cpp for the search
# order): the X11 PCF fonts GLUT's bitmap fonts were made from (Debian's
# xfonts-base, xfonts-75dpi) and the Hershey Roman Simplex of its stroke fonts
# (hershey-fonts-data). GLINT_FONT_FILES lists the files found here, for the
# install rules to copy into ${CMAKE_INSTALL_DATADIR}/glint/fonts; a build
# tree finds them where CMake found them.
include(GNUInstallDirs)
set(glint_font_names
    8x13-ISO8859-1.pcf.gz 9x15-ISO8859-1.pcf.gz timR10-ISO8859-1.pcf.gz timR24-ISO8859-1.pcf.gz
    helvR10-ISO8859-1.pcf.gz helvR12-ISO8859-1.pcf.gz helvR18-ISO8859-1.pcf.gz rowmans.jhf)
set(font_files "")
set(font_fallbacks "")
foreach(font ${glint_font_names})
  string(MAKE_C_IDENTIFIER "GLINT_FONT_${font}" variable)
  find_file(${variable} ${font} PATHS /usr/share/fonts/X11/misc /usr/share/fonts/X11/75dpi /usr/share/hershey-fonts
            NO_DEFAULT_PATH DOC "GLUT font ${font}")
  if(${variable})
    list(APPEND font_files ${${variable}})
    get_filename_component(folder ${${variable}} DIRECTORY)
    list(APPEND font_fallbacks ${folder})
  else()
    message(STATUS "glint: GLUT font ${font} not found (Debian packages xfonts-base, xfonts-75dpi, hershey-fonts-data)")
  endif()
endforeach()
list(REMOVE_DUPLICATES font_fallbacks)
list(JOIN font_fallbacks ":" font_fallbacks)
set(GLINT_FONT_FILES ${font_files} CACHE INTERNAL "GLUT's font files, to install into ${CMAKE_INSTALL_DATADIR}/glint/fonts")
set_source_files_properties(font_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "GLINT_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";GLINT_DATA_DIR_RELATIVE=\"${CMAKE_INSTALL_DATADIR}/glint\";GLINT_FONT_FALLBACK_DIRS=\"${font_fallbacks}\"")

# glutGetProcAddress's table, from the headers (cmake/GlintProcTable.cmake).
set(glint_gl_headers ${PROJECT_SOURCE_DIR}/include/glint/gl/GL)
set(proc_table ${CMAKE_CURRENT_BINARY_DIR}/proc_table.cpp)
add_custom_command(
  OUTPUT ${proc_table}
  COMMAND ${CMAKE_COMMAND} -DHEADERS=${glint_gl_headers} -DOUTPUT=${proc_table}
          -P ${PROJECT_SOURCE_DIR}/cmake/GlintProcTable.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/GlintProcTable.cmake ${glint_gl_headers}/gl.h ${glint_gl_headers}/glext.h
          ${glint_gl_headers}/glu.h ${glint_gl_headers}/freeglut_std.h ${glint_gl_headers}/freeglut_ext.h
  COMMENT "Generating glutGetProcAddress's table")
target_sources(glint_glut PRIVATE ${proc_table})
target_link_libraries(glint_glut PUBLIC glint_glu)
