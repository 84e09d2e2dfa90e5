/* The accumulation buffer (GLUT_ACCUM, glAccum, glClearAccum): a scene
 * antialiased as the Programming Guide's accpersp.c does it, drawn eight
 * times with the projection jittered by a fraction of a pixel and summed
 * with GL_ACCUM 1/8 (the first pass GL_LOAD); the sum dimmed (GL_MULT 0.8)
 * and fading under a square moving in steps (a motion blur: each step
 * GL_MULT 0.6 of the old sum plus GL_ACCUM 0.4 of the new frame);
 * brightened with GL_ADD and returned, and the right half returned again
 * at 1.2 through a colour mask that keeps the green. Mesa accumulates the
 * linear values of its sRGB window, and so does glint. */
#include <GL/glut.h>

static const GLfloat jitter[8][2] = {{-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
                                     {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
                                     {0.102254f, 0.299133f}, {0.164216f, -0.054399f}};

static void scene(void) {
  const GLfloat red[4] = {0.9f, 0.2f, 0.2f, 1.0f}, blue[4] = {0.2f, 0.3f, 0.9f, 1.0f};
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glutSolidCube(0.9);
  glPopMatrix();
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  glTranslatef(0.6f, 0.0f, -0.5f);
  glutSolidTorus(0.15, 0.45, 12, 24);
  glPopMatrix();
  glDisable(GL_LIGHTING);
}

static void antialiased(void) {
  const int w = 200, h = 200;
  int j;
  glViewport(0, 0, w, h);
  for (j = 0; j < 8; ++j) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* A shift of jitter pixels in window space is 2 jitter / size in clip space. */
    glTranslatef(2.0f * jitter[j][0] / (float)w, 2.0f * jitter[j][1] / (float)h, 0.0f);
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    scene();
    glAccum(j == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8.0f);
  }
}

static void blurred(void) {
  int step;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 1.0, 0.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (step = 0; step < 6; ++step) {
    const float x = 0.05f + 0.12f * (float)step;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.9f, 0.8f, 0.3f);
    glRectf(x, 0.05f + 0.04f * (float)step, x + 0.2f, 0.25f + 0.04f * (float)step);
    glAccum(GL_MULT, 0.6f);
    glAccum(GL_ACCUM, 0.4f);
  }
  glAccum(GL_ADD, 0.05f);
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  antialiased();
  glAccum(GL_RETURN, 1.0f);
  glAccum(GL_MULT, 0.8f);
  blurred();
  glAccum(GL_RETURN, 1.0f);
  /* The right half again at 1.2, through a colour mask that keeps the green. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(100, 0, 100, 200);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.2f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  const GLfloat light[4] = {0.3f, 0.6f, 1.0f, 0.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM);
  glutInitWindowSize(200, 200);
  glutCreateWindow("Accumulation");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
