// The ray-casting back-end: one ray per pixel, front to back, with early ray termination,
// empty-space skipping over a coarse block grid (SKIPPING: blocks where the TF is transparent are
// crossed in one step; the samples stay on the same lattice, so the image is the same as without
// skipping) and an optional jittered start that turns slicing rings into fine noise. The clipping
// plane cuts each ray's sample range once, before the loop.
in vec2 ndc;
out vec4 fragColor;

uniform mat4 invViewProj;
uniform float stepMm;
uniform float alphaExponent;   // sample distance in voxel lengths
uniform bool clipEnabled;
uniform vec3 clipNormal;
uniform float clipOffset;
uniform sampler3D occupancyTex;  // one texel per block: 1 where the TF has opacity in its range
uniform vec3 blockCount;
uniform float blockSize;         // voxels
uniform vec3 dims;               // the texture's voxels
uniform vec3 blockScale;         // dims / blockSize: texture coordinates -> block coordinates
uniform float blockBias;         // 0.5 / blockSize: voxel centres sit half a voxel in
uniform bool jitter;

#if SKIPPING
// How far along the ray (mm) p leaves its block; blocks on the volume's faces reach the faces.
float blockExit(vec3 p, vec3 dir, vec3 block) {
    vec3 lo = mix((block * blockSize + 0.5) * spacing - halfExtent, -halfExtent, equal(block, vec3(0.0)));
    vec3 hi = mix(((block + 1.0) * blockSize + 0.5) * spacing - halfExtent, halfExtent, equal(block, blockCount - 1.0));
    vec3 safeDir = mix(dir, vec3(1e-12), lessThan(abs(dir), vec3(1e-12)));
    vec3 t = max((lo - p) / safeDir, (hi - p) / safeDir);
    return min(min(t.x, t.y), t.z);
}
#endif

void main() {
    vec4 n4 = invViewProj * vec4(ndc, -1.0, 1.0);
    vec4 f4 = invViewProj * vec4(ndc, 1.0, 1.0);
    vec3 pNear = n4.xyz / n4.w;
    vec3 dir = normalize(f4.xyz / f4.w - pNear);
    vec3 safeDir = mix(dir, vec3(1e-12), lessThan(abs(dir), vec3(1e-12)));
    vec3 ta = (-halfExtent - pNear) / safeDir;
    vec3 tb = (halfExtent - pNear) / safeDir;
    vec3 tmin = min(ta, tb), tmax = max(ta, tb);
    float t0 = max(max(tmin.x, tmin.y), max(tmin.z, 0.0));
    float t1 = min(min(tmax.x, tmax.y), tmax.z);
    float offset = jitter ? fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453) : 0.5;
    // Samples at t = base + k * stepMm for k in [kBegin, kEnd).
    float base = t0 + offset * stepMm;
    float kBegin = 0.0, kEnd = max(ceil((t1 - base) / stepMm), 0.0);
    if (clipEnabled) {
        // The removed half-space, dot(p, n) > offset, takes one end off the ray.
        float dn = dot(dir, clipNormal), pn = dot(pNear, clipNormal);
        if (abs(dn) < 1e-9) {
            if (pn > clipOffset) kEnd = 0.0;
        } else {
            float k = ((clipOffset - pn) / dn - base) / stepMm;
            if (dn > 0.0) kEnd = min(kEnd, floor(k) + 1.0);
            else kBegin = max(kBegin, ceil(k));
        }
    }
    vec3 toTex = 1.0 / (2.0 * halfExtent);
    vec3 tcBase = (pNear + dir * base + halfExtent) * toTex;
    vec3 tcStep = dir * stepMm * toTex;
    vec4 acc = vec4(0.0);
    float counted = 0.0;  // samples classified (COUNT_SAMPLES)
    float front = -1.0;   // table coordinate at the slab's front
#if FRONT_KNOWN
    // The first sample has no slab before it: it is classified on its own (post-classified) here,
    // out of the loop, so that every sample in the loop has a front and the slab lookup needs no
    // fallback. On SIMD rasterisers such as llvmpipe a fallback inside the loop ran for every
    // sample (a branch taken by any lane costs all of them), a second table fetch per sample.
    if (kBegin < kEnd) {
        vec3 tc = tcBase + kBegin * tcStep;
        float u = tableCoordAt(tc);
        vec4 c = classifyValue(u, alphaExponent);
        counted += 1.0;
        front = u;
#if SHADING
        if (c.a > 0.0) c = shade(c, tc, -dir);
#endif
        acc = c;
        kBegin += 1.0;
    }
#endif
#if SKIPPING
    // The occupancy is read once per block the ray enters, not per sample: on entering, the
    // samples left in the block are counted (blockExit), and an occupied block's samples then go
    // without a check; a transparent block is crossed in one jump.
    float checkAt = kBegin;
#endif
    for (float k = kBegin; k < kEnd; k += 1.0) {
        vec3 tc = tcBase + k * tcStep;
#if SKIPPING
        if (k >= checkAt) {
            vec3 block = min(floor(max(tc * blockScale - blockBias, 0.0)), blockCount - 1.0);
            float exitK = k + blockExit(tc * 2.0 * halfExtent - halfExtent, dir, block) / stepMm;
            float last = clamp(floor(exitK - 1e-4), k, kEnd - 1.0);
            if (texelFetch(occupancyTex, ivec3(block), 0).r < 0.5) {
                // Jump to the last lattice sample inside this transparent block: it contributes
                // nothing, but is the front of the next slab.
                k = last;
#if CLASSIFICATION == 0
                front = tableCoordAt(tcBase + k * tcStep);
#endif
                continue;
            }
            checkAt = last + 1.0;
        }
#endif
#if CLASSIFICATION == 0
        float u = tableCoordAt(tc);
#else
        float u = 0.0;
#endif
        vec4 c = classifySegment(tc, u, front, alphaExponent);
        counted += 1.0;
        front = u;
#if SHADING
        if (c.a > 0.0) c = shade(c, tc, -dir);
#endif
        acc += (1.0 - acc.a) * c;
        if (acc.a >= 0.995) break;
    }
#if COUNT_SAMPLES
    fragColor = vec4(floor(counted / 256.0) / 255.0, mod(counted, 256.0) / 255.0, 0.0, 1.0);
#else
    fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * background, 0.0, 1.0), 1.0);
#endif
}
