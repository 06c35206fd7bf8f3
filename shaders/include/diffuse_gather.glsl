// The indirect diffuse gather of a surface (needs orthonormal_basis.glsl and cone_tracing.glsl):
// one cone along the normal n and count - 1 tilted by `tilt` at even azimuths, weighted by the
// cosine of their tilt and normalised (a cosine-weighted quadrature of the hemisphere, so that
// a uniform radiance L gives irradiance pi L exactly). Returns the weighted mean radiance
// sum(w L) / sum(w) (rgb: a diffuse surface of albedo rho sends out rho times it) and the
// weighted mean occlusion (a). Shared by the camera's pixels (cone_trace.comp.glsl) and the
// voxels' own bounce (voxel_bounce.comp.glsl).
vec4 gatherDiffuse(vec3 p, vec3 n, float offset, int count, float aperture, float tilt,
                   float maxDistance, float aoDistance, float phase) {
    vec3 t, b;
    basis(n, t, b);
    vec3 radiance = vec3(0.0);
    float occlusion = 0.0;
    float weightSum = 0.0;
    for (int i = 0; i < count; ++i) {
        vec3 dir = n;
        float w = 1.0;
        if (i > 0) {
            float phi = 2.0 * 3.14159265358979 * (float(i - 1) + phase) / float(count - 1);
            dir = normalize(cos(tilt) * n + sin(tilt) * (cos(phi) * t + sin(phi) * b));
            w = cos(tilt);
        }
        ConeResult r = traceCone(p, n, offset, dir, aperture, maxDistance, aoDistance);
        radiance += w * r.radiance;
        occlusion += w * r.occlusion;
        weightSum += w;
    }
    if (weightSum > 0.0) {
        radiance /= weightSum;
        occlusion /= weightSum;
    }
    return vec4(radiance, occlusion);
}
