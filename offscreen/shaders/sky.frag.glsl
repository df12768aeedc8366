// The sky and, with MSAA, the resolve (sky.vert.glsl). LIONDANCE_SAMPLES
// (defined with MSAA): the samples to resolve.
#include "output.glsl"
in vec3 v_ray;
uniform vec3 u_horizon;
uniform vec3 u_zenith;
#ifdef LIONDANCE_SAMPLES
uniform sampler2DMS u_drawn;
#endif
layout(location = 0) out vec4 o_color;
void main() {
  float e = normalize(v_ray).z;
  vec3 sky = toOutput(mix(u_horizon, u_zenith, sqrt(max(e, 0.0))));
#ifdef LIONDANCE_SAMPLES
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 drawn = vec4(0.0);
  for (int i = 0; i < LIONDANCE_SAMPLES; ++i) drawn += texelFetch(u_drawn, pixel, i);
  drawn *= 1.0 / float(LIONDANCE_SAMPLES);
  o_color = vec4(drawn.rgb + (1.0 - drawn.a) * sky, 1.0);
#else
  o_color = vec4(sky, 1.0);
#endif
}
