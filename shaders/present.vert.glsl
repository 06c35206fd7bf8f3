#version 450 core
// A triangle that covers the viewport (present.frag.glsl shades it).
out vec2 vUv;

void main() {
    const vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
