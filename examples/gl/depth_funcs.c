/* glDepthFunc's eight comparisons: a quad at depth 0.5 in each column,
 * drawn over a backdrop whose depth runs from near at the bottom to far at
 * the top, with GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER,
 * GL_NOTEQUAL, GL_GEQUAL and GL_ALWAYS in turn; GL_EQUAL meets a backdrop
 * strip drawn at exactly the quad's depth. */
#include <GL/glut.h>

static void display(void) {
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_ALWAYS);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 0.4f);
  glVertex3f(0.0f, 0.0f, 0.9f);
  glVertex3f(8.0f, 0.0f, 0.9f);
  glColor3f(0.5f, 0.5f, 0.7f);
  glVertex3f(8.0f, 4.0f, -0.9f);
  glVertex3f(0.0f, 4.0f, -0.9f);
  glColor3f(0.6f, 0.3f, 0.3f);
  glVertex3f(0.0f, 3.4f, 0.0f);
  glVertex3f(8.0f, 3.4f, 0.0f);
  glVertex3f(8.0f, 3.8f, 0.0f);
  glVertex3f(0.0f, 3.8f, 0.0f);
  glEnd();
  for (i = 0; i < 8; ++i) {
    glDepthFunc((GLenum)(GL_NEVER + i));
    glColor3f(0.9f, 0.7f - 0.08f * (float)i, 0.1f + 0.1f * (float)i);
    glRectf((float)i + 0.15f, 0.3f, (float)i + 0.85f, 3.9f);
  }
  glDepthFunc(GL_LESS);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 8.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(320, 160);
  glutCreateWindow("Depth functions");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
