/* glint's GL/glew.h, for programs that reach OpenGL's newer entry points
 * through GLEW. glint links every entry point it has directly, so there is
 * nothing to load: glewInit succeeds, the names are glint's own functions
 * (declared by gl.h and glext.h), and each GLEW_<name> flag asks glint's
 * version and extension strings, so a program sees what glint really has.
 * Header only: such a program needs no libGLEW, just glint-gl.pc. */
#ifndef __glew_h__
#define __glew_h__
#define __GLEW_H__

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>

#include <string.h>

#define GLEW_OK 0
#define GLEW_NO_ERROR 0
#define GLEW_ERROR_NO_GL_VERSION 1
#define GLEW_ERROR_GL_VERSION_10_ONLY 2
#define GLEW_ERROR_GLX_VERSION_11_ONLY 3
#define GLEW_ERROR_NO_GLX_DISPLAY 4
#define GLEW_VERSION 1
#define GLEW_VERSION_MAJOR 2
#define GLEW_VERSION_MINOR 3
#define GLEW_VERSION_MICRO 4

#ifdef __GNUC__
#define GLINT_GLEW_UNUSED __attribute__((unused))
#else
#define GLINT_GLEW_UNUSED
#endif

/* Set by programs for core profiles; glint has one context, so it changes nothing. */
static GLboolean glewExperimental GLINT_GLEW_UNUSED = GL_FALSE;

static GLenum glewInit(void) GLINT_GLEW_UNUSED;
static GLenum glewInit(void) { return GLEW_OK; }

/* Whether `name` (one word, e.g. GL_ARB_multitexture) is one of glint's
 * extensions, or `GL_VERSION_M_N` a version glint's GL_VERSION reaches. */
static GLboolean glewGetExtension(const char* name) GLINT_GLEW_UNUSED;
static GLboolean glewGetExtension(const char* name) {
  const size_t length = strlen(name);
  if (length == 0) return GL_FALSE;
  if (strncmp(name, "GL_VERSION_", 11) == 0 && length == 14 && name[12] == '_') {
    const char* version = (const char*)glGetString(GL_VERSION);
    if (version == NULL || strlen(version) < 3) return GL_FALSE;
    const int have = (version[0] - '0') * 10 + (version[2] - '0');
    const int want = (name[11] - '0') * 10 + (name[13] - '0');
    return have >= want ? GL_TRUE : GL_FALSE;
  }
  const char* extensions = (const char*)glGetString(GL_EXTENSIONS);
  for (const char* at = extensions; at != NULL && (at = strstr(at, name)) != NULL; at += length) {
    const int starts_word = at == extensions || at[-1] == ' ';
    const int ends_word = at[length] == '\0' || at[length] == ' ';
    if (starts_word && ends_word) return GL_TRUE;
  }
  return GL_FALSE;
}

/* Whether every space-separated name in `names` is supported. */
static GLboolean glewIsSupported(const char* names) GLINT_GLEW_UNUSED;
static GLboolean glewIsSupported(const char* names) {
  char word[128];
  while (*names != '\0') {
    while (*names == ' ') ++names;
    size_t n = 0;
    while (names[n] != '\0' && names[n] != ' ') ++n;
    if (n == 0) break;
    if (n >= sizeof word) return GL_FALSE;
    memcpy(word, names, n);
    word[n] = '\0';
    if (!glewGetExtension(word)) return GL_FALSE;
    names += n;
  }
  return GL_TRUE;
}

static const GLubyte* glewGetErrorString(GLenum error) GLINT_GLEW_UNUSED;
static const GLubyte* glewGetErrorString(GLenum error) {
  return (const GLubyte*)(error == GLEW_OK ? "No error" : "Unknown error");
}

static const GLubyte* glewGetString(GLenum name) GLINT_GLEW_UNUSED;
static const GLubyte* glewGetString(GLenum name) {
  return (const GLubyte*)(name == GLEW_VERSION ? "2.3.4" : NULL);
}

#define GLEW_VERSION_1_1 glewGetExtension("GL_VERSION_1_1")
#define GLEW_VERSION_1_2 glewGetExtension("GL_VERSION_1_2")
#define GLEW_VERSION_1_3 glewGetExtension("GL_VERSION_1_3")
#define GLEW_VERSION_1_4 glewGetExtension("GL_VERSION_1_4")
#define GLEW_VERSION_1_5 glewGetExtension("GL_VERSION_1_5")
#define GLEW_ARB_imaging glewGetExtension("GL_ARB_imaging")
#define GLEW_ARB_multisample glewGetExtension("GL_ARB_multisample")
#define GLEW_ARB_multitexture glewGetExtension("GL_ARB_multitexture")
#define GLEW_ARB_point_parameters glewGetExtension("GL_ARB_point_parameters")
#define GLEW_ARB_texture_cube_map glewGetExtension("GL_ARB_texture_cube_map")
#define GLEW_ARB_texture_env_combine glewGetExtension("GL_ARB_texture_env_combine")
#define GLEW_ARB_texture_env_dot3 glewGetExtension("GL_ARB_texture_env_dot3")
#define GLEW_ARB_window_pos glewGetExtension("GL_ARB_window_pos")
#define GLEW_ARB_depth_texture glewGetExtension("GL_ARB_depth_texture")
#define GLEW_ARB_shadow glewGetExtension("GL_ARB_shadow")
#define GLEW_EXT_bgra glewGetExtension("GL_EXT_bgra")
#define GLEW_EXT_fog_coord glewGetExtension("GL_EXT_fog_coord")
#define GLEW_EXT_multi_draw_arrays glewGetExtension("GL_EXT_multi_draw_arrays")
#define GLEW_EXT_packed_pixels glewGetExtension("GL_EXT_packed_pixels")
#define GLEW_EXT_texture3D glewGetExtension("GL_EXT_texture3D")
#define GLEW_EXT_texture_env_combine glewGetExtension("GL_EXT_texture_env_combine")

#endif
