// The single tinygltf implementation of the program: the animator writes
// .glb files with it and the renderer reads them with it. The configuration
// macros (no image codecs) are compile definitions of liondance_animator, so
// every file that includes tiny_gltf.h through it agrees.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
