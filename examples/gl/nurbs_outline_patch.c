/* Untrimmed GLU NURBS surfaces drawn as GLU_OUTLINE_PATCH: on the left the
 * Red Book's hill (one Bézier patch), on the right a bicubic 6 x 6 net with
 * knots at thirds (three spans each way), lit under GL_AUTO_NORMAL. Mesa's
 * GLU (SGI's libnurbs) trims an untrimmed surface by a loop around its
 * domain, splits it at the knots, and outlines each Bézier patch's four
 * sides, each sampled at that patch's side steps. */
#include <math.h>

#include <GL/glut.h>

static GLfloat hill[4][4][3];
static GLfloat net[6][6][3];
static GLUnurbs* nurb;

static void init_surfaces(void) {
  int u, v;
  for (u = 0; u < 4; u++)
    for (v = 0; v < 4; v++) {
      hill[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      hill[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      hill[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
    }
  for (u = 0; u < 6; u++)
    for (v = 0; v < 6; v++) {
      net[u][v][0] = 1.2f * ((GLfloat)u - 2.5f);
      net[u][v][1] = 1.2f * ((GLfloat)v - 2.5f);
      net[u][v][2] = (GLfloat)(1.5 * sin(1.3 * u) * cos(1.1 * v));
    }
}

static void display(void) {
  GLfloat hill_knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat span_knots[10] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f / 3, 2.0f / 3, 1.0f, 1.0f, 1.0f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-1.1f, 0.0f, 0.0f);
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.3f, 0.3f, 0.3f);
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 8, hill_knots, 8, hill_knots, 4 * 3, 3, &hill[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluEndSurface(nurb);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.1f, 0.0f, 0.0f);
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.3f, 0.3f, 0.3f);
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 10, span_knots, 10, span_knots, 6 * 3, 3, &net[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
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
  GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 250);
  glutCreateWindow("untrimmed NURBS surfaces as GLU_OUTLINE_PATCH");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  init_surfaces();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
