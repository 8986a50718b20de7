// The ray-casting back-end: one ray per pixel, front to back, with early ray termination,
// empty-space skipping over a coarse block grid (blocks where the TF is transparent are crossed in
// one step; the samples stay on the same lattice, so the image is the same as without skipping)
// and an optional jittered start that turns slicing rings into fine noise.
in vec2 ndc;
out vec4 fragColor;

uniform mat4 invViewProj;
uniform float stepMm;
uniform float alphaExponent;   // sample distance in voxel lengths
uniform bool skipping;
uniform sampler3D occupancyTex;  // one texel per block: 1 where the TF has opacity in its range
uniform vec3 blockCount;
uniform float blockSize;         // voxels
uniform bool jitter;

// Where the ray leaves the block holding p; blocks on the volume's faces reach the faces.
float blockExit(vec3 p, vec3 dir, vec3 block, out bool empty) {
    empty = texelFetch(occupancyTex, ivec3(block), 0).r < 0.5;
    vec3 lo = mix((block * blockSize + 0.5) * spacing - halfExtent, -halfExtent, equal(block, vec3(0.0)));
    vec3 hi = mix(((block + 1.0) * blockSize + 0.5) * spacing - halfExtent, halfExtent, equal(block, blockCount - 1.0));
    vec3 safeDir = mix(dir, vec3(1e-12), lessThan(abs(dir), vec3(1e-12)));
    vec3 t = max((lo - p) / safeDir, (hi - p) / safeDir);
    return min(min(t.x, t.y), t.z);
}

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
    float offset = 0.5;
    if (jitter) offset = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
    float base = t0 + offset * stepMm;
    vec4 acc = vec4(0.0);
    float front = -1.0;  // table coordinate at the slab's front
    for (float k = 0.0; base + k * stepMm < t1 && acc.a < 0.995; k += 1.0) {
        vec3 p = pNear + dir * (base + k * stepMm);
        if (clipped(p)) {
            front = -1.0;
            continue;
        }
        if (skipping) {
            vec3 block = clamp(floor(((p + halfExtent) / spacing - 0.5) / blockSize), vec3(0.0), blockCount - 1.0);
            bool empty;
            float tExit = blockExit(p, dir, block, empty);
            if (empty) {
                // Jump to the last lattice sample inside this transparent block: it contributes
                // nothing, but is the front of the next slab.
                float last = max(k, floor((tExit - base) / stepMm - 1e-4));
                if (last > k) {
                    k = last;
                    p = pNear + dir * (base + k * stepMm);
                    if (clipped(p)) {
                        front = -1.0;
                        continue;
                    }
                }
                front = tableCoord(p);
                continue;
            }
        }
        float u = classification == 0 ? tableCoord(p) : 0.0;
        vec4 c = shade(classifySegment(p, u, front, alphaExponent), p, -dir);
        front = u;
        acc += (1.0 - acc.a) * c;
    }
    fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * background, 0.0, 1.0), 1.0);
}
