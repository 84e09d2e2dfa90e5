// The fractal workbench's and the colour page's endpoints on loopback: their
// numbers are the library's and the commands' (`glint curve`, `glint
// terrain`, `glint dimension`, `glint planet`, `glint color`), a bad value is
// refused with the command's message, and the server's limits refuse big work.

#include <glint/serve/server.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <glint/core/png.h>
#include <glint/curves/dimension.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/space_filling.h>
#include <glint/curves/surface_dimension.h>

#include "support/cli_runner.h"

namespace glint::serve {
namespace {

using nlohmann::json;
using test::run_glint;
using test::scratch_path;

std::unique_ptr<Server> start_server() {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("workbench-root");
  auto server = Server::start(options);
  EXPECT_TRUE(server) << server.error().message();
  return server ? std::move(*server) : nullptr;
}

struct Served {
  int status = 0;
  std::string body;
};

Served get(const Server& server, const std::string& path, const httplib::Params& params) {
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(120);
  auto response = client.Get(path, params, httplib::Headers{});
  EXPECT_TRUE(response) << path;
  if (!response) return {};
  return {response->status, response->body};
}

// A command's refusal, as the server must word it: stderr without "glint: ".
std::string cli_message(const std::vector<std::string>& args) {
  const test::CliRun run = run_glint(args);
  EXPECT_EQ(run.exit_status, 2) << run.err;
  std::string message = run.err;
  if (message.starts_with("glint: ")) message.erase(0, 7);
  while (!message.empty() && message.back() == '\n') message.pop_back();
  return message;
}

// The value after "KEY: " in a command's summary.
std::string summary_value(const std::string& out, const std::string& key) {
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with(key + ": ")) return line.substr(key.size() + 2);
  return "";
}

std::string g6(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::variant<Image8, Image16> decode(const std::string& png, const std::string& name) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << png;
  auto image = read_png(path);
  EXPECT_TRUE(image) << image.error().message();
  return image ? std::move(*image) : std::variant<Image8, Image16>{};
}

TEST(WorkbenchCurve, NumbersAndPointsAreTheLibrarysAndTheCommands) {
  auto server = start_server();
  ASSERT_TRUE(server);
  struct Case {
    httplib::Params query;
    std::string initiator, generator;
    int depth;
    std::vector<std::string> cli;
  };
  const std::string bent = "0,0 0.3,0 0.45,0.35 0.6,0 1,0";
  const std::vector<Case> cases = {
      {{{"kind", "koch"}}, "segment", "koch", 4, {"koch"}},
      {{{"kind", "koch"}, {"initiator", "square"}, {"generator", "square-bump"}, {"depth", "3"}},
       "square",
       "square-bump",
       3,
       {"koch", "--initiator", "square", "--generator", "square-bump", "--depth", "3"}},
      {{{"kind", "koch"}, {"generator", bent}, {"depth", "5"}}, "segment", bent, 5,
       {"koch", "--generator", bent, "--depth", "5"}},
      {{{"kind", "snowflake"}, {"depth", "2"}}, "triangle", "koch", 2, {"snowflake", "--depth", "2"}},
  };
  for (const Case& c : cases) {
    const Served served = get(*server, "/api/curve", c.query);
    ASSERT_EQ(served.status, 200) << served.body;
    const json answer = json::parse(served.body);
    auto initiator = curves::parse_initiator(c.initiator);
    auto generator = curves::parse_generator(c.generator);
    ASSERT_TRUE(initiator && generator);
    auto built = curves::generator_curve(*initiator, *generator, c.depth);
    ASSERT_TRUE(built) << built.error().message();
    EXPECT_EQ(answer["segments"].get<std::uint64_t>(), built->segments);
    EXPECT_EQ(answer["length"].get<double>(), built->exact_length);
    ASSERT_TRUE(built->dimension);
    EXPECT_EQ(answer["dimension"]["value"].get<double>(), built->dimension->value);
    EXPECT_EQ(answer["dimension"]["formula"].get<std::string>(), built->dimension->formula);
    auto boxes = curves::box_counting_dimension(built->curve);
    ASSERT_TRUE(boxes);
    EXPECT_EQ(answer["boxCounting"]["dimension"].get<double>(), boxes->dimension);
    EXPECT_EQ(answer["boxCounting"]["values"].get<std::vector<double>>(), boxes->values);
    ASSERT_EQ(answer["polylines"].size(), built->curve.polylines.size());
    const auto flat = answer["polylines"][0].get<std::vector<double>>();
    const auto& points = built->curve.polylines[0].points;
    ASSERT_EQ(flat.size(), 2 * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(flat[2 * i], points[i].x);
      EXPECT_EQ(flat[2 * i + 1], points[i].y);
    }
    // The command prints the same numbers.
    std::vector<std::string> args = {"curve"};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const test::CliRun run = run_glint(args);
    ASSERT_EQ(run.exit_status, 0) << run.err;
    EXPECT_EQ(summary_value(run.out, "segments"), std::to_string(answer["segments"].get<std::uint64_t>()));
    EXPECT_TRUE(summary_value(run.out, "similarity dimension")
                    .starts_with(g6(answer["dimension"]["value"].get<double>()) + " ("))
        << run.out;
  }
  // Hilbert and Peano by order.
  for (const auto& [kind, order] : std::vector<std::pair<std::string, int>>{{"hilbert", 5}, {"peano", 2}}) {
    const Served served = get(*server, "/api/curve", {{"kind", kind}, {"depth", std::to_string(order)}});
    ASSERT_EQ(served.status, 200) << served.body;
    const json answer = json::parse(served.body);
    auto built = kind == "hilbert" ? curves::hilbert_curve(order) : curves::peano_curve(order);
    ASSERT_TRUE(built);
    EXPECT_EQ(answer["segments"].get<std::uint64_t>(), built->segments);
    EXPECT_EQ(answer["segments"].get<std::uint64_t>(), kind == "hilbert" ? 1023u : 80u);
    EXPECT_EQ(answer["polylines"][0].size(), 2 * built->curve.polylines[0].points.size());
  }
}

TEST(WorkbenchCurve, BadParametersGiveTheCommandsMessages) {
  auto server = start_server();
  ASSERT_TRUE(server);
  struct Case {
    httplib::Params query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {{{"depth", "abc"}}, {"koch", "--depth", "abc"}},
      {{{"depth", "-1"}}, {"koch", "--depth", "-1"}},
      {{{"depth", "31"}}, {"koch", "--depth", "31"}},
      {{{"depth", "12"}}, {"koch", "--depth", "12"}},
      {{{"generator", "0,0 0.5"}}, {"koch", "--generator", "0,0 0.5"}},
      {{{"generator", "0,0 0.5,0.5 2,0"}}, {"koch", "--generator", "0,0 0.5,0.5 2,0"}},
      {{{"generator", "nope"}}, {"koch", "--generator", "nope"}},
      {{{"initiator", "circle"}}, {"koch", "--initiator", "circle"}},
      {{{"bump", "up"}}, {"koch", "--bump", "up"}},
      {{{"kind", "dragon"}, {"generator", "koch"}}, {"dragon", "--generator", "koch"}},
      {{{"kind", "hilbert"}, {"depth", "0"}}, {"hilbert", "--depth", "0"}},
      {{{"kind", "peano"}, {"depth", "7"}}, {"peano", "--depth", "7"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"curve"};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const Served served = get(*server, "/api/curve", c.query);
    EXPECT_EQ(served.status, 400);
    EXPECT_EQ(served.body, cli_message(args) + "\n");
  }
  EXPECT_EQ(get(*server, "/api/curve", {{"colour", "red"}}).body, "curve: unknown parameter 'colour'\n");
  EXPECT_EQ(get(*server, "/api/curve", {{"depth", "1"}, {"depth", "2"}}).body, "--depth: given more than once\n");
  EXPECT_EQ(get(*server, "/api/curve", {{"kind", "plant"}}).body,
            "curve: unknown curve 'plant'; expected one of koch, snowflake, dragon, levy, hilbert, peano\n");
}

TEST(WorkbenchCurve, TheSegmentLimitRefusesBigCurvesBeforeAnyWork) {
  auto server = start_server();
  ASSERT_TRUE(server);
  // 4^9 = 262,144 segments: within the library's limit, over the server's.
  Served served = get(*server, "/api/curve", {{"depth", "9"}});
  EXPECT_EQ(served.status, 400);
  EXPECT_EQ(served.body,
            "curve: --depth: the curve has 262144 segments, over this server's limit of 131072 for a drawn "
            "curve; choose a smaller depth\n");
  served = get(*server, "/api/curve", {{"kind", "hilbert"}, {"depth", "9"}});
  EXPECT_EQ(served.status, 400);
  EXPECT_TRUE(served.body.starts_with("curve: --depth: the curve has 262143 segments")) << served.body;
  served = get(*server, "/api/curve", {{"kind", "peano"}, {"depth", "6"}});
  EXPECT_TRUE(served.body.starts_with("curve: --depth: the curve has 531440 segments")) << served.body;
  // At the limit's side: 4^8 = 65,536 segments are served.
  served = get(*server, "/api/curve", {{"depth", "8"}});
  ASSERT_EQ(served.status, 200);
  EXPECT_EQ(json::parse(served.body)["segments"].get<std::uint64_t>(), 65536u);
}

TEST(WorkbenchTerrain, HeightmapViewAndDimensionAreTheCommands) {
  auto server = start_server();
  ASSERT_TRUE(server);
  const httplib::Params query = {{"method", "midpoint"}, {"dimension", "2.3"}, {"size", "65"},
                                 {"seed", "7"},          {"image-size", "96x54"}, {"samples", "1"}};
  const std::string view = scratch_path("workbench-terrain-view.png");
  const std::string heightmap = scratch_path("workbench-terrain-heightmap.png");
  const test::CliRun run =
      run_glint({"terrain", "--method", "midpoint", "--dimension", "2.3", "--size", "65", "--seed", "7",
                 "--image-size", "96x54", "--samples", "1", "-o", view, "--heightmap", heightmap});
  ASSERT_EQ(run.exit_status, 0) << run.err;

  const Served served_map = get(*server, "/api/terrain-heightmap.png", query);
  ASSERT_EQ(served_map.status, 200) << served_map.body;
  auto cli_map = read_png(heightmap);
  ASSERT_TRUE(cli_map);
  const auto map = decode(served_map.body, "workbench-terrain-served-heightmap.png");
  ASSERT_TRUE(std::holds_alternative<Image16>(map));
  EXPECT_TRUE(std::get<Image16>(map).samples == std::get<Image16>(*cli_map).samples);

  const Served served_view = get(*server, "/api/terrain.png", query);
  ASSERT_EQ(served_view.status, 200) << served_view.body;
  auto cli_view = read_png(view);
  ASSERT_TRUE(cli_view);
  const auto picture = decode(served_view.body, "workbench-terrain-served-view.png");
  ASSERT_TRUE(std::holds_alternative<Image8>(picture));
  EXPECT_EQ(std::get<Image8>(picture).width, 96);
  EXPECT_TRUE(std::get<Image8>(picture).samples == std::get<Image8>(*cli_view).samples)
      << "the served view differs from glint terrain -o";

  // The measured dimension: `glint dimension` on the command's heightmap.
  const Served served = get(*server, "/api/terrain", query);
  ASSERT_EQ(served.status, 200) << served.body;
  const json answer = json::parse(served.body);
  const test::CliRun measured = run_glint({"dimension", heightmap});
  ASSERT_EQ(measured.exit_status, 0) << measured.err;
  char shown[64];
  std::snprintf(shown, sizeof shown, "D = %.3f (madogram", answer["measured"]["dimension"].get<double>());
  EXPECT_NE(measured.out.find(shown), std::string::npos) << measured.out << " vs " << shown;
  const Image16& samples = std::get<Image16>(*cli_map);
  const std::vector<float> heights(samples.samples.begin(), samples.samples.end());
  auto fit = curves::surface_dimension(heights, samples.width, samples.height);
  ASSERT_TRUE(fit);
  EXPECT_EQ(answer["measured"]["dimension"].get<double>(), fit->dimension);
  EXPECT_EQ(answer["method"], "midpoint");
  char levels[96];
  std::snprintf(levels, sizeof levels, "sea level at %.4g, snow line at %.4g", answer["seaHeight"].get<double>(),
                answer["snowHeight"].get<double>());
  EXPECT_NE(run.out.find(levels), std::string::npos) << run.out << " vs " << levels;
}

TEST(WorkbenchTerrain, BadParametersGiveTheCommandsMessagesAndLimitsRefuseBigWork) {
  auto server = start_server();
  ASSERT_TRUE(server);
  struct Case {
    httplib::Params query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {{{"dimension", "3.5"}}, {"--dimension", "3.5"}},
      {{{"dimension", "abc"}}, {"--dimension", "abc"}},
      {{{"size", "abc"}}, {"--size", "abc"}},
      {{{"size", "1"}}, {"--size", "1"}},
      {{{"seed", "-1"}}, {"--seed", "-1"}},
      {{{"method", "perlin"}}, {"--method", "perlin"}},
      {{{"method", "midpoint"}, {"size", "100"}}, {"--method", "midpoint", "--size", "100"}},
      {{{"sea-level", "2"}}, {"--sea-level", "2"}},
      {{{"image-size", "0x5"}}, {"--image-size", "0x5"}},
      {{{"samples", "9"}}, {"--samples", "9"}},
      {{{"samples", "x"}}, {"--samples", "x"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"terrain", "-o", scratch_path("workbench-refused.png")};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const std::string expected = cli_message(args) + "\n";
    for (const char* endpoint : {"/api/terrain", "/api/terrain.png", "/api/terrain-heightmap.png"}) {
      const Served served = get(*server, endpoint, c.query);
      EXPECT_EQ(served.status, 400) << endpoint;
      EXPECT_EQ(served.body, expected) << endpoint;
    }
  }
  const Served big = get(*server, "/api/terrain", {{"size", "2049"}});
  EXPECT_EQ(big.status, 400);
  EXPECT_EQ(big.body, "--size: a terrain of 2049^2 samples is over this server's limit of 1025^2\n");
  const Served wide = get(*server, "/api/terrain.png", {{"size", "65"}, {"image-size", "4096x2048"}});
  EXPECT_EQ(wide.status, 400);
  EXPECT_EQ(wide.body, "--image-size: over this server's limit of 4194304 pixels a picture\n");
}

TEST(WorkbenchPlanet, ThePictureIsTheCommandsAndBadValuesItsMessages) {
  auto server = start_server();
  ASSERT_TRUE(server);
  const std::string path = scratch_path("workbench-planet.png");
  const test::CliRun run = run_glint({"planet", "--seed", "5", "--ocean", "0.5", "--clouds", "0.2", "--size",
                                      "64x64", "--samples", "1", "--subdivisions", "3", "-o", path});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const Served served = get(*server, "/api/planet.png",
                            {{"seed", "5"}, {"ocean", "0.5"}, {"clouds", "0.2"}, {"size", "64x64"}, {"samples", "1"},
                             {"subdivisions", "3"}});
  ASSERT_EQ(served.status, 200) << served.body;
  auto cli = read_png(path);
  ASSERT_TRUE(cli);
  const auto picture = decode(served.body, "workbench-planet-served.png");
  EXPECT_TRUE(std::get<Image8>(picture).samples == std::get<Image8>(*cli).samples);

  struct Case {
    httplib::Params query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {{{"ocean", "2"}}, {"--ocean", "2"}},
      {{{"dimension", "2"}}, {"--dimension", "2"}},
      {{{"seed", "abc"}}, {"--seed", "abc"}},
      {{{"seed", "4294967296"}}, {"--seed", "4294967296"}},
      {{{"snow-line", "-1"}}, {"--snow-line", "-1"}},
      {{{"subdivisions", "12"}}, {"--subdivisions", "12"}},
      {{{"size", "12"}}, {"--size", "12"}},
      {{{"samples", "0"}}, {"--samples", "0"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"planet", "-o", path};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const Served refused = get(*server, "/api/planet.png", c.query);
    EXPECT_EQ(refused.status, 400);
    EXPECT_EQ(refused.body, cli_message(args) + "\n");
  }
  const Served deep = get(*server, "/api/planet.png", {{"subdivisions", "8"}});
  EXPECT_EQ(deep.status, 400);
  EXPECT_EQ(deep.body, "--subdivisions: an icosphere level above 7 is over this server's limit\n");
  EXPECT_EQ(get(*server, "/api/planet.png", {{"atmosphere", "yes"}}).body, "--atmosphere: expected 1 or 0, got 'yes'\n");
}

TEST(WorkbenchColour, EveryModelIsTheCommandsAndBadValuesItsMessages) {
  auto server = start_server();
  ASSERT_TRUE(server);
  for (const std::string value : {"rgb:0.3,0.2,0.4", "cmyk:0.5,0,0,0.7", "hsv:200,0.5,0.5", "hsl:30,1,0.25",
                                  "hex:#ff8000", "cmy:0.1,0.9,0.4", "wavelength:550", "lab:50,80,-90"}) {
    const Served served = get(*server, "/api/colour", {{"value", value}});
    ASSERT_EQ(served.status, 200) << value << ": " << served.body;
    const json answer = json::parse(served.body);
    const test::CliRun run = run_glint({"color", value, "--all"});
    ASSERT_EQ(run.exit_status, 0) << run.err;
    std::string lines;
    for (const auto& [space, entry] : answer["spaces"].items()) lines += entry["text"].get<std::string>() + "\n";
    // Both in `glint color --all`'s order (the JSON keeps its keys sorted).
    std::vector<std::string> served_lines, cli_lines;
    std::istringstream a(lines), b(run.out);
    for (std::string line; std::getline(a, line);) served_lines.push_back(line);
    for (std::string line; std::getline(b, line);) cli_lines.push_back(line);
    std::sort(served_lines.begin(), served_lines.end());
    std::sort(cli_lines.begin(), cli_lines.end());
    EXPECT_EQ(served_lines, cli_lines) << value;
    std::string notes;
    for (const auto& note : answer["notes"]) notes += "glint: color: note: " + note.get<std::string>() + "\n";
    EXPECT_EQ(notes, run.err) << value;
  }
  // The dominant wavelength: a spectral colour's own, none for a grey or a purple.
  for (const double nm : {450.0, 500.0, 550.0, 600.0}) {
    const json answer = json::parse(
        get(*server, "/api/colour", {{"value", "wavelength:" + std::to_string(int(nm))}}).body);
    ASSERT_TRUE(answer["wavelength"].is_object()) << nm;
    EXPECT_NEAR(answer["wavelength"]["nm"].get<double>(), nm, 0.11);
  }
  const json green = json::parse(get(*server, "/api/colour", {{"value", "wavelength:530"}}).body);
  EXPECT_EQ(green["wavelength"]["band"], "green");
  EXPECT_TRUE(json::parse(get(*server, "/api/colour", {{"value", "rgb:0.5,0.5,0.5"}}).body)["wavelength"].is_null());
  EXPECT_TRUE(json::parse(get(*server, "/api/colour", {{"value", "rgb:1,0,1"}}).body)["wavelength"].is_null());
  EXPECT_EQ(json::parse(get(*server, "/api/colour", {{"value", "rgb:0.3,0.2,0.4"}}).body)["spaces"]["hsv"]["components"],
            json::parse("[270, 0.5, 0.4]"));

  for (const std::string value : {"rgb:1.5,0,0", "nope", "rgb:0.1,0.2", "cmyk:a,0,0,0", "hex:#12345", "xyz:0,0"}) {
    const Served refused = get(*server, "/api/colour", {{"value", value}});
    EXPECT_EQ(refused.status, 400) << value;
    EXPECT_EQ(refused.body, cli_message({"color", value, "--all"}) + "\n") << value;
  }
  EXPECT_EQ(get(*server, "/api/colour", {}).body,
            "color: value is required: SPACE:COMPONENTS, for example rgb:0.3,0.2,0.4\n");
}

TEST(WorkbenchPages, ArePartOfTheAppAndLinkedFromItsNav) {
  auto server = start_server();
  ASSERT_TRUE(server);
  for (const char* page : {"/fractal.html", "/fractal.js", "/colour.html", "/colour.js", "/workbench.css"})
    EXPECT_EQ(get(*server, page, {}).status, 200) << page;
  for (const char* page : {"/", "/scene.html"}) {
    const std::string body = get(*server, page, {}).body;
    EXPECT_NE(body.find("href=\"fractal.html\""), std::string::npos) << page;
    EXPECT_NE(body.find("href=\"colour.html\""), std::string::npos) << page;
  }
}

}  // namespace
}  // namespace glint::serve
