#version 450 core
// Writes linear radiance into the floating-point target; exposure and sRGB come later, in
// display.frag, so the same target serves EXR output and the screen.

in vec3 v_radiance;
layout(location = 0) out vec4 o_radiance;

void main() { o_radiance = vec4(v_radiance, 1.0); }
