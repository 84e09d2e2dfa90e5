// glint's GLU tessellator on its own: every error path, the properties, the
// callback rules (the *_DATA forms win, an edge-flag callback forces lone
// triangles), refused NaN input, and a 100,000-vertex polygon under a time
// limit whose triangles cover exactly its area. The output's agreement with
// Mesa's libGLU is tess_compare_test.cpp's.
#include <GL/glu.h>

#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

struct Recorder {
  std::vector<GLenum> begins;
  std::vector<std::size_t> starts;  // where each primitive's vertices begin
  std::vector<GLenum> errors;
  std::vector<const double*> vertices;
  std::vector<GLboolean> flags;
  std::vector<void*> polygon_data;
  int ends = 0;
  int combines = 0;
  bool combine_returns_null = false;
  std::deque<std::array<double, 3>> combined;
};
Recorder* recorder = nullptr;

void GLAPIENTRY on_begin(GLenum type) {
  recorder->begins.push_back(type);
  recorder->starts.push_back(recorder->vertices.size());
}
void GLAPIENTRY on_vertex(void* data) { recorder->vertices.push_back(static_cast<const double*>(data)); }
void GLAPIENTRY on_end() { ++recorder->ends; }
void GLAPIENTRY on_error(GLenum code) { recorder->errors.push_back(code); }
void GLAPIENTRY on_edge_flag(GLboolean flag) { recorder->flags.push_back(flag); }
void GLAPIENTRY on_combine(GLdouble coords[3], void* /*data*/[4], GLfloat /*weights*/[4], void** out) {
  ++recorder->combines;
  if (recorder->combine_returns_null) return;
  recorder->combined.push_back({coords[0], coords[1], coords[2]});
  *out = recorder->combined.back().data();
}
void GLAPIENTRY on_begin_data(GLenum type, void* polygon) {
  on_begin(type);
  recorder->polygon_data.push_back(polygon);
}
void GLAPIENTRY on_error_data(GLenum code, void* polygon) {
  recorder->errors.push_back(code);
  recorder->polygon_data.push_back(polygon);
}

class Tess : public testing::Test {
 protected:
  void SetUp() override {
    recorder = &record;
    tess = gluNewTess();
    ASSERT_NE(tess, nullptr);
    gluTessCallback(tess, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
    gluTessCallback(tess, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(on_vertex));
    gluTessCallback(tess, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(on_end));
    gluTessCallback(tess, GLU_TESS_ERROR, reinterpret_cast<_GLUfuncptr>(on_error));
  }
  void TearDown() override {
    gluDeleteTess(tess);
    recorder = nullptr;
  }

  // One contour of (x, y) points; the points must outlive the call.
  void contour(std::vector<std::array<double, 3>>& points) {
    gluTessBeginContour(tess);
    for (auto& p : points) gluTessVertex(tess, p.data(), p.data());
    gluTessEndContour(tess);
  }
  void polygon(std::vector<std::array<double, 3>>& points, void* data = nullptr) {
    gluTessBeginPolygon(tess, data);
    contour(points);
    gluTessEndPolygon(tess);
  }

  Recorder record;
  GLUtesselator* tess = nullptr;
};

std::vector<std::array<double, 3>> bowtie() { return {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}}; }

TEST_F(Tess, DefaultProperties) {
  double value = -1;
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  EXPECT_EQ(value, GLU_TESS_WINDING_ODD);
  gluGetTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, &value);
  EXPECT_EQ(value, 0.0);
  gluGetTessProperty(tess, GLU_TESS_TOLERANCE, &value);
  EXPECT_EQ(value, 0.0);
  EXPECT_TRUE(record.errors.empty());
}

TEST_F(Tess, PropertyErrorsLeaveTheValueUnchanged) {
  double value = -1;
  gluTessProperty(tess, GLU_TESS_TOLERANCE, 1.5);
  gluTessProperty(tess, GLU_TESS_TOLERANCE, -0.1);
  gluTessProperty(tess, GLU_TESS_TOLERANCE, std::nan(""));
  gluGetTessProperty(tess, GLU_TESS_TOLERANCE, &value);
  EXPECT_EQ(value, 0.0);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE + 0.5);
  // libtess lets an integer that is no rule fall through to boundary-only;
  // glint reports GLU_INVALID_VALUE and changes nothing.
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, 5);
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  EXPECT_EQ(value, GLU_TESS_WINDING_ODD);
  gluGetTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, &value);
  EXPECT_EQ(value, 0.0);
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_VALUE,
                                                GLU_INVALID_VALUE, GLU_INVALID_VALUE}));
  record.errors.clear();
  gluTessProperty(tess, GLU_TESS_TOLERANCE, 1.0);
  gluGetTessProperty(tess, GLU_TESS_TOLERANCE, &value);
  EXPECT_EQ(value, 1.0);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  EXPECT_EQ(value, GLU_TESS_WINDING_ABS_GEQ_TWO);
  EXPECT_TRUE(record.errors.empty());
}

TEST_F(Tess, UnknownEnumsAreInvalidEnum) {
  double value = -1;
  gluTessProperty(tess, GLU_TESS_BEGIN, 1);
  gluGetTessProperty(tess, GLU_TESS_BEGIN, &value);
  gluTessCallback(tess, GLU_TESS_WINDING_RULE, nullptr);
  EXPECT_EQ(value, 0.0);
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_INVALID_ENUM, GLU_INVALID_ENUM, GLU_INVALID_ENUM}));
}

TEST_F(Tess, CallsOutOfOrderReportWhatIsMissing) {
  std::array<double, 3> p{0, 0, 0};
  gluTessVertex(tess, p.data(), p.data());  // begins the polygon and the contour itself
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR}));
  record.errors.clear();
  gluTessEndPolygon(tess);  // ends the contour itself
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_MISSING_END_CONTOUR});
  record.errors.clear();
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginPolygon(tess, nullptr);  // the first polygon is dropped
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_MISSING_END_POLYGON});
  record.errors.clear();
  gluTessEndContour(tess);
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_MISSING_BEGIN_CONTOUR});
  gluTessEndPolygon(tess);
  EXPECT_TRUE(record.begins.empty());
}

TEST_F(Tess, ErrorDataCallbackGetsThePolygonData) {
  gluTessCallback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<_GLUfuncptr>(on_error_data));
  int token = 0;
  auto points = bowtie();
  polygon(points, &token);
  ASSERT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_NEED_COMBINE_CALLBACK});
  EXPECT_EQ(record.polygon_data, std::vector<void*>{&token});
}

TEST_F(Tess, IntersectionWithoutCombineIsOneErrorAndNoOutput) {
  auto points = bowtie();
  polygon(points);
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_NEED_COMBINE_CALLBACK});
  EXPECT_TRUE(record.begins.empty());
  // A combine callback that gives no data is the same error.
  record.errors.clear();
  record.combine_returns_null = true;
  gluTessCallback(tess, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(on_combine));
  polygon(points);
  EXPECT_EQ(record.combines, 1);
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_TESS_NEED_COMBINE_CALLBACK});
  EXPECT_TRUE(record.begins.empty());
  // The tessellator is usable again afterwards.
  record.errors.clear();
  record.combine_returns_null = false;
  polygon(points);
  EXPECT_TRUE(record.errors.empty());
  EXPECT_EQ(record.combined.size(), 1u);
  EXPECT_EQ(record.combined[0], (std::array<double, 3>{1, 1, 0}));
  EXPECT_EQ(record.vertices.size(), 6u);  // two triangles meeting at the crossing
}

TEST_F(Tess, LargeCoordinatesAreClampedAndReported) {
  std::vector<std::array<double, 3>> points{{0, 0, 0}, {1e200, 0, 0}, {0, std::numeric_limits<double>::infinity(), 0}};
  polygon(points);
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_TESS_COORD_TOO_LARGE, GLU_TESS_COORD_TOO_LARGE}));
  EXPECT_EQ(record.begins, std::vector<GLenum>{GL_TRIANGLES});
  EXPECT_EQ(record.vertices.size(), 3u);
}

TEST_F(Tess, NanVerticesAreRefused) {
  const double nan = std::nan("");
  std::vector<std::array<double, 3>> points{{0, 0, 0}, {1, 0, 0}, {nan, 0.5, 0}, {1, 1, 0}, {0.5, nan, nan}, {0, 1, 0}};
  polygon(points);
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_INVALID_VALUE, GLU_INVALID_VALUE}));
  ASSERT_EQ(record.begins, std::vector<GLenum>{GL_TRIANGLE_FAN});
  ASSERT_EQ(record.vertices.size(), 4u);  // the square without the two NaN vertices
  for (const double* v : record.vertices) EXPECT_FALSE(std::isnan(v[0]) || std::isnan(v[1]));
  // A NaN vertex in a contour too long for the cache, which goes through the sweep.
  record = Recorder{};
  std::vector<std::array<double, 3>> circle;
  for (int i = 0; i < 300; ++i) circle.push_back({std::cos(i * 0.0209), std::sin(i * 0.0209), i == 150 ? nan : 0.0});
  polygon(circle);
  EXPECT_EQ(record.errors, std::vector<GLenum>{GLU_INVALID_VALUE});
  EXPECT_FALSE(record.begins.empty());
}

TEST_F(Tess, DegenerateInputDrawsNothingAndDoesNotFail) {
  gluTessCallback(tess, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(on_combine));
  std::vector<std::array<double, 3>> empty;
  polygon(empty);
  std::vector<std::array<double, 3>> two{{0, 0, 0}, {1, 1, 0}};
  polygon(two);
  std::vector<std::array<double, 3>> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  polygon(line);
  std::vector<std::array<double, 3>> point(200, {5, 5, 5});
  polygon(point);
  EXPECT_TRUE(record.begins.empty());
  EXPECT_TRUE(record.errors.empty());
}

TEST_F(Tess, EdgeFlagCallbackForcesLoneTriangles) {
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG, reinterpret_cast<_GLUfuncptr>(on_edge_flag));
  std::vector<std::array<double, 3>> hexagon;
  for (int i = 0; i < 6; ++i) hexagon.push_back({std::cos(i * 1.0471975511965976), std::sin(i * 1.0471975511965976), 0});
  polygon(hexagon);
  EXPECT_EQ(record.begins, std::vector<GLenum>{GL_TRIANGLES});
  EXPECT_EQ(record.vertices.size(), 12u);
  EXPECT_FALSE(record.flags.empty());
  // Without it, the same hexagon is one fan.
  record = Recorder{};
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG, nullptr);
  polygon(hexagon);
  EXPECT_EQ(record.begins, std::vector<GLenum>{GL_TRIANGLE_FAN});
  EXPECT_TRUE(record.flags.empty());
}

TEST_F(Tess, DataCallbacksWinOverPlainOnes) {
  gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(on_begin_data));
  int token = 0;
  std::vector<std::array<double, 3>> triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  polygon(triangle, &token);
  EXPECT_EQ(record.begins, std::vector<GLenum>{GL_TRIANGLES});
  EXPECT_EQ(record.polygon_data, std::vector<void*>{&token});
  EXPECT_EQ(record.ends, 1);
}

TEST_F(Tess, OldPolygonApi) {
  std::vector<std::array<double, 3>> outer{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
  std::vector<std::array<double, 3>> hole{{1, 1, 0}, {1, 3, 0}, {3, 3, 0}, {3, 1, 0}};
  gluBeginPolygon(tess);
  for (auto& p : outer) gluTessVertex(tess, p.data(), p.data());
  gluNextContour(tess, GLU_INTERIOR);
  for (auto& p : hole) gluTessVertex(tess, p.data(), p.data());
  gluEndPolygon(tess);
  EXPECT_TRUE(record.errors.empty());
  EXPECT_FALSE(record.begins.empty());
  EXPECT_EQ(record.ends, static_cast<int>(record.begins.size()));
}

TEST_F(Tess, DeletingInsideAPolygonReportsTheMissingEnds) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
  gluDeleteTess(tess);
  tess = gluNewTess();
  EXPECT_EQ(record.errors, (std::vector<GLenum>{GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON}));
}

TEST(TessNull, NullTessellatorIsIgnored) {
  double value = 0;
  gluTessBeginPolygon(nullptr, nullptr);
  gluTessBeginContour(nullptr);
  gluTessVertex(nullptr, &value, nullptr);
  gluTessEndContour(nullptr);
  gluTessEndPolygon(nullptr);
  gluTessProperty(nullptr, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluGetTessProperty(nullptr, GLU_TESS_WINDING_RULE, &value);
  gluTessNormal(nullptr, 0, 0, 1);
  gluTessCallback(nullptr, GLU_TESS_BEGIN, nullptr);
  gluDeleteTess(nullptr);
  SUCCEED();
}

TEST(TessErrorString, NamesEveryTessellatorError) {
  const auto text = [](GLenum e) { return std::string(reinterpret_cast<const char*>(gluErrorString(e))); };
  EXPECT_EQ(text(GLU_TESS_MISSING_BEGIN_POLYGON), "gluTessBeginPolygon() must precede a gluTessEndPolygon()");
  EXPECT_EQ(text(GLU_TESS_MISSING_BEGIN_CONTOUR), "gluTessBeginContour() must precede a gluTessEndContour()");
  EXPECT_EQ(text(GLU_TESS_MISSING_END_POLYGON), "gluTessEndPolygon() must follow a gluTessBeginPolygon()");
  EXPECT_EQ(text(GLU_TESS_MISSING_END_CONTOUR), "gluTessEndContour() must follow a gluTessBeginContour()");
  EXPECT_EQ(text(GLU_TESS_COORD_TOO_LARGE), "a coordinate is too large");
  EXPECT_EQ(text(GLU_TESS_NEED_COMBINE_CALLBACK), "need combine callback");
  EXPECT_EQ(text(GLU_OUT_OF_MEMORY), "out of memory");
}

// The area the output's triangles cover (fans, strips and lone triangles),
// and how many there are.
struct Coverage {
  double area = 0;
  std::size_t triangles = 0;
};
Coverage coverage(const Recorder& r) {
  Coverage out;
  auto add = [&](const double* a, const double* b, const double* c) {
    out.area += std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    ++out.triangles;
  };
  for (std::size_t p = 0; p < r.begins.size(); ++p) {
    const std::size_t first = r.starts[p], last = p + 1 < r.starts.size() ? r.starts[p + 1] : r.vertices.size();
    const auto* v = r.vertices.data();
    for (std::size_t i = first; i + 2 < last; ++i) {
      if (r.begins[p] == GL_TRIANGLES && (i - first) % 3 != 0) continue;
      if (r.begins[p] == GL_TRIANGLE_FAN) add(v[first], v[i + 1], v[i + 2]);
      else add(v[i], v[i + 1], v[i + 2]);
    }
  }
  return out;
}

// A star polygon of n vertices at pseudo-random radii: simple, with about
// half its vertices reflex.
std::vector<std::array<double, 3>> random_star(int n) {
  std::vector<std::array<double, 3>> points;
  unsigned long long state = 12345;
  for (int i = 0; i < n; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double radius = 0.5 + double(state >> 11) / 9007199254740992.0;
    const double angle = 6.283185307179586 * i / n;
    points.push_back({radius * std::cos(angle), radius * std::sin(angle), 0});
  }
  return points;
}

double polygon_area(const std::vector<std::array<double, 3>>& points) {
  double twice = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % points.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return std::fabs(twice) / 2;
}

TEST_F(Tess, HundredThousandVerticesInLinearishTime) {
  // 100,000 vertices, about half of them reflex, many edges across the sweep
  // line at once: no quadratic step may show. It takes about 4 s in the
  // sanitizer build and 2 s at -O2 on an unloaded core; Mesa's libGLU, whose
  // edge dictionary scan and face relabelling are quadratic here, takes about
  // 40 s at -O2. The limit leaves room for a machine running other tests.
  auto points = random_star(100000);
  const auto start = std::chrono::steady_clock::now();
  polygon(points);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
  EXPECT_TRUE(record.errors.empty());
  const Coverage covered = coverage(record);
  EXPECT_EQ(covered.triangles, points.size() - 2);
  EXPECT_NEAR(covered.area, polygon_area(points), 1e-9 * polygon_area(points));
}

TEST_F(Tess, TrianglesCoverThePolygonWithAHole) {
  std::vector<std::array<double, 3>> outer{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  std::vector<std::array<double, 3>> hole{{2, 2, 0}, {2, 8, 0}, {8, 8, 0}, {8, 2, 0}};
  gluTessBeginPolygon(tess, nullptr);
  contour(outer);
  contour(hole);
  gluTessEndPolygon(tess);
  const Coverage covered = coverage(record);
  EXPECT_EQ(covered.triangles, 8u);
  EXPECT_DOUBLE_EQ(covered.area, 100.0 - 36.0);
}

}  // namespace
