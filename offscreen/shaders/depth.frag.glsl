// Depth only: the sun's map (the shadow pass) and the depth that is read
// back (the resolve pass), with color.vert.glsl. Colour is resolved by the
// sky pass (the mean of the samples, in linear light for the linear target).
// Depth cannot be averaged (an edge would get a surface that is not there)
// and a depth blit keeps a sample of the driver's choosing; a shader that
// reads the samples costs llvmpipe more than drawing again. So the depth
// that is read back comes from a depth-only pass without multisampling: the
// depth at each pixel's centre.
void main() {}
