#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

TEST(Cli, VersionAndHelp) {
  CliRun version = run_glint({"--version"});
  EXPECT_EQ(version.exit_status, 0);
  EXPECT_EQ(version.out.rfind("glint ", 0), 0u) << version.out;

  CliRun help = run_glint({"--help"});
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_NE(help.out.find("help"), std::string::npos);
}

TEST(Cli, UnknownCommandIsBadUsage) {
  CliRun run = run_glint({"no-such-command"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << run.err;
}

// Under mpirun every rank runs the command; the root alone reports, even
// before the command starts its MPI session.
TEST(Cli, OnlyTheLaunchersFirstRankReportsBadInput) {
  setenv("OMPI_COMM_WORLD_RANK", "1", 1);
  const CliRun other = run_glint({"no-such-command"});
  setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  const CliRun root = run_glint({"no-such-command"});
  unsetenv("OMPI_COMM_WORLD_RANK");
  EXPECT_EQ(other.exit_status, 2);
  EXPECT_EQ(other.err, "");
  EXPECT_EQ(root.exit_status, 2);
  EXPECT_EQ(root.err.rfind("glint: unknown command", 0), 0u) << root.err;
}

TEST(Cli, HelpForUnknownTopic) {
  CliRun run = run_glint({"help", "nothing-here"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("no command named"), std::string::npos);
}

// Every command's help states its memory bound: a "Memory:" line with a
// figure, or "constant" where nothing grows with the options. The list is
// the one `glint --help` gives, so a new command cannot be left out.
TEST(Cli, EveryCommandsHelpStatesItsMemoryBound) {
  const CliRun all = run_glint({"--help"});
  ASSERT_EQ(all.exit_status, 0);
  const std::string subcommands = all.out.substr(all.out.find("Subcommands:"));
  std::vector<std::string> names;
  std::istringstream lines(subcommands);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (words >> name && name != "help") names.push_back(name);
  }
  ASSERT_GE(names.size(), 12u) << subcommands;
  for (const std::string& name : names) {
    const CliRun help = run_glint({"help", name});
    ASSERT_EQ(help.exit_status, 0) << name;
    const auto memory = help.out.find("Memory: ");
    ASSERT_NE(memory, std::string::npos) << "glint help " << name << " states no memory bound:\n" << help.out;
    const std::string bound = help.out.substr(memory, help.out.find('\n', memory) - memory);
    EXPECT_TRUE(bound.find(" MB") != std::string::npos || bound.find(" GB") != std::string::npos ||
                bound.find("constant") != std::string::npos)
        << name << ": " << bound;
  }
}

}  // namespace
}  // namespace glint::test
