#version 430 core
layout(location = 0) out uvec4 o_id;  // an id: right for an r8ui target, wrong for a float one
void main() { o_id = uvec4(7u); }
