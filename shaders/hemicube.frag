#version 450 core
// Back faces still occlude (they win the depth test) but receive nothing: they write id 0.

flat in uint v_id;
layout(location = 0) out uint o_id;

void main() { o_id = gl_FrontFacing ? v_id : 0u; }
