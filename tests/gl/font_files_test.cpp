// Where the headless GLUT looks for its fonts: $GLINT_DATA_DIR first, the
// install prefix's data folder, then where CMake found them.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include <glint/glut/font_files.h>

namespace {

class FontFiles : public testing::Test {
 protected:
  void SetUp() override {
    data_ = std::filesystem::temp_directory_path() / ("glint-font-files-" + std::to_string(::getpid()));
    std::filesystem::create_directories(data_ / "fonts");
    std::ofstream(data_ / "fonts" / "rowmans.jhf") << "not a font";
  }
  void TearDown() override {
    unsetenv(glint::glut::data_dir_variable);
    std::filesystem::remove_all(data_);
  }
  std::filesystem::path data_;
};

TEST_F(FontFiles, TheDataDirectoryVariableComesFirst) {
  setenv(glint::glut::data_dir_variable, data_.c_str(), 1);
  const auto folders = glint::glut::font_search_path();
  ASSERT_FALSE(folders.empty());
  EXPECT_EQ(folders.front(), (data_ / "fonts").string());
  const auto found = glint::glut::find_font_file("rowmans.jhf");
  ASSERT_TRUE(found) << found.error().message();
  EXPECT_EQ(*found, (data_ / "fonts" / "rowmans.jhf").string());
}

TEST_F(FontFiles, TheInstallPrefixsDataFolderIsSearched) {
  const auto folders = glint::glut::font_search_path();
  bool under_share = false;
  for (const std::string& folder : folders) under_share |= folder.ends_with("share/glint/fonts");
  EXPECT_TRUE(under_share);
}

TEST_F(FontFiles, AMissingFontNamesEveryPathTried) {
  setenv(glint::glut::data_dir_variable, data_.c_str(), 1);
  const auto found = glint::glut::find_font_file("no-such-font.pcf.gz");
  ASSERT_FALSE(found);
  const std::string message = found.error().message();
  EXPECT_NE(message.find("no-such-font.pcf.gz"), std::string::npos);
  for (const std::string& folder : glint::glut::font_search_path())
    EXPECT_NE(message.find(folder + "/no-such-font.pcf.gz"), std::string::npos) << message;
}

}  // namespace
