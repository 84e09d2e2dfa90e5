// A re-implementation of GLU's quadric tessellation (SGI GLU, libutil/quad.c),
// written to reproduce its output vertex for vertex: float caches, angle
// formulas, the order of strips and fans, and where normals are (and are not)
// set. Comments mark GLU quirks reproduced on purpose.
#include <glint/geometry/quadrics.h>

#include <cmath>
#include <vector>

namespace glint::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

// Records glBegin/glNormal/glTexCoord/glVertex/glEnd calls into a mesh, with
// GL's current-normal and current-texcoord state.
class Emitter {
 public:
  Emitter(glm::vec3& current_normal, bool texture) : normal_(current_normal), texture_(texture) {}
  void begin(Primitive type) { mesh_.begin(type); }
  void normal(float x, float y, float z) { normal_ = {x, y, z}; }
  void tex(float s, float t) {
    if (texture_) tex_ = {s, t};
  }
  void vertex(float x, float y, float z) { mesh_.add_vertex({x, y, z}, normal_, tex_); }
  Mesh finish() {
    if (!texture_) mesh_.texcoords.clear();
    return std::move(mesh_);
  }

 private:
  Mesh mesh_;
  glm::vec3& normal_;
  glm::vec2 tex_{0, 0};
  bool texture_;
};

Error invalid_value(const char* what) { return make_error(std::string("GLU_INVALID_VALUE: ") + what); }

float fsin(float angle) { return static_cast<float>(std::sin(angle)); }
float fcos(float angle) { return static_cast<float>(std::cos(angle)); }

}  // namespace

Result<Mesh> glu_cylinder(double base_radius, double top_radius, double height, int slices, int stacks,
                          const QuadricStyle& style, glm::vec3& current_normal) {
  if (slices > glu_max_slices) slices = glu_max_slices;
  if (slices < 2 || stacks < 1 || base_radius < 0 || top_radius < 0 || height < 0)
    return invalid_value("cylinder needs slices >= 2, stacks >= 1 and non-negative radii and height");
  const float delta_radius = static_cast<float>(base_radius - top_radius);
  const float length = std::sqrt(delta_radius * delta_radius + static_cast<float>(height * height));
  if (length == 0) return invalid_value("cylinder has zero height and equal radii");

  const bool outside = style.orientation == Orientation::outside;
  const NormalMode normals = style.normals;
  const float z_normal = delta_radius / length;
  const float xy_ratio = static_cast<float>(height) / length;
  const float sign = outside ? 1.0f : -1.0f;
  std::vector<float> sin1(slices + 1), cos1(slices + 1), sin2(slices + 1), cos2(slices + 1), sin3(slices + 1),
      cos3(slices + 1);
  for (int i = 0; i < slices; ++i) {
    const auto angle = static_cast<float>(2 * pi * i / slices);
    sin1[i] = fsin(angle);
    cos1[i] = fcos(angle);
    sin2[i] = sign * xy_ratio * fsin(angle);
    cos2[i] = sign * xy_ratio * fcos(angle);
    // Face normals sit half a slice back, between the vertices.
    const auto face_angle = static_cast<float>(2 * pi * (i - 0.5) / slices);
    sin3[i] = sign * xy_ratio * fsin(face_angle);
    cos3[i] = sign * xy_ratio * fcos(face_angle);
  }
  sin1[slices] = sin1[0];
  cos1[slices] = cos1[0];
  sin2[slices] = sin2[0];
  cos2[slices] = cos2[0];
  sin3[slices] = sin3[0];
  cos3[slices] = cos3[0];

  Emitter gl(current_normal, style.texture);
  auto z_at = [&](int j) { return static_cast<float>(j * height / stacks); };
  auto radius_at = [&](int j) {
    return static_cast<float>(base_radius - delta_radius * (static_cast<float>(j) / static_cast<float>(stacks)));
  };
  auto set_normal = [&](int i) {
    if (normals == NormalMode::flat)
      gl.normal(sin3[i], cos3[i], z_normal);
    else if (normals == NormalMode::smooth)
      gl.normal(sin2[i], cos2[i], z_normal);
  };
  auto s_at = [&](int i) { return 1 - static_cast<float>(i) / static_cast<float>(slices); };
  auto t_at = [&](int j) { return static_cast<float>(j) / static_cast<float>(stacks); };

  switch (style.draw) {
    case DrawStyle::fill:
      for (int j = 0; j < stacks; ++j) {
        const float z_low = z_at(j), z_high = z_at(j + 1);
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        gl.begin(Primitive::quad_strip);
        for (int i = 0; i <= slices; ++i) {
          set_normal(i);
          if (outside) {
            gl.tex(s_at(i), t_at(j));
            gl.vertex(r_low * sin1[i], r_low * cos1[i], z_low);
            gl.tex(s_at(i), t_at(j + 1));
            gl.vertex(r_high * sin1[i], r_high * cos1[i], z_high);
          } else {
            gl.tex(s_at(i), t_at(j + 1));
            gl.vertex(r_high * sin1[i], r_high * cos1[i], z_high);
            gl.tex(s_at(i), t_at(j));
            gl.vertex(r_low * sin1[i], r_low * cos1[i], z_low);
          }
        }
      }
      break;
    case DrawStyle::point:
      gl.begin(Primitive::points);
      for (int i = 0; i < slices; ++i) {
        // GLU uses the smooth (vertex) normals for points even in GLU_FLAT mode.
        if (normals != NormalMode::none) gl.normal(sin2[i], cos2[i], z_normal);
        for (int j = 0; j <= stacks; ++j) {
          gl.tex(s_at(i), t_at(j));
          gl.vertex(radius_at(j) * sin1[i], radius_at(j) * cos1[i], z_at(j));
        }
      }
      break;
    case DrawStyle::line:
    case DrawStyle::silhouette:
      if (style.draw == DrawStyle::line) {
        for (int j = 1; j < stacks; ++j) {
          gl.begin(Primitive::line_strip);
          for (int i = 0; i <= slices; ++i) {
            set_normal(i);
            gl.tex(s_at(i), t_at(j));
            gl.vertex(radius_at(j) * sin1[i], radius_at(j) * cos1[i], z_at(j));
          }
        }
      }
      // GLU_LINE falls through to the silhouette: the two end rings and the slice lines.
      for (int j = 0; j <= stacks; j += stacks) {
        gl.begin(Primitive::line_strip);
        for (int i = 0; i <= slices; ++i) {
          set_normal(i);
          gl.tex(s_at(i), t_at(j));
          gl.vertex(radius_at(j) * sin1[i], radius_at(j) * cos1[i], z_at(j));
        }
      }
      for (int i = 0; i < slices; ++i) {
        // GLU's quirk: the slice lines get a normal with z = 0 in both modes.
        if (normals != NormalMode::none) gl.normal(sin2[i], cos2[i], 0.0f);
        gl.begin(Primitive::line_strip);
        for (int j = 0; j <= stacks; ++j) {
          gl.tex(s_at(i), t_at(j));
          gl.vertex(radius_at(j) * sin1[i], radius_at(j) * cos1[i], z_at(j));
        }
      }
      break;
  }
  return gl.finish();
}

Result<Mesh> glu_disk(double inner_radius, double outer_radius, int slices, int loops, const QuadricStyle& style,
                      glm::vec3& current_normal) {
  return glu_partial_disk(inner_radius, outer_radius, slices, loops, 0.0, 360.0, style, current_normal);
}

Result<Mesh> glu_partial_disk(double inner_radius, double outer_radius, int slices, int loops, double start_angle,
                              double sweep_angle, const QuadricStyle& style, glm::vec3& current_normal) {
  if (slices > glu_max_slices) slices = glu_max_slices;
  if (slices < 2 || loops < 1 || outer_radius <= 0 || inner_radius < 0 || inner_radius > outer_radius)
    return invalid_value("disk needs slices >= 2, loops >= 1 and 0 <= innerRadius <= outerRadius, outerRadius > 0");
  // GLU's quirk: a sweep below -360 becomes +360, not -360.
  if (sweep_angle < -360.0) sweep_angle = 360.0;
  if (sweep_angle > 360.0) sweep_angle = 360.0;
  if (sweep_angle < 0) {
    start_angle += sweep_angle;
    sweep_angle = -sweep_angle;
  }
  const bool full = sweep_angle == 360.0;
  const int slices2 = full ? slices : slices + 1;
  const float delta_radius = static_cast<float>(outer_radius - inner_radius);
  const auto outer = static_cast<float>(outer_radius);
  const auto inner = static_cast<float>(inner_radius);
  const bool outside = style.orientation == Orientation::outside;

  std::vector<float> sin1(slices + 1), cos1(slices + 1);
  const auto angle_offset = static_cast<float>(start_angle / 180.0 * pi);
  for (int i = 0; i <= slices; ++i) {
    const auto angle = static_cast<float>(angle_offset + ((pi * sweep_angle) / 180.0) * i / slices);
    sin1[i] = fsin(angle);
    cos1[i] = fcos(angle);
  }
  if (full) {
    sin1[slices] = sin1[0];
    cos1[slices] = cos1[0];
  }

  Emitter gl(current_normal, style.texture);
  if (style.normals != NormalMode::none) gl.normal(0.0f, 0.0f, outside ? 1.0f : -1.0f);
  auto radius_at = [&](int j) {
    return static_cast<float>(outer_radius - delta_radius * (static_cast<float>(j) / static_cast<float>(loops)));
  };
  auto ring_vertex = [&](float radius, int i) {
    const float tex_scale = radius / outer / 2;
    gl.tex(tex_scale * sin1[i] + 0.5f, tex_scale * cos1[i] + 0.5f);
    gl.vertex(radius * sin1[i], radius * cos1[i], 0.0f);
  };

  switch (style.draw) {
    case DrawStyle::fill: {
      int finish = loops;
      if (inner_radius == 0.0) {
        finish = loops - 1;
        gl.begin(Primitive::triangle_fan);
        gl.tex(0.5f, 0.5f);
        gl.vertex(0.0f, 0.0f, 0.0f);
        const float r = radius_at(loops - 1);
        if (outside) {
          for (int i = slices; i >= 0; --i) ring_vertex(r, i);
        } else {
          for (int i = 0; i <= slices; ++i) ring_vertex(r, i);
        }
      }
      for (int j = 0; j < finish; ++j) {
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        gl.begin(Primitive::quad_strip);
        for (int i = 0; i <= slices; ++i) {
          if (outside) {
            ring_vertex(r_low, i);
            ring_vertex(r_high, i);
          } else {
            ring_vertex(r_high, i);
            ring_vertex(r_low, i);
          }
        }
      }
      break;
    }
    case DrawStyle::point:
      gl.begin(Primitive::points);
      for (int i = 0; i < slices2; ++i)
        for (int j = 0; j <= loops; ++j) ring_vertex(radius_at(j), i);
      break;
    case DrawStyle::line:
      if (inner_radius == outer_radius) {
        gl.begin(Primitive::line_strip);
        for (int i = 0; i <= slices; ++i) {
          gl.tex(sin1[i] / 2 + 0.5f, cos1[i] / 2 + 0.5f);
          gl.vertex(inner * sin1[i], inner * cos1[i], 0.0f);
        }
        break;
      }
      for (int j = 0; j <= loops; ++j) {
        gl.begin(Primitive::line_strip);
        for (int i = 0; i <= slices; ++i) ring_vertex(radius_at(j), i);
      }
      for (int i = 0; i < slices2; ++i) {
        gl.begin(Primitive::line_strip);
        for (int j = 0; j <= loops; ++j) ring_vertex(radius_at(j), i);
      }
      break;
    case DrawStyle::silhouette:
      if (sweep_angle < 360.0) {
        for (int i = 0; i <= slices; i += slices) {
          gl.begin(Primitive::line_strip);
          for (int j = 0; j <= loops; ++j) ring_vertex(radius_at(j), i);
        }
      }
      for (int j = 0; j <= loops; j += loops) {
        gl.begin(Primitive::line_strip);
        for (int i = 0; i <= slices; ++i) ring_vertex(radius_at(j), i);
        if (inner_radius == outer_radius) break;
      }
      break;
  }
  return gl.finish();
}

Result<Mesh> glu_sphere(double radius, int slices, int stacks, const QuadricStyle& style, glm::vec3& current_normal) {
  if (slices > glu_max_slices) slices = glu_max_slices;
  if (stacks > glu_max_slices) stacks = glu_max_slices;
  if (slices < 2 || stacks < 1 || radius < 0)
    return invalid_value("sphere needs slices >= 2, stacks >= 1 and a non-negative radius");
  const bool outside = style.orientation == Orientation::outside;
  const NormalMode normals = style.normals;
  const float sign = outside ? 1.0f : -1.0f;
  const auto r = static_cast<float>(radius);

  // 1: vertex positions, 2: vertex normals, 3: face normals (half a step back).
  std::vector<float> sin1a(slices + 1), cos1a(slices + 1), sin3a(slices + 1), cos3a(slices + 1);
  std::vector<float> sin1b(stacks + 1), cos1b(stacks + 1), sin2b(stacks + 1), cos2b(stacks + 1), sin3b(stacks + 1),
      cos3b(stacks + 1);
  for (int i = 0; i < slices; ++i) {
    const auto angle = static_cast<float>(2 * pi * i / slices);
    sin1a[i] = fsin(angle);
    cos1a[i] = fcos(angle);
    const auto face_angle = static_cast<float>(2 * pi * (i - 0.5) / slices);
    sin3a[i] = fsin(face_angle);
    cos3a[i] = fcos(face_angle);
  }
  for (int j = 0; j <= stacks; ++j) {
    const auto angle = static_cast<float>(pi * j / stacks);
    sin2b[j] = sign * fsin(angle);
    cos2b[j] = sign * fcos(angle);
    sin1b[j] = static_cast<float>(radius * std::sin(angle));
    cos1b[j] = static_cast<float>(radius * std::cos(angle));
    const auto face_angle = static_cast<float>(pi * (j - 0.5) / stacks);
    sin3b[j] = sign * fsin(face_angle);
    cos3b[j] = sign * fcos(face_angle);
  }
  // "Make sure it comes to a point."
  sin1b[0] = 0;
  sin1b[stacks] = 0;
  sin1a[slices] = sin1a[0];
  cos1a[slices] = cos1a[0];
  sin3a[slices] = sin3a[0];
  cos3a[slices] = cos3a[0];
  // The vertex-normal caches in the slice direction equal the position caches.
  const std::vector<float>& sin2a = sin1a;
  const std::vector<float>& cos2a = cos1a;

  Emitter gl(current_normal, style.texture);
  switch (style.draw) {
    case DrawStyle::fill: {
      int start = 0, finish = stacks;
      if (!style.texture) {
        // The two caps as triangle fans (GLU uses quad strips when texturing).
        start = 1;
        finish = stacks - 1;
        float s2 = sin1b[1], z_high = cos1b[1], s3 = 0, c3 = 0;
        if (normals == NormalMode::flat) {
          s3 = sin3b[1];
          c3 = cos3b[1];
        } else if (normals == NormalMode::smooth) {
          s3 = sin2b[1];
          c3 = cos2b[1];
          gl.normal(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]);
        }
        gl.begin(Primitive::triangle_fan);
        gl.vertex(0.0f, 0.0f, r);
        auto cap_vertex = [&](int i, bool skip_flat_normal_at_seam) {
          if (normals == NormalMode::smooth)
            gl.normal(sin2a[i] * s3, cos2a[i] * s3, c3);
          else if (normals == NormalMode::flat && !skip_flat_normal_at_seam)
            gl.normal(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3);
          gl.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
        };
        auto cap_vertex_forward = [&](int i) {
          if (normals == NormalMode::smooth)
            gl.normal(sin2a[i] * s3, cos2a[i] * s3, c3);
          else if (normals == NormalMode::flat)
            gl.normal(sin3a[i] * s3, cos3a[i] * s3, c3);
          gl.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
        };
        // GLU's quirk: walking backwards, the first rim vertex (i = slices) keeps the current normal.
        if (outside) {
          for (int i = slices; i >= 0; --i) cap_vertex(i, i == slices);
        } else {
          for (int i = 0; i <= slices; ++i) cap_vertex_forward(i);
        }

        s2 = sin1b[stacks - 1];
        z_high = cos1b[stacks - 1];
        if (normals == NormalMode::flat) {
          s3 = sin3b[stacks];
          c3 = cos3b[stacks];
        } else if (normals == NormalMode::smooth) {
          s3 = sin2b[stacks - 1];
          c3 = cos2b[stacks - 1];
          // GLU indexes the slice cache by `stacks` here; cache entries past
          // `slices` are unset in GLU (we hold the seam value for i <= slices).
          const int k = stacks <= slices ? stacks : slices;
          gl.normal(sin2a[k] * sin2b[stacks], cos2a[k] * sin2b[stacks], cos2b[stacks]);
        }
        gl.begin(Primitive::triangle_fan);
        gl.vertex(0.0f, 0.0f, -r);
        if (outside) {
          for (int i = 0; i <= slices; ++i) cap_vertex_forward(i);
        } else {
          for (int i = slices; i >= 0; --i) cap_vertex(i, i == slices);
        }
      }
      for (int j = start; j < finish; ++j) {
        const float z_low = cos1b[j], z_high = cos1b[j + 1];
        const float s1 = sin1b[j], s2 = sin1b[j + 1];
        float s3 = 0, c3 = 0, s4 = 0, c4 = 0;
        if (normals == NormalMode::flat) {
          s4 = sin3b[j + 1];
          c4 = cos3b[j + 1];
        } else if (normals == NormalMode::smooth) {
          if (outside) {
            s3 = sin2b[j + 1];
            c3 = cos2b[j + 1];
            s4 = sin2b[j];
            c4 = cos2b[j];
          } else {
            s3 = sin2b[j];
            c3 = cos2b[j];
            s4 = sin2b[j + 1];
            c4 = cos2b[j + 1];
          }
        }
        gl.begin(Primitive::quad_strip);
        for (int i = 0; i <= slices; ++i) {
          const float s = 1 - static_cast<float>(i) / static_cast<float>(slices);
          if (normals == NormalMode::smooth) gl.normal(sin2a[i] * s3, cos2a[i] * s3, c3);
          if (outside) {
            gl.tex(s, 1 - static_cast<float>(j + 1) / static_cast<float>(stacks));
            gl.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
          } else {
            gl.tex(s, 1 - static_cast<float>(j) / static_cast<float>(stacks));
            gl.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low);
          }
          if (normals == NormalMode::smooth)
            gl.normal(sin2a[i] * s4, cos2a[i] * s4, c4);
          else if (normals == NormalMode::flat)
            gl.normal(sin3a[i] * s4, cos3a[i] * s4, c4);
          if (outside) {
            gl.tex(s, 1 - static_cast<float>(j) / static_cast<float>(stacks));
            gl.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low);
          } else {
            gl.tex(s, 1 - static_cast<float>(j + 1) / static_cast<float>(stacks));
            gl.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
          }
        }
      }
      break;
    }
    case DrawStyle::point:
      gl.begin(Primitive::points);
      for (int j = 0; j <= stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
          if (normals != NormalMode::none) gl.normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          gl.tex(1 - static_cast<float>(i) / static_cast<float>(slices),
                 1 - static_cast<float>(j) / static_cast<float>(stacks));
          gl.vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
        }
      }
      break;
    case DrawStyle::line:
    case DrawStyle::silhouette:
      // GLU draws the silhouette of a sphere exactly as its wireframe.
      for (int j = 1; j < stacks; ++j) {
        gl.begin(Primitive::line_strip);
        for (int i = 0; i <= slices; ++i) {
          if (normals == NormalMode::flat)
            gl.normal(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]);
          else if (normals == NormalMode::smooth)
            gl.normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          gl.tex(1 - static_cast<float>(i) / static_cast<float>(slices),
                 1 - static_cast<float>(j) / static_cast<float>(stacks));
          gl.vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
        }
      }
      for (int i = 0; i < slices; ++i) {
        gl.begin(Primitive::line_strip);
        for (int j = 0; j <= stacks; ++j) {
          if (normals == NormalMode::flat)
            gl.normal(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]);
          else if (normals == NormalMode::smooth)
            gl.normal(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
          gl.tex(1 - static_cast<float>(i) / static_cast<float>(slices),
                 1 - static_cast<float>(j) / static_cast<float>(stacks));
          gl.vertex(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]);
        }
      }
      break;
  }
  return gl.finish();
}

}  // namespace glint::geometry
