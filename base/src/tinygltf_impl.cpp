// The single tinygltf implementation of the program, and the single
// stb_image implementation under it: the glTF writer (glb_writer.cpp) and the
// renderer's loader use them. tinygltf's configuration macros (no image
// writer) are PUBLIC compile definitions of liondance_gltf, so every file that
// includes tiny_gltf.h agrees with this one; stb_image's are here alone.
//
// stb_image decodes PNG and JPEG only (the two image formats of glTF 2.0),
// reads no files itself (tinygltf hands it bytes). The loader
// (offscreen/src/gltf_model.cpp) caps an image's size from its header,
// through encodedImageSize, before asking for a decode.
//
// stb_image_write (PNG only, no files: it hands bytes back) encodes the
// textures the GLB writer embeds (encodePng). tinygltf's own image writer
// stays off (TINYGLTF_NO_STB_IMAGE_WRITE): images go in as PNG bytes.
#include "liondance/base/gltf_image.h"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace liondance {

bool encodedImageSize(const unsigned char* bytes, std::size_t size, int& width, int& height) {
  if (bytes == nullptr || size == 0 || size > static_cast<std::size_t>(INT32_MAX)) return false;
  // PNG: the IHDR chunk, read here because stb_image's own header check
  // refuses images of more than 2^30 bytes without saying how large they are.
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 24 && std::memcmp(bytes, kPng, 8) == 0 && std::memcmp(bytes + 12, "IHDR", 4) == 0) {
    auto big = [bytes](std::size_t at) {
      return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
             (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
    };
    const std::uint32_t w = big(16), h = big(20);
    if (w == 0 || h == 0 || w > INT32_MAX || h > INT32_MAX) return false;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return true;
  }
  int components = 0;
  return stbi_info_from_memory(bytes, static_cast<int>(size), &width, &height, &components) != 0;
}

namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encodePng(int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != 4 * static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("encodePng: the pixels do not match " + std::to_string(width) + "x" +
                                std::to_string(height) + " RGBA");
  std::string out;
  if (stbi_write_png_to_func(appendBytes, &out, width, height, 4, rgba.data(), 4 * width) == 0)
    throw std::runtime_error("cannot encode a " + std::to_string(width) + "x" + std::to_string(height) +
                             " PNG");
  return out;
}

}  // namespace liondance
