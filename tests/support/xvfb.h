#pragma once
// A private X server for the tests that need one (freeglut, GLX): Xvfb on a
// free display number (Xvfb -displayfd), killed with the test program however
// that ends (PR_SET_PDEATHSIG), stopped by stop_xvfb.

#include <sys/types.h>

#include <string>

#include <glint/core/result.h>

namespace glint::test {

struct XServer {
  pid_t pid = -1;
  std::string display;  // ":N", for $DISPLAY
};

// Starts Xvfb with one screen of width x height x 24 bits; fails if it has
// not said its display number within 20 seconds.
Result<XServer> start_xvfb(int width, int height);

// Stops the server and waits for it; a server not started is left alone.
void stop_xvfb(XServer& server);

}  // namespace glint::test
