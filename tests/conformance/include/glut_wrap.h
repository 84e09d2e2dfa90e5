/* The one header of mesa-demos' util folder that the OpenGL Programming
 * Guide's programs include: it picks the platform's GLUT header. Here that is
 * the GLUT header first on the include path, glint's or freeglut's. */
#ifndef GLINT_CONFORMANCE_GLUT_WRAP_H
#define GLINT_CONFORMANCE_GLUT_WRAP_H
#include <GL/glut.h>
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#endif
