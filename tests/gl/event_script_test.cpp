// The event script of `glint run --keys` and $GLINT_KEYS (<glint/glut/headless.h>):
// keys, mouse and window events, and the errors for malformed ones.
#include <GL/freeglut.h>

#include <gtest/gtest.h>

#include <glint/glut/headless.h>

namespace {

using glint::glut::parse_script;
using Kind = glint::glut::ScriptedEvent::Kind;

TEST(EventScript, KeysAndNamedKeys) {
  const auto events = parse_script("a<left><wait><lt>");
  ASSERT_TRUE(events);
  ASSERT_EQ(events->size(), 4u);
  EXPECT_EQ((*events)[0].kind, Kind::key);
  EXPECT_EQ((*events)[0].key, 'a');
  EXPECT_EQ((*events)[1].kind, Kind::special);
  EXPECT_EQ((*events)[1].key, GLUT_KEY_LEFT);
  EXPECT_EQ((*events)[2].kind, Kind::wait);
  EXPECT_EQ((*events)[3].key, '<');
}

TEST(EventScript, AClickIsAPressThenARelease) {
  const auto events = parse_script("<click right 10 20>");
  ASSERT_TRUE(events);
  ASSERT_EQ(events->size(), 2u);
  for (const auto& e : *events) {
    EXPECT_EQ(e.kind, Kind::mouse);
    EXPECT_EQ(e.button, GLUT_RIGHT_BUTTON);
    EXPECT_EQ(e.x, 10);
    EXPECT_EQ(e.y, 20);
  }
  EXPECT_EQ((*events)[0].state, GLUT_DOWN);
  EXPECT_EQ((*events)[1].state, GLUT_UP);
}

TEST(EventScript, ADragPressesMovesAndReleases) {
  const auto events = parse_script("<drag middle 1 2 30 40>");
  ASSERT_TRUE(events);
  ASSERT_EQ(events->size(), 3u);
  EXPECT_EQ((*events)[0].kind, Kind::mouse);
  EXPECT_EQ((*events)[0].state, GLUT_DOWN);
  EXPECT_EQ((*events)[0].x, 1);
  EXPECT_EQ((*events)[1].kind, Kind::motion);
  EXPECT_EQ((*events)[1].x, 30);
  EXPECT_EQ((*events)[1].y, 40);
  EXPECT_EQ((*events)[2].kind, Kind::mouse);
  EXPECT_EQ((*events)[2].state, GLUT_UP);
  EXPECT_EQ((*events)[2].button, GLUT_MIDDLE_BUTTON);
  EXPECT_EQ((*events)[2].x, 30);
}

TEST(EventScript, WheelMoveReshapeVisibilityAndEntry) {
  const auto events = parse_script("<wheel down 5 6><move 7 8><reshape 320 200><hide><show><enter><leave>");
  ASSERT_TRUE(events);
  ASSERT_EQ(events->size(), 7u);
  EXPECT_EQ((*events)[0].kind, Kind::wheel);
  EXPECT_EQ((*events)[0].direction, -1);
  EXPECT_EQ((*events)[1].kind, Kind::motion);
  EXPECT_EQ((*events)[2].kind, Kind::reshape);
  EXPECT_EQ((*events)[2].width, 320);
  EXPECT_EQ((*events)[2].height, 200);
  EXPECT_EQ((*events)[3].state, GLUT_NOT_VISIBLE);
  EXPECT_EQ((*events)[4].state, GLUT_VISIBLE);
  EXPECT_EQ((*events)[5].state, GLUT_ENTERED);
  EXPECT_EQ((*events)[6].state, GLUT_LEFT);
}

TEST(EventScript, MalformedEventsAreRefusedWithTheirText) {
  EXPECT_NE(parse_script("<nope>").error().message().find("unknown key <nope>"), std::string::npos);
  for (const char* bad : {"<click left 10>", "<click thumb 1 2>", "<move a b>", "<reshape 0 10>", "<wheel sideways 1 2>",
                          "<drag left 1 2 3>"}) {
    const auto parsed = parse_script(bad);
    ASSERT_FALSE(parsed) << bad;
    EXPECT_NE(parsed.error().message().find("malformed"), std::string::npos) << parsed.error().message();
  }
  EXPECT_FALSE(parse_script("<click left 1 2"));
}

}  // namespace
