#version 450 core
// Hemicube id pass: every receiver drawn with its id, so each cell of the hemicube knows which
// element (or patch) it sees.

layout(location = 0) in vec3 a_position;
layout(location = 1) in uint a_id;  // receiver index + 1; 0 means "nothing"

uniform mat4 u_view_projection;

flat out uint v_id;

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_id = a_id;
}
