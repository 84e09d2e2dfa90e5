#pragma once
// The scene viewer's overrides on the command line, shared by `glint render`
// and `glint explain` so that both draw the picture the server draws for
// the same parameters: --orbit, --dolly, --pan (the camera moved about its
// centre of view), --wireframe, --shininess, --light with --light-position.

#include <string>

#include <CLI/CLI.hpp>

#include <glint/core/result.h>
#include <glint/scene/render.h>

namespace glint::cli {

struct ViewOptions {
  std::string orbit, pan, light_position;  // "YAW,PITCH", "X,Y", "X,Y,Z"
  double dolly = 1;
  bool wireframe = false;
  double shininess = -1;  // below 0 (not given): the materials' own
  int light = -1;         // -1: none moved
};

// Adds the options to `app`, reading into `view` (which outlives the app's parse).
void add_view_options(CLI::App& app, ViewOptions& view);

// Sets the render options from the parsed ones; errors name the flag.
Status apply_view_options(const ViewOptions& view, scene::RenderOptions& options);

}  // namespace glint::cli
