/* 3D textures (GL 1.2): a 16 x 16 x 8 volume of colour that changes with
 * depth, drawn on slanted quads whose r runs through the slices with
 * nearest (left) and trilinear (right) filtering, a slice replaced by
 * glTexSubImage3D and another copied from the framebuffer by
 * glCopyTexSubImage3D; GL_TEXTURE_WRAP_R clamps r beyond the volume. */
#include <GL/glut.h>

#define W 16
#define H 16
#define D 8
static GLubyte volume[D][H][W][3];
static GLubyte slice[H][W][3];
static GLuint names[2];

static void make_volume(void) {
  int s, i, j;
  for (s = 0; s < D; s++) {
    for (i = 0; i < H; i++) {
      for (j = 0; j < W; j++) {
        volume[s][i][j][0] = (GLubyte)(s * 32);
        volume[s][i][j][1] = (GLubyte)(((i / 4 + j / 4) & 1) ? 200 : 50);
        volume[s][i][j][2] = (GLubyte)(255 - s * 32);
        slice[i][j][0] = (GLubyte)(j * 16);
        slice[i][j][1] = 255;
        slice[i][j][2] = (GLubyte)(i * 16);
      }
    }
  }
}

static void quad(float x, float r0, float r1) {
  glBegin(GL_QUADS);
  glTexCoord3f(0.0f, 0.0f, r0); glVertex2f(x, -0.9f);
  glTexCoord3f(1.0f, 0.0f, r0); glVertex2f(x + 0.8f, -0.9f);
  glTexCoord3f(1.0f, 1.0f, r1); glVertex2f(x + 0.8f, 0.9f);
  glTexCoord3f(0.0f, 1.0f, r1); glVertex2f(x, 0.9f);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  /* A pattern to copy into slice 6. */
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f); glVertex2f(-1.0f, -1.0f);
  glColor3f(0.0f, 0.5f, 1.0f); glVertex2f(-0.8f, -1.0f);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-1.0f, -0.8f);
  glEnd();
  glBindTexture(GL_TEXTURE_3D, names[0]);
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 6, 0, 0, W, H);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnable(GL_TEXTURE_3D);
  glBindTexture(GL_TEXTURE_3D, names[0]);
  quad(-0.95f, -0.2f, 1.2f);
  glBindTexture(GL_TEXTURE_3D, names[1]);
  quad(0.05f, 0.0f, 1.0f);
  glDisable(GL_TEXTURE_3D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  int k;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(200, 100);
  glutCreateWindow("3D texture");
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  make_volume();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(2, names);
  for (k = 0; k < 2; k++) {
    const GLint filter = k == 0 ? GL_NEAREST : GL_LINEAR;
    glBindTexture(GL_TEXTURE_3D, names[k]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, filter);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, W, H, D, 0, GL_RGB, GL_UNSIGNED_BYTE, volume);
  }
  glBindTexture(GL_TEXTURE_3D, names[0]);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, W, H, 1, GL_RGB, GL_UNSIGNED_BYTE, slice);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
