/* Feedback mode: the same scene drawn with glRenderMode(GL_FEEDBACK) in each
 * feedback type (GL_2D .. GL_4D_COLOR_TEXTURE), then lit (with a highlight,
 * under both light model colour controls: feedback reports the primary
 * colour), in GL_LINE polygon mode, with back faces culled, and into a buffer
 * too small for it. Every buffer is written to $GLINT_OUTPUT/feedback.txt (one
 * value a line, each pass headed by its type and the count glRenderMode
 * returned), and the scene is drawn once for the frame. The scene has every
 * primitive type, vertices outside the view volume (points dropped, lines and
 * triangles clipped), glPassThrough markers and a bitmap. */
#include <GL/glut.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const GLubyte bits[8] = {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff};

static void scene(void) {
  glPassThrough(1.0f);
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-0.5f, -0.5f, -2.0f);
  glVertex3f(5.0f, 5.0f, -2.0f); /* outside: dropped */
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(0.25f, 0.5f, -3.0f);
  glEnd();

  glPassThrough(2.0f);
  glBegin(GL_LINES);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-0.75f, 0.75f, -2.0f);
  glVertex3f(0.75f, 0.5f, -2.5f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex3f(0.0f, 0.0f, -2.0f);
  glVertex3f(3.0f, 0.25f, -2.0f); /* clipped at the right plane */
  glEnd();
  glBegin(GL_LINE_STRIP);
  glVertex3f(-0.5f, -0.75f, -2.0f);
  glVertex3f(0.0f, -0.5f, -2.0f);
  glVertex3f(0.5f, -0.75f, -2.0f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  glVertex3f(-0.25f, 0.25f, -2.0f);
  glVertex3f(0.25f, 0.25f, -2.0f);
  glVertex3f(0.0f, 0.5f, -2.0f);
  glEnd();

  glPassThrough(3.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-0.5f, -0.5f, -2.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(0.5f, -0.5f, -2.0f);
  glTexCoord2f(0.5f, 1.0f);
  glVertex3f(0.0f, 0.5f, -2.0f);
  /* clipped by the left plane */
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex3f(-3.0f, 0.0f, -2.0f);
  glVertex3f(0.0f, -0.25f, -2.0f);
  glVertex3f(0.0f, 0.25f, -2.0f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(0.5f, 0.5f, 0.5f);
  glVertex3f(-0.25f, -0.25f, -3.0f);
  glVertex3f(0.25f, -0.25f, -3.0f);
  glVertex3f(0.25f, 0.25f, -3.0f);
  glVertex3f(-0.25f, 0.25f, -3.0f);
  glEnd();
  glBegin(GL_POLYGON);
  glVertex3f(0.0f, -0.5f, -2.5f);
  glVertex3f(0.5f, -0.25f, -2.5f);
  glVertex3f(0.4f, 0.25f, -2.5f);
  glVertex3f(-0.4f, 0.25f, -2.5f);
  glVertex3f(-0.5f, -0.25f, -2.5f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(-0.5f, 0.5f, -2.0f);
  glVertex3f(-0.5f, 0.75f, -2.0f);
  glVertex3f(0.0f, 0.5f, -2.0f);
  glVertex3f(0.0f, 0.75f, -2.0f);
  glVertex3f(0.5f, 0.5f, -2.0f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glVertex3f(0.0f, 0.0f, -2.0f);
  glVertex3f(0.5f, 0.0f, -2.0f);
  glVertex3f(0.35f, 0.35f, -2.0f);
  glVertex3f(0.0f, 0.5f, -2.0f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  glVertex3f(-0.5f, -0.5f, -2.5f);
  glVertex3f(-0.5f, -0.25f, -2.5f);
  glVertex3f(0.0f, -0.5f, -2.5f);
  glVertex3f(0.0f, -0.25f, -2.5f);
  glVertex3f(0.5f, -0.5f, -2.5f);
  glVertex3f(0.5f, -0.25f, -2.5f);
  glEnd();
  /* seen from behind (clockwise) */
  glBegin(GL_TRIANGLES);
  glVertex3f(0.5f, 0.5f, -2.0f);
  glVertex3f(0.75f, 0.75f, -2.0f);
  glVertex3f(0.75f, 0.5f, -2.0f);
  glEnd();

  glPassThrough(4.0f);
  if (!glIsEnabled(GL_LIGHTING)) { /* glint's raster colour is unlit */
    glColor3f(1.0f, 0.5f, 0.25f);
    glRasterPos3f(0.1f, -0.1f, -2.0f);
    glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, bits);
  }
  glPassThrough(5.0f);
}

static GLfloat buffer[4096];
static FILE* out;

static void pass(const char* name, GLsizei size, GLenum type) {
  int i, count;
  memset(buffer, 0, sizeof buffer);
  glFeedbackBuffer(size, type, buffer);
  glRenderMode(GL_FEEDBACK);
  scene();
  count = glRenderMode(GL_RENDER);
  fprintf(out, "%s %d\n", name, count);
  for (i = 0; i < count; ++i) fprintf(out, "%.3f\n", buffer[i]);
}

static void display(void) {
  static const GLfloat light_position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const GLfloat diffuse[] = {0.8f, 0.6f, 0.2f, 1.0f};
  static const GLfloat specular[] = {0.6f, 0.6f, 0.9f, 1.0f};
  char path[4096];
  const char* dir = getenv("GLINT_OUTPUT");
  snprintf(path, sizeof path, "%s/feedback.txt", dir != NULL ? dir : ".");
  out = fopen(path, "w");
  if (out == NULL) exit(1);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(2.0f, 0.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  pass("2d", 4096, GL_2D);
  pass("3d", 4096, GL_3D);
  pass("3d_color", 4096, GL_3D_COLOR);
  pass("3d_color_texture", 4096, GL_3D_COLOR_TEXTURE);
  pass("4d_color_texture", 4096, GL_4D_COLOR_TEXTURE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glNormal3f(0.0f, 0.0f, 1.0f);
  pass("lit", 4096, GL_3D_COLOR);
  /* With a highlight: GL_SEPARATE_SPECULAR_COLOR reports the primary colour alone. */
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 4.0f);
  pass("lit_specular", 4096, GL_3D_COLOR);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  pass("lit_separate", 4096, GL_3D_COLOR);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glDisable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  pass("line_mode", 4096, GL_3D);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  pass("point_mode", 4096, GL_2D);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_CULL_FACE);
  pass("culled", 4096, GL_2D);
  glDisable(GL_CULL_FACE);
  pass("overflow", 10, GL_2D);
  fclose(out);

  glClear(GL_COLOR_BUFFER_BIT);
  scene();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -0.5f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(200, 160);
  glutCreateWindow("feedback");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
