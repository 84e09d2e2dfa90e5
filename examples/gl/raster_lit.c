/* The current raster position's state under perspective: glRasterPos3f
 * with lighting on colours each glBitmap as a vertex there would be lit
 * (two lights, a shiny material, the normal and GL_COLOR_MATERIAL), with
 * lighting off as the current colour; a raster position outside the view
 * volume is invalid, so the bitmap and its move are skipped; glWindowPos2i
 * and glWindowPos3f place images in window coordinates whatever the
 * matrices, with the current colour unlit; glDrawPixels of
 * GL_DEPTH_COMPONENT writes depths at the raster position that hide a
 * later quad; images textured at the raster texture coordinates; and
 * display lists record glRasterPos, glBitmap (with a copy
 * of its bits) and glDrawPixels. */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (OpenGL 1.4) */
#include <GL/glut.h>

static GLubyte block[16 * 2];
static GLubyte image[8][8][3];
static GLfloat depths[20][20];
static GLubyte list_block[16 * 2];
static GLubyte list_image[8][8][3];
static GLuint list;

static void mark(void) { glBitmap(16, 16, 8, 8, 20, 0, block); }

static void display(void) {
  static const GLfloat light0[] = {1, 1, 1, 0}, light1[] = {-2, 0, 1, 1};
  static const GLfloat red[] = {1, 0.2f, 0.2f, 1}, white[] = {1, 1, 1, 1}, blue[] = {0.2f, 0.3f, 1, 1};
  int i;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 1.5, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);

  glLightfv(GL_LIGHT0, GL_POSITION, light0);
  glLightfv(GL_LIGHT1, GL_POSITION, light1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glEnable(GL_LIGHTING);
  for (i = 0; i < 6; i++) {
    glNormal3f(-1 + i * 0.4f, 0.5f, 1);
    glRasterPos3f(-3 + i * 1.2f, 1.5f, 0);
    mark();
  }
  glColorMaterial(GL_FRONT, GL_DIFFUSE); /* before the enable, which takes the current colour in */
  glEnable(GL_COLOR_MATERIAL);
  for (i = 0; i < 6; i++) {
    glColor3f(i / 5.0f, 1 - i / 5.0f, 0.5f);
    glNormal3f(0, 0, 1);
    glRasterPos3f(-3 + i * 1.2f, 0.5f, -i * 0.8f);
    mark();
  }
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  glColor3f(0.9f, 0.9f, 0.3f);
  glRasterPos3f(-3, -0.5f, 0);
  mark();
  mark(); /* moved by the first one's xmove */
  glRasterPos3f(30, -0.5f, 0); /* outside: invalid */
  mark();
  glColor3f(0.3f, 0.9f, 0.9f);
  mark();
  glCallList(list);

  glWindowPos2i(10, 10);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
  glColor3f(1.0f, 0.5f, 0.0f);
  glWindowPos3f(40.5f, 10.5f, 0.3f);
  mark();

  /* Depths written at window (200, 20) with colour (0.6, 0.6, 0.6), then a quad at depth 0.5 behind part of them. */
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.6f, 0.6f, 0.6f);
  glWindowPos2i(200, 20);
  glDrawPixels(20, 20, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 300, 0, 200, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(0.9f, 0.2f, 0.6f);
  glRectf(190, 25, 240, 35);
  glDisable(GL_DEPTH_TEST);

  /* Texturing on: every fragment of an image takes one texel. GL says at
   * the raster texture coordinates; Mesa takes the current ones, without
   * the texture matrix, and glint follows it: the second image too shows
   * the green texel. Bitmaps are left out: Mesa samples the texture across
   * them at their own coordinates. */
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glTexCoord2f(0.75f, 0.25f); /* the lower-right texel: green */
  glWindowPos2i(100, 10);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(-0.5f, 0.5f, 0); /* the upper-left texel, as GL says it */
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1, 1, 1);
  glRasterPos2i(120, 10);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, image);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glFlush();
}

int main(int argc, char** argv) {
  int i, j;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 200);
  glutCreateWindow("raster_lit");
  for (i = 0; i < 32; i++) block[i] = (GLubyte)(i % 4 == 0 ? 0x81 : 0xFF);
  for (j = 0; j < 8; j++)
    for (i = 0; i < 8; i++) {
      image[j][i][0] = (GLubyte)(i * 32);
      image[j][i][1] = (GLubyte)(j * 32);
      image[j][i][2] = 128;
    }
  for (j = 0; j < 20; j++)
    for (i = 0; i < 20; i++) depths[j][i] = i < 10 ? 0.2f : 0.8f;
  for (i = 0; i < 32; i++) list_block[i] = (GLubyte)(0xF0 >> (i % 4));
  for (j = 0; j < 8; j++)
    for (i = 0; i < 8; i++) list_image[j][i][0] = list_image[j][i][1] = list_image[j][i][2] = (GLubyte)(255 - i * 20);
  {
    static const GLubyte texels[2][2][3] = {{{255, 60, 60}, {60, 255, 60}}, {{60, 60, 255}, {255, 255, 255}}};
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glColor3f(0.2f, 0.8f, 0.2f);
  glRasterPos3f(0, -1.5f, 1);
  glBitmap(16, 16, 8, 8, 20, 0, list_block);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, list_image);
  glEndList();
  /* The list keeps its own copies: changing the arrays now changes nothing it draws. */
  for (i = 0; i < 32; i++) list_block[i] = 0;
  for (j = 0; j < 8; j++)
    for (i = 0; i < 8; i++) list_image[j][i][0] = list_image[j][i][1] = list_image[j][i][2] = 0;
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
