// The confinement rule for paths and URIs: resolved like the system opens
// them (.., symbolic links), compared component by component.

#include "liondance/base/confined_path.h"

#include <gtest/gtest.h>

#include <fstream>

namespace liondance {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path dir =
      fs::path(::testing::TempDir()) /
      ("confined_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir / "assets" / "sub");
  fs::create_directories(dir / "outside");
  std::ofstream(dir / "outside" / "secret.bin") << "x";
  std::ofstream(dir / "assets" / "mesh.bin") << "x";
  return dir;
}

TEST(ConfinedPath, InsideIsComparedByComponentNotByPrefix) {
  const fs::path dir = scratch();
  fs::create_directories(dir / "assetsX");
  EXPECT_TRUE(isInside(dir / "assets" / "mesh.bin", dir / "assets"));
  EXPECT_TRUE(isInside(dir / "assets" / "sub" / ".." / "mesh.bin", dir / "assets"));
  EXPECT_TRUE(isInside(dir / "assets" / "not_yet_there.bin", dir / "assets"));
  EXPECT_FALSE(isInside(dir / "assetsX" / "mesh.bin", dir / "assets"));
  EXPECT_FALSE(isInside(dir / "assets" / ".." / "outside" / "secret.bin", dir / "assets"));
  EXPECT_EQ(folderHolding(dir / "outside" / "secret.bin", {dir / "assets", dir / "outside"}), 1);
  EXPECT_EQ(folderHolding(dir / "secret.bin", {dir / "assets", dir / "outside"}), -1);
}

TEST(ConfinedPath, SymbolicLinksAreFollowed) {
  const fs::path dir = scratch();
  fs::create_directory_symlink(dir / "outside", dir / "assets" / "link");
  fs::create_symlink(dir / "outside" / "secret.bin", dir / "assets" / "file_link.bin");
  fs::create_symlink(dir / "assets" / "mesh.bin", dir / "assets" / "sub" / "inner_link.bin");
  EXPECT_FALSE(isInside(dir / "assets" / "link" / "secret.bin", dir / "assets"));
  EXPECT_FALSE(isInside(dir / "assets" / "file_link.bin", dir / "assets"));
  EXPECT_TRUE(isInside(dir / "assets" / "sub" / "inner_link.bin", dir / "assets"));
  // The folder itself reached through a link is still the folder.
  fs::create_directory_symlink(dir / "assets", dir / "assets_link");
  EXPECT_TRUE(isInside(dir / "assets_link" / "mesh.bin", dir / "assets"));
}

TEST(ConfinedPath, UrisOutsideTheFolderAreNamedWithTheReason) {
  const fs::path dir = scratch();
  const fs::path assets = dir / "assets";
  fs::create_directory_symlink(dir / "outside", assets / "link");
  EXPECT_EQ(uriOutsideFolder("data:application/octet-stream;base64,AAAA", assets), "");
  EXPECT_EQ(uriOutsideFolder("mesh.bin", assets), "");
  EXPECT_EQ(uriOutsideFolder("sub/../mesh.bin", assets), "");
  EXPECT_EQ(uriOutsideFolder("sub/missing.png", assets), "");  // the reader reports it missing
  EXPECT_NE(uriOutsideFolder("../../../../etc/passwd", assets).find("outside the asset's folder"),
            std::string::npos);
  EXPECT_NE(uriOutsideFolder("link/secret.bin", assets).find("outside the asset's folder"),
            std::string::npos);
  EXPECT_NE(uriOutsideFolder("/etc/passwd", assets).find("absolute path"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("\\\\server\\share\\x.bin", assets).find("absolute path"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("http://example.com/x.bin", assets).find("scheme"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("file:///etc/passwd", assets).find("scheme"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("C:/x.bin", assets).find("scheme"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("~/x.bin", assets).find("not expanded"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("$HOME/x.bin", assets).find("not expanded"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("%2e%2e/outside/secret.bin", assets).find("once percent-decoded"),
            std::string::npos);
  EXPECT_NE(uriOutsideFolder("%2Fetc%2Fpasswd", assets).find("absolute path"), std::string::npos);
  EXPECT_NE(uriOutsideFolder("", assets), "");
}

}  // namespace
}  // namespace liondance
