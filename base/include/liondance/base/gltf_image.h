#pragma once
// The image side of the glTF layer (liondance_gltf): what an encoded PNG or
// JPEG declares, read from its header without decoding it, so that a loader
// can refuse an image too large before any pixel is allocated; and the PNG
// encoder the GLB writer embeds textures with.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace liondance {

/// The width and height an encoded PNG or JPEG declares in its header; false
/// when the bytes are neither (or the header is malformed). Decodes nothing.
bool encodedImageSize(const unsigned char* bytes, std::size_t size, int& width, int& height);

/// `rgba` (4 × width × height bytes, rows top first) as a PNG file's bytes
/// (stb_image_write, zlib level 8): the same pixels give the same bytes.
/// std::invalid_argument when the sizes do not match; std::runtime_error
/// when the encoder fails.
std::string encodePng(int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace liondance
