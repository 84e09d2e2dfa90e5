/* A trimmed GLU NURBS surface drawn as GLU_OUTLINE_POLYGON: the Red Book's
 * hill, sampled by GLU_PATH_LENGTH, with a square hole. Mesa's GLU (SGI's
 * libnurbs) draws the triangles and quads of its GLU_FILL tessellation with
 * both faces' polygon mode set to GL_LINE, then puts the program's modes
 * back: the quad drawn after the surface is filled again. */
#include <GL/glut.h>

static GLfloat points[4][4][3];
static GLUnurbs* nurb;

static void init_surface(void) {
  int u, v;
  for (u = 0; u < 4; u++) {
    for (v = 0; v < 4; v++) {
      points[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      points[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      points[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
    }
  }
}

static void trim(GLfloat* points, int count) {
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, count, points, 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
}

static void display(void) {
  GLfloat knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat outer[5][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}, {0.0f, 0.0f}};
  GLfloat hole[5][2] = {{0.3f, 0.3f}, {0.3f, 0.6f}, {0.6f, 0.6f}, {0.6f, 0.3f}, {0.3f, 0.3f}};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.5f, 0.5f, 0.5f);
  glColor3f(1.0f, 1.0f, 1.0f);
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &points[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  trim(&outer[0][0], 5);
  trim(&hole[0][0], 5);
  gluEndSurface(nurb);
  glPopMatrix();
  glColor3f(0.8f, 0.2f, 0.2f);
  glRectf(-2.0f, -2.0f, -1.5f, -1.5f);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 3.0, 8.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("trimmed NURBS surface as GLU_OUTLINE_POLYGON");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  init_surface();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
