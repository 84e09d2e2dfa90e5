/* The idle callback's place in the main loop: freeglut displays first, then
 * calls the idle callback, so the first frame shows the state before any
 * idle call. Each idle call moves a bar one step and posts a redisplay. */
#include <GL/glut.h>

static int steps = 0;

static void idle(void) {
  ++steps;
  glutPostRedisplay();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.8f, 0.2f);
  glRecti(10 + 20 * steps, 10, 25 + 20 * steps, 50);
  glColor3f(0.3f, 0.6f, 1.0f);
  glRecti(10, 55, 10 + 20 * steps + 15, 60);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(120, 70);
  glutCreateWindow("Idle order");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
