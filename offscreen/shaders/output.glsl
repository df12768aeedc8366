// The colour a sample stores: linear light (kLinear), or for display
// (kDisplay) exposure and the filmic tone map, per sample, then the square
// root, stored in 8 bits (frame_renderer.h, ColorOutput). The tone curve
// must match filmicToneMap (frame_image.cpp). Included by color.frag.glsl
// and sky.frag.glsl.
uniform bool u_display;
uniform float u_exposure;
vec3 toOutput(vec3 linear) {
  if (!u_display) return linear;
  vec3 x = u_exposure * linear;
  return sqrt(clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0));
}
