/* freeglut's teaset and Sierpinski sponge, lit: a solid teacup and teaspoon,
 * their wire versions beside them, and the sponge at levels 2 (solid) and
 * 1 (wire). */
#include <GL/freeglut.h>

static void display(void) {
  static const GLfloat light_position[] = {1.0f, 2.0f, 3.0f, 0.0f};
  double offset[3] = {0.0, 0.0, 0.0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);

  glPushMatrix();
  glTranslatef(-1.5f, 0.8f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTeacup(1.2);
  glTranslatef(1.1f, 0.0f, 0.0f);
  glutSolidTeaspoon(1.2);
  glPopMatrix();

  glDisable(GL_LIGHTING);
  glColor3f(0.9f, 0.9f, 0.5f);
  glPushMatrix();
  glTranslatef(0.7f, 0.8f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glutWireTeacup(1.0);
  glTranslatef(0.9f, 0.0f, 0.0f);
  glutWireTeaspoon(1.0);
  glPopMatrix();
  glEnable(GL_LIGHTING);

  glPushMatrix();
  glTranslatef(-0.9f, -0.8f, 0.0f);
  glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
  glutSolidSierpinskiSponge(2, offset, 0.7);
  glPopMatrix();

  glDisable(GL_LIGHTING);
  glColor3f(0.5f, 0.9f, 0.9f);
  glPushMatrix();
  glTranslatef(0.9f, -0.8f, 0.0f);
  glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
  glutWireSierpinskiSponge(1, offset, 0.7);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.4, 2.4, -1.6, 1.6, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 200);
  glutCreateWindow("teaset");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
