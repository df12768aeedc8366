// The single tinygltf implementation of the program: the glTF writer
// (glb_writer.cpp) and the renderer's loader use it. The configuration macros
// (no image codecs) are PUBLIC compile definitions of liondance_gltf, so every
// file that includes tiny_gltf.h agrees with this one.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
