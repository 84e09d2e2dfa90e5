/* glint's freeglut extensions: glutLeaveMainLoop, glutMainLoopEvent,
 * glutSetOption, string drawing and font heights, the teacup,
 * teaspoon and Sierpinski sponge, glutGetProcAddress, context and error-function
 * settings, and freeglut's further callbacks (accepted; the multi-pointer
 * ones are never called). */
#ifndef GLINT_GL_FREEGLUT_EXT_H
#define GLINT_GL_FREEGLUT_EXT_H

#include <GL/freeglut_std.h>

#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GLUT_ACTION_EXIT 0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION 2
#define GLUT_CREATE_NEW_CONTEXT 0
#define GLUT_USE_CURRENT_CONTEXT 1
#define GLUT_FORCE_INDIRECT_CONTEXT 0
#define GLUT_ALLOW_DIRECT_CONTEXT 1
#define GLUT_TRY_DIRECT_CONTEXT 2
#define GLUT_FORCE_DIRECT_CONTEXT 3

#define GLUT_INIT_STATE 0x007C
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
#define GLUT_WINDOW_BORDER_WIDTH 0x01FA
#define GLUT_WINDOW_BORDER_HEIGHT 0x01FB
#define GLUT_VERSION 0x01FC
#define GLUT_RENDERING_CONTEXT 0x01FD
#define GLUT_DIRECT_RENDERING 0x01FE
#define GLUT_FULL_SCREEN 0x01FF
#define GLUT_SKIP_STALE_MOTION_EVENTS 0x0204
#define GLUT_GEOMETRY_VISUALIZE_NORMALS 0x0205

#define GLUT_INIT_MAJOR_VERSION 0x0200
#define GLUT_INIT_MINOR_VERSION 0x0201
#define GLUT_INIT_FLAGS 0x0202
#define GLUT_INIT_PROFILE 0x0203
#define GLUT_DEBUG 0x0001
#define GLUT_FORWARD_COMPATIBLE 0x0002
#define GLUT_CORE_PROFILE 0x0001
#define GLUT_COMPATIBILITY_PROFILE 0x0002

#define GLUT_KEY_NUM_LOCK 0x006D
#define GLUT_KEY_BEGIN 0x006E
#define GLUT_KEY_DELETE 0x006F
#define GLUT_KEY_SHIFT_L 0x0070
#define GLUT_KEY_SHIFT_R 0x0071
#define GLUT_KEY_CTRL_L 0x0072
#define GLUT_KEY_CTRL_R 0x0073
#define GLUT_KEY_ALT_L 0x0074
#define GLUT_KEY_ALT_R 0x0075
#define GLUT_KEY_SUPER_L 0x0076
#define GLUT_KEY_SUPER_R 0x0077
#define GLUT_ACTIVE_SUPER 0x0008

#define GLUT_WINDOW_HEADER_HEIGHT 0x01FB
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS 0x0206
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207
#define GLUT_WINDOW_SRGB 0x007D
#define GLUT_AUX 0x1000
#define GLUT_AUX1 0x1000
#define GLUT_AUX2 0x2000
#define GLUT_AUX3 0x4000
#define GLUT_AUX4 0x8000
#define GLUT_CAPTIONLESS 0x0400
#define GLUT_BORDERLESS 0x0800
#define GLUT_SRGB 0x1000
#define GLUT_SPACEBALL_BUTTON_A 0x0001
#define GLUT_SPACEBALL_BUTTON_B 0x0002
#define GLUT_SPACEBALL_BUTTON_C 0x0004
#define GLUT_SPACEBALL_BUTTON_D 0x0008
#define GLUT_SPACEBALL_BUTTON_E 0x0010
#define GLUT_HAS_MULTI 1
#define GLUT_APPSTATUS_PAUSE 0x0001
#define GLUT_APPSTATUS_RESUME 0x0002

void glutMainLoopEvent(void);
void glutLeaveMainLoop(void);
void glutExit(void);
void glutSetOption(GLenum optionFlag, int value);
void glutCloseFunc(void (*callback)(void));
void glutWMCloseFunc(void (*callback)(void));
void glutMouseWheelFunc(void (*callback)(int wheel, int direction, int x, int y));
void* glutGetWindowData(void);
void glutSetWindowData(void* data);
void glutBitmapString(void* font, const unsigned char* string);
void glutStrokeString(void* font, const unsigned char* string);
int glutBitmapHeight(void* font);
GLfloat glutStrokeHeight(void* font);
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
void glutWireRhombicDodecahedron(void);
void glutSolidRhombicDodecahedron(void);
void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutWireTeacup(double size);
void glutSolidTeacup(double size);
void glutWireTeaspoon(double size);
void glutSolidTeaspoon(double size);

/* Full screen: the headless window keeps its size */
void glutFullScreenToggle(void);
void glutLeaveFullScreen(void);

/* Menus (never shown) */
void glutSetMenuFont(int menuID, void* font);
void glutMenuDestroyFunc(void (*callback)(void));
void* glutGetMenuData(void);
void glutSetMenuData(void* data);

/* glint's GL, GLU and GLUT functions by name; NULL for a name glint does not implement */
typedef void (*GLUTproc)();
GLUTproc glutGetProcAddress(const char* procName);

/* Callbacks a headless window never calls (multiple pointers, application status) */
void glutPositionFunc(void (*callback)(int x, int y));
void glutMultiEntryFunc(void (*callback)(int id, int state));
void glutMultiButtonFunc(void (*callback)(int id, int x, int y, int button, int state));
void glutMultiMotionFunc(void (*callback)(int id, int x, int y));
void glutMultiPassiveFunc(void (*callback)(int id, int x, int y));
void glutAppStatusFunc(void (*callback)(int status));
int* glutGetModeValues(GLenum mode, int* size);

/* freeglut's deprecated joystick queries: there is no joystick (glutJoystickNotWorking is 1, every count 0) */
int glutJoystickGetNumAxes(int ident);
int glutJoystickGetNumButtons(int ident);
int glutJoystickNotWorking(int ident);
float glutJoystickGetDeadBand(int ident, int axis);
void glutJoystickSetDeadBand(int ident, int axis, float db);
float glutJoystickGetSaturation(int ident, int axis);
void glutJoystickSetSaturation(int ident, int axis, float st);
void glutJoystickSetMinRange(int ident, float* axes);
void glutJoystickSetMaxRange(int ident, float* axes);
void glutJoystickSetCenter(int ident, float* axes);
void glutJoystickGetMinRange(int ident, float* axes);
void glutJoystickGetMaxRange(int ident, float* axes);
void glutJoystickGetCenter(int ident, float* axes);

/* Context settings, recorded for glutGet(GLUT_INIT_*): glint's context is OpenGL 1.x whatever is asked */
void glutInitContextVersion(int majorVersion, int minorVersion);
void glutInitContextFlags(int flags);
void glutInitContextProfile(int profile);
void glutInitContextFunc(void (*callback)(void));
/* Where glint's GLUT reports errors and warnings (standard error by default) */
void glutInitErrorFunc(void (*callback)(const char* fmt, va_list ap));
void glutInitWarningFunc(void (*callback)(const char* fmt, va_list ap));
/* Vertex attributes of freeglut's shapes in an OpenGL ES / core context: unused in OpenGL 1.x */
void glutSetVertexAttribCoord3(GLint attrib);
void glutSetVertexAttribNormal(GLint attrib);
void glutSetVertexAttribTexCoord2(GLint attrib);

#ifdef __cplusplus
}
#endif

#endif /* GLINT_GL_FREEGLUT_EXT_H */
