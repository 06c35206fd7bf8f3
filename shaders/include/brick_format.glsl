// The compact brick format's encoders (core/reference/brick_format.hpp, whose packRgb9e5 and
// packOpacity16 do the same float operations, so the CPU reference is exact): the filter writes
// their codes through integer views of the RGB9_E5 and R16 pools (gpu/octree/brick_pool.hpp).

// RGB9_E5 of rgb, GL 4.6 section 8.5.2 (N = 9, B = 15): channels clamped to [0, 65408] (NaN to
// 0), red in bits 0..8, green 9..17, blue 18..26, the shared exponent 27..31. Products with
// powers of two are exact, so floor(x + 0.5) is the only rounding.
float brickClampChannel(float c) { return c > 0.0 ? min(c, 65408.0) : 0.0; }

uint brickMantissa(float v, int exponent) {
    precise float scaled = ldexp(v, 24 - exponent);
    precise float shifted = scaled + 0.5;
    return uint(floor(shifted));
}

uint packRgb9e5(vec3 rgb) {
    const vec3 c = vec3(brickClampChannel(rgb.r), brickClampChannel(rgb.g), brickClampChannel(rgb.b));
    const float maxc = max(c.r, max(c.g, c.b));
    // floor(log2(maxc)) from the bits: -127 for 0 and the subnormals, below the clamp's -16.
    int exponent = max(-16, int(bitfieldExtract(floatBitsToUint(maxc), 23, 8)) - 127) + 16;
    if (brickMantissa(maxc, exponent) == 512u) exponent += 1;
    return brickMantissa(c.r, exponent) | (brickMantissa(c.g, exponent) << 9) |
           (brickMantissa(c.b, exponent) << 18) | (uint(exponent) << 27);
}

// The 16-bit code of an opacity: floor(clamp(a, 0, 1) 65535 + 0.5), the product rounded first
// (precise: no fused multiply-add), as packOpacity16.
uint packOpacity16(float opacity) {
    const float a = opacity > 0.0 ? min(opacity, 1.0) : 0.0;
    precise float scaled = a * 65535.0;
    precise float shifted = scaled + 0.5;
    return uint(floor(shifted));
}
