#version 450 core
// The traced image, scaled to the window and sRGB-encoded as core/io/image.cpp's linearToSrgb
// writes a PNG; the split view takes its right half from the second image.
layout(binding = 0) uniform sampler2D uLeft;
layout(binding = 1) uniform sampler2D uRight;
// The window's size and the split: `uPresent`, a PresentParams.
#include "shared/present_params.h"

in vec2 vUv;
layout(location = 0) out vec4 outColor;

float linearToSrgb(float linear) {
    if (!(linear > 0.0)) return 0.0;
    const float c = min(linear, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

void main() {
    // Pixel columns x < width / 2 show the left image (as ViewSession::readImage composes it);
    // column width / 2 is the divider.
    const int x = int(gl_FragCoord.x);
    const int middle = int(uPresent.windowSize.x) / 2;
    vec3 c;
    if (uPresent.split != 0 && x == middle)
        c = vec3(1.0);
    else if (uPresent.split != 0 && x > middle)
        c = texture(uRight, vUv).rgb;
    else
        c = texture(uLeft, vUv).rgb;
    outColor = vec4(linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b), 1.0);
}
