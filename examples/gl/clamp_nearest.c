/* GL_CLAMP with GL_NEAREST: texture coordinates beyond [0, 1] take the edge
 * texel, never the border colour (which only linear filtering blends in);
 * beside it the same texture with GL_LINEAR and with GL_REPEAT. */
#include <GL/glut.h>

static GLubyte texels[4][4][4];

static void quad(float x, float y, float s0, float s1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, s0);
  glVertex2f(x, y);
  glTexCoord2f(s1, s0);
  glVertex2f(x + 90.0f, y);
  glTexCoord2f(s1, s1);
  glVertex2f(x + 90.0f, y + 90.0f);
  glTexCoord2f(s0, s1);
  glVertex2f(x, y + 90.0f);
  glEnd();
}

static void display(void) {
  GLfloat border[] = {1.0f, 0.0f, 1.0f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(5.0f, 5.0f, -0.5f, 1.5f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  quad(105.0f, 5.0f, -0.5f, 1.5f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(205.0f, 5.0f, -0.5f, 1.5f);
  glDisable(GL_TEXTURE_2D);
  glFlush();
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
  int i, j;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 100);
  glutCreateWindow("GL_CLAMP, nearest");
  for (i = 0; i < 4; ++i) {
    for (j = 0; j < 4; ++j) {
      texels[i][j][0] = (GLubyte)(60 * j + 40);
      texels[i][j][1] = (GLubyte)(60 * i + 40);
      texels[i][j][2] = (GLubyte)((i + j) % 2 ? 230 : 20);
      texels[i][j][3] = 255;
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
