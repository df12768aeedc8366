#pragma once
// The image side of the glTF layer (liondance_gltf): what an encoded PNG or
// JPEG declares, read from its header without decoding it, so that a loader
// can refuse an image too large before any pixel is allocated.

#include <cstddef>

namespace liondance {

/// The width and height an encoded PNG or JPEG declares in its header; false
/// when the bytes are neither (or the header is malformed). Decodes nothing.
bool encodedImageSize(const unsigned char* bytes, std::size_t size, int& width, int& height);

}  // namespace liondance
