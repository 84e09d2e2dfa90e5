// What the commands read, checked end to end: every refusal is exit status 2
// with one line "glint: ..." naming the option or file and the cause, and
// nothing on standard output; input never reaches the terminal raw.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Exit status 2, one line on standard error holding `part`, no output.
void expect_refused(const std::vector<std::string>& args, const std::string& part) {
  const CliRun run = run_glint(args);
  std::string command;
  for (const std::string& arg : args) command += arg + " ";
  EXPECT_EQ(run.exit_status, 2) << command << "\n" << run.err;
  EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << command << "\n" << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << command << ": not one line:\n" << run.err;
  EXPECT_NE(run.err.find(part), std::string::npos) << command << "\n" << run.err;
  EXPECT_EQ(run.out, "") << command;
}

TEST(InputCli, NegativeEmptyOrHugeValuesAreRefusedNotReplacedByDefaults) {
  const std::string png = scratch_path("input-refused.png");
  expect_refused({"curve", "koch", "--depth", "-1"}, "--depth: expected a whole number from 0 to");
  expect_refused({"mandelbrot", "--iterations", "-1", "-o", png}, "--iterations: expected a whole number from 1 to");
  expect_refused({"mandelbrot", "--size", "", "-o", png}, "--size: must not be empty");
  expect_refused({"planet", "--size", "", "-o", png}, "--size: must not be empty");
  expect_refused({"profile", "--seed", "-1"},
                 "--seed: expected a whole number from 0 to 18446744073709551615, got '-1'");
  expect_refused({"profile", "--seed", "99999999999999999999"}, "--seed: expected a whole number");
  expect_refused({"terrain", "--seed", "-1", "-o", png}, "--seed");
  expect_refused({"profile", "--points", "-5"}, "--points");
  expect_refused({"info", "--threads", "-1", "x.obj"}, "--threads");
  expect_refused({"dimension", "--min-frequency", "nan", "x.png"}, "--min-frequency: expected a finite number");
  expect_refused({"dimension", "--max-scale", "inf", "x.csv"}, "--max-scale");
  expect_refused({"terrain", "--amplitude", "nan", "-o", png}, "--amplitude");
  EXPECT_FALSE(fs::exists(png));
}

TEST(InputCli, AnAmplitudePastTheRangeOfADoubleIsRefused) {
  const std::string out = scratch_path("input-huge-profile.csv");
  fs::remove(out);
  expect_refused({"profile", "--amplitude", "1e308", "-o", out}, "the heights pass the largest double");
  EXPECT_FALSE(fs::exists(out));
}

TEST(InputCli, CoordinatesNearTheLargestDoubleAreNotDrawnAsInfinity) {
  const std::string svg = scratch_path("input-huge-curve.svg");
  fs::remove(svg);
  const CliRun run = run_glint({"curve", "koch", "--initiator", "0,0 1e308,0", "--depth", "0", "-o", svg});
  EXPECT_NE(run.exit_status, 0);
  EXPECT_NE(run.err.find("the curve's coordinates pass 1e300, too large to draw"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(svg));
}

TEST(InputCli, SizesSayTheirCause) {
  const std::string png = scratch_path("input-size.png");
  const CliRun zeros = run_glint({"mandelbrot", "--size", "0000064x48", "--iterations", "20", "-o", png});
  EXPECT_EQ(zeros.exit_status, 0) << zeros.err;
  expect_refused({"mandelbrot", "--size", "99999x48", "-o", png}, "--size: 99999x48 is over the limit of 32768");
  expect_refused({"mandelbrot", "--size", "64by48", "-o", png}, "--size: expected WIDTHxHEIGHT");
  expect_refused({"planet", "--size", "0x48", "-o", png}, "--size: 0x48 has a side of 0 pixels");
}

TEST(InputCli, SamplingErrorsNameTheKeyOfTheChosenMethod) {
  const std::string out = scratch_path("input-nurbs.obj");
  const std::vector<std::string> curve = {"mesh",    "nurbsCurve", "--order",         "2",
                                          "--knots", "[0,0,1,1]",  "--controlPoints", "[[0,0,0],[1e6,0,0]]",
                                          "-o",      out};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = curve;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_refused(with({"--sampling", "domainDistance", "--steps", "1e9"}), "glint: --steps: ");
  expect_refused(with({"--sampling", "pathLength", "--tolerance", "1e-9"}), "glint: --tolerance: ");
}

TEST(InputCli, AnUnknownCommandIsNamed) {
  expect_refused({"frobnicate"}, "unknown command 'frobnicate'; run 'glint --help' for the list");
}

TEST(InputCli, DevicesAreNotFilesAndMissingFilesAreMissing) {
  expect_refused({"info", "/dev/zero"}, "/dev/zero: cannot open: not a regular file (a device, pipe or socket)");
  expect_refused({"info", scratch_path("input-missing.obj")}, "cannot open: no such file");
  const std::string zero = scratch_path("input-zero.csv");
  fs::remove(zero);
  fs::create_symlink("/dev/zero", zero);  // a name that looks like a curve file
  expect_refused({"dimension", zero}, zero + ": cannot open: not a regular file");
}

TEST(InputCli, ConfineRefusesFilesOutsideTheModelsFolder) {
  const fs::path folder = fs::path(scratch_path("input-confine"));
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "escape.obj")
      << "mtllib ../../../../../../../../etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expect_refused({"info", "--confine", (folder / "escape.obj").string()},
                 "material library '../../../../../../../../etc/passwd' is outside the model's folder");
  // Without --confine the file is opened, found to be no MTL, and none of its lines is shown.
  const CliRun open = run_glint({"info", (folder / "escape.obj").string()});
  EXPECT_EQ(open.exit_status, 2);
  EXPECT_NE(open.err.find("/etc/passwd:1:1: not a material library"), std::string::npos) << open.err;
  EXPECT_EQ(open.err.find("root"), std::string::npos) << open.err;
}

// Finite input whose result is not: refused as bad input (exit 2) naming
// what it came from, before any file is written.
TEST(InputCli, CoordinatesPastTheLargestDoubleAreRefusedAsInput) {
  const std::string dir = fresh_folder("input-huge-curve");
  for (const std::string ext : {".svg", ".png", ".csv"}) {
    const std::string out = dir + "/c" + ext;
    expect_refused({"curve", "koch", "--initiator", "0,0 1e308,0", "--depth", "1", "-o", out},
                   ext == ".csv" ? "curve: --initiator: the curve's length passes the largest double"
                                 : "curve: --initiator: the curve's coordinates pass 1e300, too large to draw");
  }
  expect_refused({"curve", "koch", "--initiator", "0,0 1e308,0", "--depth", "1"},
                 "curve: --initiator: the curve's length passes the largest double");
  expect_refused({"curve", "koch", "--initiator", "-1.7e308,0 1.7e308,0", "--depth", "1"},
                 "curve: --initiator: the curve's coordinates pass the largest double");
  // Within a double and under 1e300: drawn.
  const CliRun svg = run_glint({"curve", "koch", "--initiator", "0,0 1e150,0", "--depth", "1", "-o", dir + "/d.svg"});
  EXPECT_EQ(svg.exit_status, 0) << svg.err;
  expect_refused({"profile", "--amplitude", "1e300", "-o", dir + "/p.svg"},
                 "profile: --amplitude or --control: the profile passes 1e300, too large to draw");
  expect_refused({"profile", "--control", "0,0 1e301,1", "-o", dir + "/p.png"}, "--control");
  EXPECT_FALSE(fs::exists(dir + "/c.svg"));
  EXPECT_FALSE(fs::exists(dir + "/p.svg"));
}

TEST(InputCli, RenderConfineRefusesFilesOutsideTheScenesFolder) {
  const fs::path folder = fs::path(fresh_folder("input-render-confine"));
  fs::create_directories(folder / "scene" / "models");
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(folder / "outside.obj") << triangle;
  // A material library that exists, outside the scene's folder (however deep the checkout is).
  std::ofstream(folder / "secret.mtl") << "newmtl s\nKd 1 0 0\n";
  std::ofstream(folder / "scene" / "models" / "escape.obj") << "mtllib ../../secret.mtl\n" + triangle;
  std::ofstream(folder / "scene" / "a.json") << R"({"objects": [{"type": "mesh", "file": "../outside.obj"}]})";
  std::ofstream(folder / "scene" / "b.json") << R"({"objects": [{"type": "mesh", "file": "models/escape.obj"}]})";
  const std::string png = (folder / "out.png").string();
  const std::string a = (folder / "scene" / "a.json").string(), b = (folder / "scene" / "b.json").string();
  expect_refused({"render", "--confine", a, "-o", png},
                 a + ": objects[0].file: \"../outside.obj\" is outside the scene's folder; refused (reading is "
                     "confined to it)");
  expect_refused({"render", "--confine", b, "-o", png},
                 b + ": objects[0].file: " + (folder / "scene").string() +
                     "/models/escape.obj:1:1: material library '../../secret.mtl' is outside the "
                     "folder '" +
                     (folder / "scene").string() + "'");
  EXPECT_FALSE(fs::exists(png));
  // Without --confine the model outside is read.
  const CliRun open = run_glint({"render", a, "-o", png});
  EXPECT_EQ(open.exit_status, 0) << open.err;
  EXPECT_TRUE(fs::exists(png));
}

TEST(InputCli, MeshConfineRefusesFilesOutsideTheModelsFolder) {
  const fs::path folder = fs::path(fresh_folder("input-mesh-confine"));
  std::ofstream(folder / "escape.obj") << "mtllib ../secret.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(folder.parent_path() / "secret.mtl") << "newmtl s\nKd 1 0 0\n";
  const std::string out = (folder / "out.ply").string();
  expect_refused({"mesh", "mesh", "--file", (folder / "escape.obj").string(), "--confine", "-o", out},
                 "--file: " + (folder / "escape.obj").string() +
                     ":1:1: material library '../secret.mtl' is outside the model's folder; refused");
  EXPECT_FALSE(fs::exists(out));
  const CliRun open = run_glint({"mesh", "mesh", "--file", (folder / "escape.obj").string(), "-o", out});
  EXPECT_EQ(open.exit_status, 0) << open.err;
}

TEST(InputCli, InputCannotForgeLinesOrSendEscapes) {
  const std::string obj = write("input-escape.obj", "v 0 0 \x1b[2J\x1b]0;owned\x07\nglint: forged\n");
  const CliRun run = run_glint({"info", obj});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err.find('\x1b'), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\x07'), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
  EXPECT_NE(run.err.find("malformed number '\\x1B[2J\\x1B]0;owned\\x07'"), std::string::npos) << run.err;

  const std::string names =
      write("input-names.obj", "o \x1b[31mred\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nbad\x1b[K 1\n");
  const CliRun info = run_glint({"info", names});
  EXPECT_EQ(info.exit_status, 0) << info.err;
  EXPECT_EQ(info.out.find('\x1b'), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("objects      1: \\x1B[31mred"), std::string::npos) << info.out;

  const std::string long_token = write("input-long.obj", "v 0 0 " + std::string(5'000'000, '9') + "z\n");
  const CliRun cut = run_glint({"info", long_token});
  EXPECT_EQ(cut.exit_status, 2);
  EXPECT_LT(cut.err.size(), 300u) << cut.err.substr(0, 300);
}

TEST(InputCli, AByteOrderMarkIsNotAPoint) {
  const std::string points = "0,0\n1,0.3\n2,-0.2\n3,0.5\n4,0.1\n5,0.6\n6,-0.1\n7,0.4\n8,0.2\n9,0.7\n";
  const std::string plain = write("input-plain.csv", points);
  const std::string marked = write("input-bom.csv", "\xef\xbb\xbf" + points);
  const CliRun a = run_glint({"dimension", plain});
  const CliRun b = run_glint({"dimension", marked});
  ASSERT_EQ(a.exit_status, 0) << a.err;
  ASSERT_EQ(b.exit_status, 0) << b.err;
  EXPECT_EQ(a.out.substr(a.out.find('\n')), b.out.substr(b.out.find('\n'))) << "the same points, the same D";

  const std::string location =
      write("input-bom-location.txt", "\xef\xbb\xbfRe: -0.75\nIm: 0\nZoom: 1\nIterations: 50\n");
  const CliRun view = run_glint(
      {"mandelbrot", "--location", location, "--size", "16x12", "-q", "-o", scratch_path("input-bom-location.png")});
  EXPECT_EQ(view.exit_status, 0) << view.err;
}

TEST(InputCli, AShapeImageIsMeasuredFromItsHeader) {
  // The header claims 20000 x 20000; nothing past it is decoded.
  auto be32 = [](unsigned v) {
    return std::string{char(v >> 24), char(v >> 16 & 255), char(v >> 8 & 255), char(v & 255)};
  };
  std::string ihdr = "IHDR" + be32(20000) + be32(20000) + std::string("\x08\0\0\0\0", 5);
  unsigned crc = 0xFFFFFFFFu;
  for (const char c : ihdr) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  // IDAT's bytes are never inflated; IEND's CRC is fixed.
  const std::string bomb =
      write("input-bomb.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(~crc) + be32(2) + "IDAT" +
                                  std::string(2, '\0') + be32(0x12345678) + be32(0) + "IEND" + be32(0xAE426082));
  expect_refused({"terrain", "--size", "65", "--shape", bomb, "--heightmap", scratch_path("input-unused.png")},
                 "at most 65536 of them (256 x 256), got 20000 x 20000");
  expect_refused({"dimension", bomb}, "image is too large (20000 x 20000; the limit is 67108864 pixels)");
}

TEST(InputCli, AModelTextureThatCannotBeReadIsAWarning) {
  const fs::path folder = fs::path(scratch_path("input-texture"));
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "quad.mtl") << "newmtl paint\nKd 1 1 1\nmap_Kd missing.png\n";
  std::ofstream(folder / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl paint\nf 1/1 2/2 3/3 4/4\n";
  std::ofstream(folder / "scene.json")
      << R"({"image": {"width": 32, "height": 24}, "camera": {"eye": [0, 0, 4], "center": [0, 0, 0], "up": [0, 1, 0]},)"
      << R"( "objects": [{"type": "mesh", "file": "quad.obj"}]})";
  const std::string out = (folder / "scene.png").string();
  const CliRun run = run_glint({"render", (folder / "scene.json").string(), "-o", out});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(run.err.find("glint: warning: " + (folder / "missing.png").string() +
                         ": cannot open: no such file (map_Kd of material 'paint'): drawn untextured"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace glint::test
