/* A trimmed GLU NURBS surface with a square and a triangular hole: the Red
 * Book's hill, lit, sampled by GLU_PATH_LENGTH, cut down to a rectangle.
 * Mesa's GLU (SGI's libnurbs) triangulates the pieces around a hole that
 * is not a rectangle as monotone polygons; glint keeps one grid and cuts
 * the cells the holes cross, which stays under the comparison's limits. */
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

static void hole(GLfloat* points, int count) {
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, count, points, 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
}

static void display(void) {
  GLfloat knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat outer[5][2] = {{0.05f, 0.1f}, {0.95f, 0.1f}, {0.95f, 0.9f}, {0.05f, 0.9f}, {0.05f, 0.1f}};
  GLfloat square[5][2] = {{0.2f, 0.25f}, {0.2f, 0.45f}, {0.4f, 0.45f}, {0.4f, 0.25f}, {0.2f, 0.25f}};
  GLfloat triangle[4][2] = {{0.55f, 0.5f}, {0.7f, 0.8f}, {0.85f, 0.55f}, {0.55f, 0.5f}};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.5f, 0.5f, 0.5f);
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &points[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, 5, &outer[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  hole(&square[0][0], 5);
  hole(&triangle[0][0], 4);
  gluEndSurface(nurb);
  glPopMatrix();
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
  GLfloat diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f};
  GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 300);
  glutCreateWindow("trimmed NURBS surface with a square and a triangular hole");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  init_surface();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
