#version 430 core
in vec3 in_position;
in vec3 aPos;
uniform mat4 model;
void main() { gl_Position = model * vec4(in_position + aPos, 1.0); }
