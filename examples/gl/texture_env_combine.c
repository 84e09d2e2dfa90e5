/* Texture environments by base format and GL 1.3's GL_ADD and GL_COMBINE:
 * a grid of smooth-shaded quads, each textured with a different internal
 * format or environment: an alpha texture modulated (the colour stays the
 * fragment's), an intensity texture blended with the constant colour,
 * GL_ADD, and GL_COMBINE's INTERPOLATE (by the constant's alpha),
 * ADD_SIGNED with RGB_SCALE 2, SUBTRACT with one-minus operands, DOT3_RGB
 * and MODULATE with ALPHA_SCALE 4 over a blended background. */
#include <GL/glut.h>

#define SIZE 16
static GLubyte rgba[SIZE][SIZE][4];
static GLubyte gray[SIZE][SIZE];
static GLuint names[3];
static const GLfloat constant[] = {0.9f, 0.5f, 0.1f, 0.3f};

static void make_textures(void) {
  int i, j;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      rgba[i][j][0] = (GLubyte)(j * 16);
      rgba[i][j][1] = (GLubyte)(i * 16);
      rgba[i][j][2] = (GLubyte)(((i / 4 + j / 4) & 1) ? 220 : 40);
      rgba[i][j][3] = (GLubyte)(255 - i * 12);
      gray[i][j] = (GLubyte)(((i / 2 + j / 2) & 1) ? 230 : 30);
    }
  }
  glGenTextures(3, names);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, SIZE, SIZE, 0, GL_ALPHA, GL_UNSIGNED_BYTE, gray);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, SIZE, SIZE, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, gray);
}

static void quad(int column, int row) {
  const float x = -1.0f + 0.5f * (float)column, y = 1.0f - 1.0f * (float)row;
  glBegin(GL_QUADS);
  glColor4f(1.0f, 0.2f, 0.2f, 1.0f);
  glTexCoord2f(0.0f, 0.0f); glVertex2f(x + 0.0313f, y - 0.9437f);
  glColor4f(0.2f, 1.0f, 0.2f, 0.6f);
  glTexCoord2f(1.0f, 0.0f); glVertex2f(x + 0.4691f, y - 0.9437f);
  glColor4f(0.2f, 0.2f, 1.0f, 0.2f);
  glTexCoord2f(1.0f, 1.0f); glVertex2f(x + 0.4691f, y - 0.0571f);
  glColor4f(1.0f, 1.0f, 1.0f, 0.8f);
  glTexCoord2f(0.0f, 1.0f); glVertex2f(x + 0.0313f, y - 0.0571f);
  glEnd();
}

static void combine(GLenum rgb, GLenum alpha) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_TEXTURE_2D);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);

  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  quad(0, 0);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  quad(1, 0);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  quad(2, 0);

  combine(GL_INTERPOLATE, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  quad(3, 0);

  combine(GL_ADD_SIGNED, GL_MODULATE);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  quad(0, 1);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);

  combine(GL_SUBTRACT, GL_ADD);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_CONSTANT);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  quad(1, 1);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);

  combine(GL_DOT3_RGB, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  quad(2, 1);

  combine(GL_MODULATE, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
  quad(3, 1);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);

  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 160);
  glutCreateWindow("Texture environments");
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  make_textures();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
