// The colour pass's vertex shader (also the depth-only programs' vertex
// shader, without the variants' defines).
// Lighting is computed per vertex (Gouraud): Lambert with one directional
// light and a sky/ground hemisphere fill, in linear space; the fragment
// shader only looks up the sun's shadow and multiplies. With MSAA,
// llvmpipe's fragment code tests depth per sample but does not skip a quad
// whose samples all fail (its source, lp_state_fs.c), and shades partly
// covered edge pixels too: at 720p with 4x MSAA the fragment shader costs
// 45 ms a frame against 23 with one sample (measured), so per-pixel normals
// and a 4-tap filter cost more than the rest of the frame (offscreen/PERFORMANCE.md). The
// meshes are tessellated finely enough that the interpolated lighting is
// smooth; the floor and plates are flat, where it is exact.
// Two-sided: a surface seen from behind (bones, discs, the cloth's inside)
// is lit on the side facing the camera.
// Compiled in variants (ColorVariant, shaders.h): LIONDANCE_SHADOWED looks
// up the sun's shadow, LIONDANCE_TEXTURED the base-colour texture. They are
// not uniform switches because llvmpipe runs both sides of a branch under a
// mask: `if (u_shadows)` still paid for the four taps where it was false
// (shadows off, 720p: 48.7 ms a frame against 37.2 with the variant,
// measured), `if (u_textured)` for a fetch.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
// Per instance (kInstanceFloats): model to world, its normal matrix, tint.
layout(location = 2) in mat4 i_model;
layout(location = 6) in mat3 i_normal_matrix;
layout(location = 9) in vec4 i_tint;
layout(location = 10) in vec2 a_uv;  // TEXCOORD_0 (0 where the part has none)
uniform vec4 u_base_color;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform mat4 u_shadow_matrix;  // world -> sun depth map [0, 1]^3
uniform vec3 u_light_direction;
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec3 u_ground;
uniform float u_normal_offset;  // metres, at grazing light
// centroid: with MSAA a pixel partly covered is shaded inside the triangle,
// not extrapolated past its edge (thin triangles would overshoot).
// The base colour is constant over a triangle, so it multiplies the light
// here: v_fill is base x fill (and the sun's share where nothing shades
// it), v_sun base x sun: two inputs fewer, and each costs llvmpipe set-up
// per triangle and interpolation per pixel.
centroid out vec3 v_fill;
#ifdef LIONDANCE_SHADOWED
centroid out vec3 v_sun;
out vec3 v_shadow;
#endif
#ifdef LIONDANCE_TEXTURED
out vec2 v_uv;
#endif
void main() {
#ifdef LIONDANCE_TEXTURED
  v_uv = a_uv;
#endif
  vec4 world = i_model * vec4(a_position, 1.0);
  vec3 n = normalize(i_normal_matrix * a_normal);
  if (dot(n, u_eye - world.xyz) < 0.0) n = -n;
  vec3 base = u_base_color.rgb * i_tint.rgb;
  vec3 fill = base * mix(u_ground, u_ambient, 0.5 + 0.5 * n.z);
  float c = dot(n, u_light_direction);
  vec3 sun = base * (u_light_color * max(c, 0.0));
#ifndef LIONDANCE_SHADOWED
  v_fill = fill + sun;
#else
  v_fill = fill;
  v_sun = sun;
  // Normal offset: the depth map is looked up a little off the surface,
  // towards the light side, by up to u_normal_offset where the light grazes
  // it (sin of the angle), nothing where it faces the light.
  vec3 towards = c < 0.0 ? -n : n;
  float grazing = sqrt(max(1.0 - c * c, 0.0));
  v_shadow = (u_shadow_matrix * vec4(world.xyz + towards * (u_normal_offset * grazing), 1.0)).xyz;
#endif
  gl_Position = u_view_projection * world;
}
