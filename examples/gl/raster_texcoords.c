/* Each texture unit's raster texture coordinates (GL 1.3 multitexture):
 * glRasterPos takes every unit's current coordinates through that unit's
 * texture matrix, glWindowPos takes them as they are, and
 * GL_CURRENT_RASTER_TEXTURE_COORDS reads the active unit's. Written to
 * $GLINT_OUTPUT/raster_texcoords.txt; the frame is a plain clear. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static FILE* out;

static void write_units(const char* label) {
  int u;
  fprintf(out, "%s", label);
  for (u = 0; u < 4; ++u) {
    GLfloat t[4] = {-1, -1, -1, -1};
    glActiveTexture(GL_TEXTURE0 + u);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t);
    fprintf(out, " unit %d: %g %g %g %g", u, t[0], t[1], t[2], t[3]);
  }
  fprintf(out, "\n");
  glActiveTexture(GL_TEXTURE0);
}

static void display(void) {
  char path[1024];
  const char* dir = getenv("GLINT_OUTPUT");
  int u;
  snprintf(path, sizeof path, "%s/raster_texcoords.txt", dir != NULL ? dir : ".");
  out = fopen(path, "w");
  if (out == NULL) exit(1);
  glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  write_units("initial");
  for (u = 0; u < 4; ++u)
    glMultiTexCoord4f(GL_TEXTURE0 + u, 0.25f * (float)(u + 1), 0.5f - 0.1f * (float)u, (float)u, 1.0f + (float)u);
  glMatrixMode(GL_TEXTURE);
  glActiveTexture(GL_TEXTURE1);
  glTranslatef(0.5f, -0.25f, 2.0f);
  glActiveTexture(GL_TEXTURE2);
  glScalef(2.0f, 3.0f, 0.5f);
  glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
  glActiveTexture(GL_TEXTURE0);
  glMatrixMode(GL_MODELVIEW);
  glRasterPos2f(0.0f, 0.0f);
  write_units("rasterpos");
  glMultiTexCoord2f(GL_TEXTURE3, 9.0f, 8.0f);
  write_units("unchanged");
  glWindowPos2i(3, 4);
  write_units("windowpos");
  glPushAttrib(GL_CURRENT_BIT);
  glRasterPos2f(0.5f, 0.5f);
  glPopAttrib();
  write_units("popped");
  fclose(out);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(32, 32);
  glutCreateWindow("raster_texcoords");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
