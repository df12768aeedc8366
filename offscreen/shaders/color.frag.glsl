// The colour pass's fragment shader, in the variants of color.vert.glsl.
// The sun's shadow, percentage-closer: 4 taps at +-0.5 texel, each a
// hardware bilinear 2x2 comparison, so a 3x3-texel tent filter (one tap
// costs as much with MSAA here and speckles where the cloth shades itself).
#include "output.glsl"
centroid in vec3 v_fill;
#ifdef LIONDANCE_TEXTURED
in vec2 v_uv;
uniform sampler2D u_base_texture;
#endif
#ifdef LIONDANCE_SHADOWED
centroid in vec3 v_sun;
in vec3 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;  // 1 / map size
uniform float u_shadow_fade;   // where the map's edge fade starts (1: none), see kShadowReach
#endif
layout(location = 0) out vec4 o_color;
void main() {
  vec3 light = v_fill;
#ifdef LIONDANCE_SHADOWED
  {
    vec2 d = vec2(0.5 * u_shadow_texel);
    float visible = 0.25 * (texture(u_shadow_map, vec3(v_shadow.xy + vec2(-d.x, -d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(d.x, -d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(-d.x, d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(d.x, d.y), v_shadow.z)));
    if (u_shadow_fade < 1.0) {
      vec2 e = abs(v_shadow.xy - 0.5) * 2.0;
      visible = mix(visible, 1.0, smoothstep(u_shadow_fade, 1.0, max(e.x, e.y)));
    }
    light += v_sun * visible;
  }
#endif
#ifdef LIONDANCE_TEXTURED
  light *= texture(u_base_texture, v_uv).rgb;
#endif
  o_color = vec4(toOutput(light), 1.0);
}
