#version 430 core
#include "../../../../../../../../etc/passwd"
#include "../outside/secret.yaml"
out vec4 o_color;
void main() { o_color = vec4(1.0); }
