/* GLU NURBS surfaces of several knot spans: a bicubic 6 x 6 control net
 * with knots at thirds (three Bézier spans each way), lit, sampled by
 * GLU_PATH_LENGTH; on the left untrimmed, on the right trimmed to its
 * domain's boundary. Mesa's GLU (SGI's libnurbs) splits such a surface at
 * its knots into Bézier patches and samples each with steps of its own. */
#include <GL/glut.h>
#include <math.h>

static GLfloat points[6][6][3];
static GLUnurbs* nurb;

static void init_surface(void) {
  int u, v;
  for (u = 0; u < 6; u++) {
    for (v = 0; v < 6; v++) {
      points[u][v][0] = 0.6f * ((GLfloat)u - 2.5f);
      points[u][v][1] = 0.6f * ((GLfloat)v - 2.5f);
      points[u][v][2] = 0.8f * (GLfloat)(sin(1.3 * u) * cos(1.1 * v));
    }
  }
}

static void surface(int trimmed) {
  GLfloat knots[10] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f / 3, 2.0f / 3, 1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat edge[5][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}, {0.0f, 0.0f}};
  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 10, knots, 10, knots, 6 * 3, 3, &points[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  if (trimmed) {
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
  }
  gluEndSurface(nurb);
}

static void display(void) {
  int side;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (side = 0; side < 2; side++) {
    glPushMatrix();
    glTranslatef(side == 0 ? -1.05f : 1.05f, 0.0f, 0.0f);
    glRotatef(300.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.55f, 0.55f, 0.55f);
    surface(side);
    glPopMatrix();
  }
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
  GLfloat diffuse[] = {0.7f, 0.6f, 0.3f, 1.0f};
  GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(400, 240);
  glutCreateWindow("NURBS surfaces of several knot spans");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  init_surface();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
