/* A C GLUT program built with pkg-config against the installed glint-gl.pc:
   a rotating coloured triangle and a line of bitmap text. */
#include <GL/glut.h>

static float angle = 0.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glLoadIdentity();
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-0.6f, -0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(0.6f, -0.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(0.0f, 0.6f);
  glEnd();
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glRasterPos2f(-0.9f, -0.9f);
  glutBitmapCharacter(GLUT_BITMAP_8_BY_13, 'g');
  glutSwapBuffers();
}

static void idle(void) {
  angle += 15.0f;
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(40, 30);
  glutCreateWindow("spin");
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
