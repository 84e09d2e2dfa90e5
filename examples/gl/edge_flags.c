/* glEdgeFlag, glEdgeFlagv and GL_EDGE_FLAG_ARRAY with glPolygonMode
 * GL_LINE and GL_POINT: an edge (in point mode, a vertex) whose first vertex
 * is flagged false is not drawn. Top row, in line mode: a polygon with two
 * edges off, quads and triangles sharing edges that are drawn once, a
 * triangle strip, a polygon the window's
 * edge clips; second row: the same polygon in point mode, then arrays
 * (glDrawArrays of quads, glDrawElements of triangles), a display list that
 * holds a polygon and quads, and a concave polygon through the GLU
 * tessellator with GLU_TESS_EDGE_FLAG, so only its outline is drawn; third
 * row: a quad strip and a triangle fan (Mesa applies edge flags to them
 * too), and the polygon cut by a user clip plane, as lines and as points
 * (Mesa draws the cut as an edge whatever the edge flags). */
#include <GL/glut.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static GLuint list;

static void pentagon(float x, float y) {
  glBegin(GL_POLYGON);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 10.3f, y + 2.2f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 40.6f, y + 4.1f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 48.2f, y + 30.7f);
  {
    const GLboolean off = GL_FALSE;
    glEdgeFlagv(&off);
  }
  glVertex2f(x + 25.4f, y + 47.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 3.7f, y + 28.9f);
  glEnd();
}

static void quads_and_triangles(float x, float y) {
  glBegin(GL_QUADS);
  glVertex2f(x + 2.3f, y + 2.4f);
  glVertex2f(x + 24.2f, y + 2.6f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 24.4f, y + 22.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 2.6f, y + 22.1f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 24.4f, y + 22.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 46.3f, y + 22.7f);
  glVertex2f(x + 46.6f, y + 45.2f);
  glVertex2f(x + 24.7f, y + 45.4f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glVertex2f(x + 28.3f, y + 2.4f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 46.2f, y + 2.7f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 37.6f, y + 18.3f);
  glEnd();
}

static void strip(float x, float y) {
  glBegin(GL_TRIANGLE_STRIP);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 3.3f, y + 3.4f);
  glVertex2f(x + 6.2f, y + 40.1f);
  glVertex2f(x + 25.6f, y + 5.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 28.1f, y + 42.6f);
  glVertex2f(x + 45.4f, y + 4.2f);
  glEnd();
}

static void quad_strip_and_fan(float x, float y) {
  glBegin(GL_QUAD_STRIP);
  glVertex2f(x + 2.3f, y + 2.4f);
  glVertex2f(x + 2.6f, y + 44.2f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 16.4f, y + 3.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 16.2f, y + 45.1f);
  glVertex2f(x + 30.3f, y + 2.7f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 30.6f, y + 44.6f);
  glEdgeFlag(GL_TRUE);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(x + 70.3f, y + 4.4f);
  glVertex2f(x + 96.2f, y + 8.6f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x + 92.4f, y + 30.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + 74.6f, y + 44.1f);
  glVertex2f(x + 52.6f, y + 30.1f);
  glEnd();
}

/* A polygon with edges off, cut by a user clip plane. */
static void clipped_by_plane(float x, float y) {
  static const GLdouble plane[4] = {-1.0, -0.4, 0.0, 44.0};
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  pentagon(0.0f, 0.0f);
  glDisable(GL_CLIP_PLANE0);
  glPopMatrix();
}

static void CALLBACK tess_vertex(void* data) { glVertex3dv((const GLdouble*)data); }
static void CALLBACK tess_begin(GLenum type) { glBegin(type); }
static void CALLBACK tess_edge_flag(GLboolean flag) { glEdgeFlag(flag); }

static void tessellated(float x, float y) {
  static GLdouble v[6][3] = {{2.3, 2.2, 0}, {46.4, 3.1, 0}, {45.6, 46.3, 0},
                             {24.2, 14.6, 0}, {3.1, 45.2, 0}, {12.7, 24.4, 0}};
  int i;
  GLUtesselator* tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, (void(CALLBACK*)(void))tess_begin);
  gluTessCallback(tess, GLU_TESS_VERTEX, (void(CALLBACK*)(void))tess_vertex);
  gluTessCallback(tess, GLU_TESS_END, (void(CALLBACK*)(void))glEnd);
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG, (void(CALLBACK*)(void))tess_edge_flag);
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (i = 0; i < 6; i++) gluTessVertex(tess, v[i], v[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  glPopMatrix();
  gluDeleteTess(tess);
  glEdgeFlag(GL_TRUE);
}

static void arrays(float x, float y) {
  static const GLfloat quad_positions[8][2] = {{2.3f, 2.4f},   {22.2f, 2.6f},  {22.4f, 20.3f}, {2.6f, 20.1f},
                                               {26.4f, 2.3f},  {46.3f, 2.7f},  {46.6f, 20.2f}, {26.7f, 20.4f}};
  static const GLboolean quad_flags[8] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE};
  static const GLfloat triangle_positions[4][2] = {{2.4f, 24.3f}, {46.2f, 24.6f}, {46.5f, 46.2f}, {2.7f, 46.4f}};
  static const GLboolean triangle_flags[4] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};
  static const GLubyte triangle_indices[6] = {0, 1, 2, 0, 2, 3};
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad_positions);
  glEdgeFlagPointer(0, quad_flags);
  glDrawArrays(GL_QUADS, 0, 8);
  glVertexPointer(2, GL_FLOAT, 0, triangle_positions);
  glEdgeFlagPointer(0, triangle_flags);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, triangle_indices);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1.0f, 0.9f, 0.3f);
  pentagon(4.0f, 54.0f);
  glColor3f(0.4f, 1.0f, 0.5f);
  quads_and_triangles(56.0f, 54.0f);
  glColor3f(0.5f, 0.7f, 1.0f);
  strip(108.0f, 54.0f);
  glColor3f(1.0f, 0.5f, 0.8f);
  pentagon(178.0f, 50.0f);

  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(3.0f);
  glColor3f(1.0f, 0.9f, 0.3f);
  pentagon(4.0f, 2.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(0.9f, 0.6f, 0.3f);
  arrays(56.0f, 2.0f);
  glColor3f(0.7f, 0.9f, 1.0f);
  glPushMatrix();
  glTranslatef(108.0f, 2.0f, 0.0f);
  glCallList(list);
  glPopMatrix();
  glColor3f(1.0f, 1.0f, 1.0f);
  tessellated(160.0f, 2.0f);
  glColor3f(0.8f, 0.5f, 1.0f);
  quad_strip_and_fan(4.0f, 106.0f);
  glColor3f(0.5f, 1.0f, 0.9f);
  clipped_by_plane(108.0f, 106.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  clipped_by_plane(160.0f, 106.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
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
  glutInitWindowSize(212, 156);
  glutCreateWindow("Edge flags");
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushMatrix();
  glScalef(0.5f, 0.5f, 1.0f);
  pentagon(0.0f, 0.0f);
  glPopMatrix();
  quads_and_triangles(0.0f, 0.0f);
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
