#pragma once
// The OpenGL 1.1, GLU 1.3 and freeglut entry points of Mesa's headers that glint does
// not implement on this branch, each with the reason. glint's headers do not
// declare them (every declared function links); header_values_test.cpp
// checks that every other entry point of Mesa's gl.h (up to OpenGL 1.1) and
// glu.h is declared, and link_test.cpp that each one listed here still fails
// to link, so that whoever implements one must move it from here into the
// header.

#include <array>
#include <string_view>

namespace glint::test {

struct PendingEntryPoint {
  std::string_view name;
  std::string_view reason;
};

inline constexpr std::string_view on_fog_stencil_branch =
    "implemented on another branch (fog, stencil, accumulation, logic op)";
inline constexpr std::string_view on_pixels_branch =
    "implemented on another branch (pixel rectangles: glDrawPixels, glPixelTransfer/Map/Zoom, glCopyPixels, "
    "glRasterPos)";
inline constexpr std::string_view on_textures_branch =
    "implemented on another branch (textures: texgen, copy/get tex image, texture queries)";
inline constexpr std::string_view on_clip_stipple_branch =
    "implemented on another branch (clip planes and stipple)";
inline constexpr std::string_view on_tessellator_branch = "implemented on another branch (the GLU tessellator)";
inline constexpr std::string_view not_in_glint_glu = "not implemented in glint's GLU yet";

inline constexpr PendingEntryPoint pending_entry_points[] = {
    {"glAccum", on_fog_stencil_branch},
    {"glClearAccum", on_fog_stencil_branch},
    {"glClearStencil", on_fog_stencil_branch},
    {"glFogf", on_fog_stencil_branch},
    {"glFogfv", on_fog_stencil_branch},
    {"glFogi", on_fog_stencil_branch},
    {"glFogiv", on_fog_stencil_branch},
    {"glLogicOp", on_fog_stencil_branch},
    {"glStencilFunc", on_fog_stencil_branch},
    {"glStencilMask", on_fog_stencil_branch},
    {"glStencilOp", on_fog_stencil_branch},
    {"glCopyPixels", on_pixels_branch},
    {"glDrawPixels", on_pixels_branch},
    {"glGetPixelMapfv", on_pixels_branch},
    {"glGetPixelMapuiv", on_pixels_branch},
    {"glGetPixelMapusv", on_pixels_branch},
    {"glPixelMapfv", on_pixels_branch},
    {"glPixelMapuiv", on_pixels_branch},
    {"glPixelMapusv", on_pixels_branch},
    {"glPixelTransferf", on_pixels_branch},
    {"glPixelTransferi", on_pixels_branch},
    {"glPixelZoom", on_pixels_branch},
    {"glRasterPos2sv", on_pixels_branch},
    {"glRasterPos3sv", on_pixels_branch},
    {"glRasterPos4sv", on_pixels_branch},
    {"glAreTexturesResident", on_textures_branch},
    {"glCopyTexImage1D", on_textures_branch},
    {"glCopyTexImage2D", on_textures_branch},
    {"glCopyTexSubImage1D", on_textures_branch},
    {"glCopyTexSubImage2D", on_textures_branch},
    {"glGetTexEnvfv", on_textures_branch},
    {"glGetTexEnviv", on_textures_branch},
    {"glGetTexGendv", on_textures_branch},
    {"glGetTexGenfv", on_textures_branch},
    {"glGetTexGeniv", on_textures_branch},
    {"glGetTexImage", on_textures_branch},
    {"glGetTexLevelParameterfv", on_textures_branch},
    {"glGetTexLevelParameteriv", on_textures_branch},
    {"glPrioritizeTextures", on_textures_branch},
    {"glTexGend", on_textures_branch},
    {"glTexGendv", on_textures_branch},
    {"glTexGenf", on_textures_branch},
    {"glTexGenfv", on_textures_branch},
    {"glTexGeni", on_textures_branch},
    {"glTexGeniv", on_textures_branch},
    {"glTexSubImage1D", on_textures_branch},
    {"glClipPlane", on_clip_stipple_branch},
    {"glGetClipPlane", on_clip_stipple_branch},
    {"glGetPolygonStipple", on_clip_stipple_branch},
    {"glLineStipple", on_clip_stipple_branch},
    {"glPolygonStipple", on_clip_stipple_branch},
    {"gluBeginPolygon", on_tessellator_branch},
    {"gluDeleteTess", on_tessellator_branch},
    {"gluEndPolygon", on_tessellator_branch},
    {"gluGetTessProperty", on_tessellator_branch},
    {"gluNewTess", on_tessellator_branch},
    {"gluNextContour", on_tessellator_branch},
    {"gluTessBeginContour", on_tessellator_branch},
    {"gluTessBeginPolygon", on_tessellator_branch},
    {"gluTessCallback", on_tessellator_branch},
    {"gluTessEndContour", on_tessellator_branch},
    {"gluTessEndPolygon", on_tessellator_branch},
    {"gluTessNormal", on_tessellator_branch},
    {"gluTessProperty", on_tessellator_branch},
    {"gluTessVertex", on_tessellator_branch},
    {"gluBuild1DMipmapLevels", not_in_glint_glu},
    {"gluBuild1DMipmaps", not_in_glint_glu},
    {"gluBuild2DMipmapLevels", not_in_glint_glu},
    {"gluBuild3DMipmapLevels", not_in_glint_glu},
    {"gluBuild3DMipmaps", not_in_glint_glu},
    {"gluNurbsCallbackData", not_in_glint_glu},
    {"gluNurbsCallbackDataEXT", not_in_glint_glu},
    {"gluUnProject4", not_in_glint_glu},
};

// freeglut's functions glint's GLUT does not implement yet (none now).
inline constexpr std::array<PendingEntryPoint, 0> pending_glut_functions{};

}  // namespace glint::test
