/* Fog (glFog, GL_FOG): the same receding row of lit cubes and a ground
 * strip in three viewports, under GL_LINEAR (start 2, end 12), GL_EXP
 * (density 0.25) and GL_EXP2 (density 0.18) fog of one grey, each fragment
 * fogged by its eye-space distance |z| as Mesa computes it. Along the top,
 * a band of quads fogged by glFogCoordEXT (GL_FOG_COORDINATE_SOURCE_EXT =
 * GL_FOG_COORDINATE_EXT) instead, its coordinate running 0 to 12 across. */
/* Mesa's gl.h declares the EXT entry points only with this (glext.h). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>

static const GLfloat fog_color[4] = {0.6f, 0.6f, 0.65f, 1.0f};
static int width = 360, height = 240;

static void scene(void) {
  int i;
  glEnable(GL_LIGHTING);
  for (i = 0; i < 6; ++i) {
    const GLfloat color[4] = {0.9f, 0.3f + 0.1f * (float)i, 0.2f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    glPushMatrix();
    glTranslatef(-1.2f + 0.9f * (float)i, 0.0f, -3.0f - 2.0f * (float)i);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glutSolidCube(1.0);
    glPopMatrix();
  }
  glDisable(GL_LIGHTING);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.7f, 0.3f);
  glVertex3f(-4.0f, -1.0f, -1.0f);
  glVertex3f(4.0f, -1.0f, -1.0f);
  glVertex3f(4.0f, -1.0f, -20.0f);
  glVertex3f(-4.0f, -1.0f, -20.0f);
  glEnd();
}

static void display(void) {
  const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
  int k, i;
  glClearColor(fog_color[0], fog_color[1], fog_color[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 12.0f);
  glHint(GL_FOG_HINT, GL_NICEST);
  for (k = 0; k < 3; ++k) {
    glViewport(k * width / 3, 0, width / 3, height * 3 / 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)(width / 3) / (double)(height * 3 / 4), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glFogi(GL_FOG_MODE, (GLint)modes[k]);
    glFogf(GL_FOG_DENSITY, k == 1 ? 0.25f : 0.18f);
    scene();
  }

  /* The fog-coordinate band: an orthographic strip whose depth says nothing. */
  glViewport(0, height * 3 / 4, width, height / 4);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 12.0, 0.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 12; ++i) {
    glColor3f(i % 2 ? 0.1f : 0.9f, 0.2f, i % 2 ? 0.9f : 0.1f);
    glFogCoordfEXT((GLfloat)i);
    glVertex2f((GLfloat)i, 0.1f);
    glVertex2f((GLfloat)i, 0.9f);
  }
  glEnd();
  glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FRAGMENT_DEPTH_EXT);
  glDisable(GL_FOG);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  width = w;
  height = h;
}

int main(int argc, char** argv) {
  const GLfloat light[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  glutCreateWindow("Fog");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
