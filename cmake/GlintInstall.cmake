# What `cmake --install` puts under the prefix: the command line, the module
# libraries, the public headers, the CMake package (glintConfig.cmake with the
# targets glint::glint and glint::<module>) and the pkg-config files
# glint-gl.pc and glint.pc; glint-gl.pc is also written into the build tree.
# All of it is derived from the libraries the module folders define and their
# link dependencies, so a new module needs no edit here; a new external
# package needs one entry in glint_external_dependency().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GLINT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glint)
set(GLINT_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# How a static library's external dependency is found again by whoever links
# the installed library. Sets in the caller:
#   dep_find         blocks of glintConfig.cmake that bring back the imported target
#   dep_pc           its pkg-config module
#   dep_header_only  TRUE when it adds nothing to the link (needed only by C++ code including glint's headers)
#   dep_flags        link flags for the .pc files when there is no pkg-config module
#   dep_deb          the Debian package with its headers and libraries for linking
function(glint_external_dependency target)
  set(find "find_dependency(${target})")
  set(pc "")
  set(header_only FALSE)
  set(flags "")
  if(target STREQUAL "PNG::PNG")
    set(find "find_dependency(PNG)")
    set(pc libpng)
    set(deb libpng-dev)
  elseif(target STREQUAL "JPEG::JPEG")
    set(find "find_dependency(JPEG)")
    set(pc libjpeg)
    set(deb libjpeg-dev)
  elseif(target STREQUAL "ZLIB::ZLIB")
    set(find "find_dependency(ZLIB)")
    set(pc zlib)
    set(deb zlib1g-dev)
  elseif(target STREQUAL "Threads::Threads")
    set(find "find_dependency(Threads)")
    set(flags -pthread)
    set(deb "")  # the C library's own threads
  elseif(target STREQUAL "glm::glm")
    set(find "find_dependency(glm)")
    set(pc glm)
    set(header_only TRUE)
    set(deb libglm-dev)
  elseif(target STREQUAL "nlohmann_json::nlohmann_json")
    set(find "find_dependency(nlohmann_json 3.10)")
    set(pc nlohmann_json)
    set(header_only TRUE)
    set(deb nlohmann-json3-dev)
  elseif(target STREQUAL "assimp::assimp")
    set(find "find_dependency(assimp)")
    set(pc assimp)
    set(deb libassimp-dev)
  elseif(target STREQUAL "MPI::MPI_CXX")
    set(find "find_dependency(MPI COMPONENTS CXX)")
    set(pc ompi-cxx)
    set(deb libopenmpi-dev)
  elseif(target MATCHES "^PkgConfig::(.+)$")
    # pkg_check_modules(PREFIX ... IMPORTED_TARGET module) made it: repeat that call.
    set(prefix ${CMAKE_MATCH_1})
    set(pc ${${prefix}_MODULE_NAME})
    set(debian_packages "libhwy=libhwy-dev" "mpfr=libmpfr-dev" "cpp-httplib=libcpp-httplib-dev" "OpenEXR=libopenexr-dev"
        "libavcodec=libavcodec-dev" "libavformat=libavformat-dev" "libswscale=libswscale-dev"
        "libavutil=libavutil-dev")
    list(FILTER debian_packages INCLUDE REGEX "^${pc}=")
    if(NOT pc OR NOT debian_packages)
      message(FATAL_ERROR "${target}: describe this dependency in glint_external_dependency() "
                          "(cmake/GlintInstall.cmake): one pkg-config module and its Debian package")
    endif()
    string(REPLACE "${pc}=" "" deb "${debian_packages}")
    set(find "find_dependency(PkgConfig)" "if(NOT TARGET ${target})
  pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${pc})
  if(NOT ${prefix}_FOUND)
    set(glint_FOUND FALSE)
    set(glint_NOT_FOUND_MESSAGE \"glint needs the pkg-config module ${pc}\")
    return()
  endif()
endif()")
  else()
    message(FATAL_ERROR "${target}: describe this dependency in glint_external_dependency() "
                        "(cmake/GlintInstall.cmake) so that the installed package can find it")
  endif()
  set(dep_find "${find}" PARENT_SCOPE)
  set(dep_pc "${pc}" PARENT_SCOPE)
  set(dep_header_only ${header_only} PARENT_SCOPE)
  set(dep_flags "${flags}" PARENT_SCOPE)
  set(dep_deb "${deb}" PARENT_SCOPE)
endfunction()

function(glint_visit_links target)
  get_property(visited GLOBAL PROPERTY glint_closure_visited)
  if(target IN_LIST visited)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY glint_closure_visited ${target})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(links ${target} LINK_LIBRARIES)
  endif()
  foreach(link IN LISTS links)
    if(NOT link OR link MATCHES "-NOTFOUND$")
      continue()
    endif()
    # An external imported target is visible only in the folder that found it,
    # so externals are known by their names; glint's own targets are global.
    if(TARGET ${link})
      get_target_property(aliased ${link} ALIASED_TARGET)
      if(aliased)
        set(link ${aliased})
      endif()
    endif()
    if(link IN_LIST GLINT_INSTALLED_TARGETS)
      glint_visit_links(${link})
    elseif(link MATCHES "::")
      set_property(GLOBAL APPEND PROPERTY glint_closure_externals ${link})
    else()
      message(FATAL_ERROR "${target} links ${link}: link a namespaced target (PNG::PNG) "
                          "so that the installed package can find it again")
    endif()
  endforeach()
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    set_property(GLOBAL APPEND PROPERTY glint_closure_modules ${target})
  endif()
endfunction()

# glint_link_closure(<modules_var> <externals_var> roots...): the glint
# libraries the roots need, in link order (each before the libraries it uses),
# and the external targets those link, each named once.
function(glint_link_closure modules_var externals_var)
  foreach(property visited modules externals)
    set_property(GLOBAL PROPERTY glint_closure_${property} "")
  endforeach()
  foreach(root IN LISTS ARGN)
    glint_visit_links(${root})
  endforeach()
  get_property(modules GLOBAL PROPERTY glint_closure_modules)
  get_property(externals GLOBAL PROPERTY glint_closure_externals)
  list(REVERSE modules)
  list(REMOVE_DUPLICATES externals)
  set(${modules_var} ${modules} PARENT_SCOPE)
  set(${externals_var} ${externals} PARENT_SCOPE)
endfunction()

# glint_pkg_config(NAME name DESCRIPTION text CFLAGS_SUBDIR dir ROOTS targets... [BUILD_TREE] [C_LINK]):
# NAME.pc for the installed prefix (paths relative to the file, so that the
# prefix can move) and, with BUILD_TREE, NAME.pc in the build directory with
# the source headers and the built archives. The libraries are static only, so
# everything they link goes in Requires and Libs. C_LINK: adds the C++ runtime
# for programs linked by a C compiler, and leaves out header-only C++ packages.
function(glint_pkg_config)
  cmake_parse_arguments(ARG "BUILD_TREE;C_LINK" "NAME;DESCRIPTION;CFLAGS_SUBDIR" "ROOTS" ${ARGN})
  glint_link_closure(modules externals ${ARG_ROOTS})
  set(requires "")
  set(flags "")
  foreach(external IN LISTS externals)
    glint_external_dependency(${external})
    if(dep_pc AND NOT (ARG_C_LINK AND dep_header_only))
      list(APPEND requires ${dep_pc})
    endif()
    list(APPEND flags ${dep_flags})
  endforeach()
  if(ARG_C_LINK)
    list(APPEND flags -lstdc++ -lm)
  endif()
  string(JOIN " " GLINT_PC_REQUIRES ${requires})
  string(JOIN " " flags ${flags})
  set(GLINT_PC_NAME ${ARG_NAME})
  set(GLINT_PC_DESCRIPTION ${ARG_DESCRIPTION})
  set(GLINT_PC_CFLAGS "-I\${includedir}${ARG_CFLAGS_SUBDIR}")
  set(staging ${CMAKE_BINARY_DIR}/pkgconfig-staging)

  file(RELATIVE_PATH GLINT_PC_PREFIX_FROM_FILE /prefix/${GLINT_INSTALL_PKGCONFIGDIR} /prefix)
  string(REGEX REPLACE "/$" "" GLINT_PC_PREFIX_FROM_FILE ${GLINT_PC_PREFIX_FROM_FILE})
  set(GLINT_PC_LOCATION
      "prefix=\${pcfiledir}/${GLINT_PC_PREFIX_FROM_FILE}\nincludedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}\nlibdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(GLINT_PC_LIBS "-L\${libdir}")
  foreach(module IN LISTS modules)
    string(APPEND GLINT_PC_LIBS " -l$<TARGET_FILE_BASE_NAME:${module}>")
  endforeach()
  string(APPEND GLINT_PC_LIBS " ${flags}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/glint.pc.in ${staging}/${ARG_NAME}-install.pc.in @ONLY)
  file(GENERATE OUTPUT ${staging}/${ARG_NAME}.pc INPUT ${staging}/${ARG_NAME}-install.pc.in)
  install(FILES ${staging}/${ARG_NAME}.pc DESTINATION ${GLINT_INSTALL_PKGCONFIGDIR})

  if(ARG_BUILD_TREE)
    set(GLINT_PC_LOCATION "includedir=${PROJECT_SOURCE_DIR}/include")
    set(GLINT_PC_LIBS "")
    foreach(module IN LISTS modules)
      string(APPEND GLINT_PC_LIBS "$<TARGET_FILE:${module}> ")
    endforeach()
    string(APPEND GLINT_PC_LIBS "${flags}")
    configure_file(${PROJECT_SOURCE_DIR}/cmake/glint.pc.in ${staging}/${ARG_NAME}-build.pc.in @ONLY)
    file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/${ARG_NAME}.pc INPUT ${staging}/${ARG_NAME}-build.pc.in)
  endif()
endfunction()

# Public include folders inside the source tree (such as glint_gl's folder
# of drop-in GL/ headers) become the same folders under the prefix.
function(glint_relocate_include_dirs target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(relocated "")
  foreach(dir IN LISTS dirs)
    if(dir MATCHES "^\\$<")
      list(APPEND relocated "${dir}")
    elseif(dir MATCHES "^${PROJECT_SOURCE_DIR}/include(/.*)?$")
      list(APPEND relocated "$<BUILD_INTERFACE:${dir}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}${CMAKE_MATCH_1}>")
    else()
      message(FATAL_ERROR "${target}: its public include folder ${dir} is not under include/, so it cannot be installed")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${relocated}")
endfunction()

# Every library a module folder defines (the modules of GLINT_MODULE_TARGETS
# and any interface target grouping them), and glint::glint.
set(GLINT_INSTALLED_TARGETS glint)
foreach(module IN LISTS GLINT_MODULES)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${module})
    get_property(targets DIRECTORY ${PROJECT_SOURCE_DIR}/src/${module} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type MATCHES "^(STATIC|INTERFACE)_LIBRARY$")
        list(APPEND GLINT_INSTALLED_TARGETS ${target})
      endif()
    endforeach()
  endif()
endforeach()

# Each is installed as glint::X where the build calls it glint::X (the alias
# naming it), else as glint::<its name without glint_>.
set(alias_names "")
foreach(target IN LISTS GLINT_INSTALLED_TARGETS)
  string(REGEX REPLACE "^glint_" "" name ${target})
  list(APPEND alias_names ${name})
endforeach()
foreach(target IN LISTS GLINT_INSTALLED_TARGETS)
  string(REGEX REPLACE "^glint_" "" export_name ${target})
  foreach(name IN LISTS alias_names)
    if(TARGET glint::${name})
      get_target_property(aliased glint::${name} ALIASED_TARGET)
      if(aliased STREQUAL target)
        set(export_name ${name})
        break()
      elseif(name STREQUAL export_name)
        set(export_name ${target})  # its short name belongs to another target
      endif()
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  glint_relocate_include_dirs(${target})
endforeach()

install(TARGETS glint_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${GLINT_INSTALLED_TARGETS} EXPORT glintTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The drop-in GL/ headers land in include/glint/gl/GL, away from the system's include/GL.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})
# Run-time data the libraries find relative to the prefix: GLUT's fonts, when
# the glut module lists them in GLINT_FONT_FILES.
if(GLINT_FONT_FILES)
  install(FILES ${GLINT_FONT_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/glint/fonts)
endif()

glint_link_closure(all_modules all_externals ${GLINT_INSTALLED_TARGETS})
set(find_blocks "")
set(GLINT_DEBIAN_DEV_PACKAGES "")
foreach(external IN LISTS all_externals)
  glint_external_dependency(${external})
  list(APPEND find_blocks ${dep_find})
  list(APPEND GLINT_DEBIAN_DEV_PACKAGES ${dep_deb})
endforeach()
list(REMOVE_DUPLICATES find_blocks)
list(REMOVE_DUPLICATES GLINT_DEBIAN_DEV_PACKAGES)
string(JOIN "\n" GLINT_FIND_DEPENDENCIES ${find_blocks})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake-package/glintConfig.cmake
                              INSTALL_DESTINATION ${GLINT_INSTALL_CMAKEDIR})
# Before 1.0 a minor version may change the API: only the same 0.MINOR is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake-package/glintConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake-package/glintConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake-package/glintConfigVersion.cmake
        DESTINATION ${GLINT_INSTALL_CMAKEDIR})

# glint-gl.pc: OpenGL, GLU and GLUT, whether one module or several provide them.
set(gl_roots "")
foreach(name gl glu glut)
  if(TARGET glint_${name})
    list(APPEND gl_roots glint_${name})
  endif()
endforeach()
if(gl_roots)
  glint_pkg_config(NAME glint-gl BUILD_TREE C_LINK CFLAGS_SUBDIR /glint/gl ROOTS ${gl_roots}
                   DESCRIPTION "glint's software OpenGL 1.x, GLU 1.3 and headless GLUT (frames written as PNG files)")
endif()
glint_pkg_config(NAME glint ROOTS glint
                 DESCRIPTION "glint's C++ libraries: geometry, models, colour, rendering, scenes and fractals")
