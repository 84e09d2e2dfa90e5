// Each glEnable flag is saved and restored with the attribute group GL
// assigns it (GL 1.1 table 6.x), and with GL_ENABLE_BIT, which holds the
// enable flags alone.
#include <GL/gl.h>

#include <string>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

struct Capability {
  const char* name;
  GLenum cap;
  GLbitfield group;
  bool initially = false;
};

constexpr Capability capabilities[] = {
    {"LIGHTING", GL_LIGHTING, GL_LIGHTING_BIT},
    {"LIGHT0", GL_LIGHT0, GL_LIGHTING_BIT},
    {"LIGHT7", GL_LIGHT7, GL_LIGHTING_BIT},
    {"COLOR_MATERIAL", GL_COLOR_MATERIAL, GL_LIGHTING_BIT},
    {"CULL_FACE", GL_CULL_FACE, GL_POLYGON_BIT},
    {"POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL, GL_POLYGON_BIT},
    {"DEPTH_TEST", GL_DEPTH_TEST, GL_DEPTH_BUFFER_BIT},
    {"ALPHA_TEST", GL_ALPHA_TEST, GL_COLOR_BUFFER_BIT},
    {"BLEND", GL_BLEND, GL_COLOR_BUFFER_BIT},
    {"DITHER", GL_DITHER, GL_COLOR_BUFFER_BIT, true},
    {"SCISSOR_TEST", GL_SCISSOR_TEST, GL_SCISSOR_BIT},
    {"NORMALIZE", GL_NORMALIZE, GL_TRANSFORM_BIT},
    {"RESCALE_NORMAL", GL_RESCALE_NORMAL, GL_TRANSFORM_BIT},
    {"TEXTURE_1D", GL_TEXTURE_1D, GL_TEXTURE_BIT},
    {"TEXTURE_2D", GL_TEXTURE_2D, GL_TEXTURE_BIT},
    {"AUTO_NORMAL", GL_AUTO_NORMAL, GL_EVAL_BIT},
    {"MAP1_VERTEX_3", GL_MAP1_VERTEX_3, GL_EVAL_BIT},
    {"MAP2_TEXTURE_COORD_2", GL_MAP2_TEXTURE_COORD_2, GL_EVAL_BIT},
};

class AttributeGroups : public testing::TestWithParam<Capability> {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(8, 8)); }
  void TearDown() override { glint::gl::destroy_context(); }
  static void toggle(GLenum cap) { glIsEnabled(cap) ? glDisable(cap) : glEnable(cap); }
};

TEST_P(AttributeGroups, TheFlagReturnsWithItsGroup) {
  const Capability c = GetParam();
  EXPECT_EQ(glIsEnabled(c.cap), c.initially ? GL_TRUE : GL_FALSE);
  glPushAttrib(c.group);
  toggle(c.cap);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(c.cap), c.initially ? GL_TRUE : GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(AttributeGroups, TheFlagReturnsWithTheEnableBit) {
  const Capability c = GetParam();
  glPushAttrib(GL_ENABLE_BIT);
  toggle(c.cap);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(c.cap), c.initially ? GL_TRUE : GL_FALSE);
}

TEST_P(AttributeGroups, OtherGroupsLeaveTheFlagAsSet) {
  const Capability c = GetParam();
  const GLbitfield others = GL_ALL_ATTRIB_BITS & ~c.group & ~GLbitfield(GL_ENABLE_BIT);
  glPushAttrib(others);
  toggle(c.cap);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(c.cap), c.initially ? GL_FALSE : GL_TRUE);
}

INSTANTIATE_TEST_SUITE_P(Gl11Table6, AttributeGroups, testing::ValuesIn(capabilities),
                         [](const testing::TestParamInfo<Capability>& param) { return std::string(param.param.name); });

class EnableBit : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(8, 8)); }
  void TearDown() override { glint::gl::destroy_context(); }
};

// GL_ENABLE_BIT restores the flags of a group and nothing else of it.
TEST_F(EnableBit, RestoresFlagsButNotTheRestOfTheirGroups) {
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_BLEND), GL_FALSE);
  GLint value = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &value);
  EXPECT_EQ(value, GL_LEQUAL);
  glGetIntegerv(GL_SHADE_MODEL, &value);
  EXPECT_EQ(value, GL_FLAT);
  glGetIntegerv(GL_BLEND_SRC, &value);
  EXPECT_EQ(value, GL_SRC_ALPHA);
}

// A group restores its state and its flags together.
TEST_F(EnableBit, AGroupRestoresItsStateWithItsFlags) {
  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);  // GL_POLYGON_BIT: stays
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_TRUE);
  GLint value = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &value);
  EXPECT_EQ(value, GL_LESS);
}

}  // namespace
