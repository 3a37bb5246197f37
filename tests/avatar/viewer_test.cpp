// The viewer's files compiled into the library, and write_viewer.
#include "avatar/viewer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace coverbal::avatar {
namespace {

namespace fs = std::filesystem;

TEST(Viewer, WritesItsFilesOrSaysHowToBuildThem) {
  const fs::path dir = fs::path(COVERBAL_BINARY_DIR) / "viewer_test_out";
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (viewer_files().empty()) {
    // Built without npm: render must say what to do.
    try {
      write_viewer(dir);
      FAIL() << "write_viewer wrote nothing and did not complain";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("scripts/setup-web.sh"), std::string::npos) << e.what();
    }
    return;
  }
  write_viewer(dir);
  for (const ViewerFile& f : viewer_files()) {
    std::ifstream in(dir / std::string(f.name), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), f.bytes) << f.name;
  }
  std::ifstream index(dir / "index.html");
  std::stringstream html;
  html << index.rdbuf();
  EXPECT_NE(html.str().find("viewer.js"), std::string::npos);  // the page loads the script beside it
  EXPECT_GT(fs::file_size(dir / "viewer.js"), 100000u);        // three.js is inside: no network at view time
  EXPECT_THROW(write_viewer(dir / "missing"), Error);
}

}  // namespace
}  // namespace coverbal::avatar
