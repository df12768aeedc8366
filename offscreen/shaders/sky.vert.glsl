// The sky where nothing was drawn, one sample a pixel: the colour buffer
// was cleared to (0, 0, 0, 0) and every drawn sample has alpha 1, so a
// resolved pixel holds its drawn samples' mean and alpha its coverage, and
// the sky goes under it: mean + (1 - coverage) x sky, which is what drawing
// the sky into the uncovered samples gives, at a quarter of the cost with 4x
// MSAA. With MSAA this pass is also the resolve: it reads the samples
// (texelFetch) and writes the single-sampled target, one full-screen pass
// where a blit and then a blended sky were two (about 4 ms a 720p frame
// less on llvmpipe, measured). With one sample the sky is blended under what
// was drawn (ONE_MINUS_DST_ALPHA, ONE). One triangle over the screen;
// horizon to zenith by the elevation of each pixel's view ray: mix(horizon,
// zenith, sqrt(max(e, 0))). The view ray is interpolated unnormalised (for
// a pinhole camera it is linear across the screen), so a pixel costs one
// normalisation.
uniform mat4 u_inverse_view_projection;
out vec3 v_ray;
void main() {
  vec2 ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  vec4 near = u_inverse_view_projection * vec4(ndc, -1.0, 1.0);
  vec4 far = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
  v_ray = far.xyz / far.w - near.xyz / near.w;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
