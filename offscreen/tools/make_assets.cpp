// liondance_assets DIR: writes the default meshes (default_assets.h) as .glb
// files into DIR (the repository keeps them under scenes/assets). The same
// program always writes the same bytes.

#include <cstdio>
#include <exception>
#include <filesystem>

#include "default_assets.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: liondance_assets DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    for (const liondance::DefaultAsset& asset : liondance::defaultAssets()) {
      const std::string path = (dir / asset.file).string();
      liondance::saveModel(path, asset.make());
      std::printf("%s\n", path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liondance_assets: %s\n", e.what());
    return 3;
  }
  return 0;
}
