// The ray-casting back-end: one ray per pixel, front to back, with early ray termination,
// empty-space skipping over a coarse block grid (SKIPPING: runs of blocks where the TF is
// transparent are crossed in one step, as far as a distance map says they reach; the samples stay
// on the same lattice, so the image is the same as without skipping) and an optional jittered start that turns slicing rings into fine noise. The clipping
// plane cuts each ray's sample range once, before the loop.
in vec2 ndc;
out vec4 fragColor;

uniform mat4 invViewProj;
uniform float stepMm;
uniform float alphaExponent;   // sample distance in voxel lengths
uniform bool clipEnabled;
uniform vec3 clipNormal;
uniform float clipOffset;
// One texel per block: the chessboard distance in blocks to the nearest block where the TF has
// opacity in the block's range, / 255 (0: such a block).
uniform sampler3D emptyDistanceTex;
uniform vec3 blockCount;
uniform vec3 blockScale;         // dims / blockSize: texture coordinates -> block coordinates
uniform float blockBias;         // 0.5 / blockSize: voxel centres sit half a voxel in
uniform bool jitter;
#if BLEND == 1 || BLEND == 2
// Per block, the lowest and highest normalised value (apron included), and their map to table
// coordinates: MIP and MinIP cross a block that cannot change the ray's extreme in one step.
uniform sampler3D blockRangeTex;
uniform float blockTableScale, blockTableOffset;
#endif
#if BLEND != 0
// Where the extreme starts: for MIP the highest table coordinate below which the TF is transparent
// throughout (-1: none), for MinIP the lowest above which it is (2: none). Any extreme beyond it
// draws the background, as the start does, so the image is the same, and blocks of air or of
// other transparent values are skipped from the ray's first sample.
uniform float projectionStart;
#endif

// The classified sample c at tc shaded and composited behind acc, when `take` holds.
void composite(vec4 c, vec3 tc, bool take, vec3 dir, inout vec4 acc, inout float counted) {
    counted += take ? 1.0 : 0.0;
#if SHADING
    if (c.a > 0.0) c = shade(c, tc, -dir);
#endif
    acc += take ? (1.0 - acc.a) * c : vec4(0.0);
}

// One sample of the ray at tc: its slab classified (front: the table coordinate of the sample
// before) and composited when `take` holds; `front` moves on either way.
void march(vec3 tc, bool take, vec3 dir, inout vec4 acc, inout float front, inout float counted) {
#if CLASSIFICATION == 0
    float u = tableCoordAt(tc);
#else
    float u = 0.0;
#endif
    composite(classifySegment(tc, u, front, alphaExponent), tc, take, dir, acc, counted);
    front = u;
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
#if BLEND != 0
    // A projection of the value along the ray (MIP 1, MinIP 2, average 3): the highest, lowest or
    // mean table coordinate of the samples compositing would take, then the table's colour and
    // opacity over the background, as the CPU reference does (CpuRenderer.cpp, projectTable1D).
    // No skipping (a transparent block may hold the maximum) and no early termination.
    float best = BLEND == 3 ? 0.0 : projectionStart;
    float taken = max(kEnd - kBegin, 0.0);
    // Four samples per iteration, as the compositing loop takes three: a software rasteriser pays
    // the loop's bookkeeping per iteration. Samples past the ray's end repeat its last one, which
    // changes no maximum or minimum; the average counts only the ones inside.
    float last = kEnd - 1.0;
#if BLEND == 1 || BLEND == 2
    vec3 projectionBlockStep = tcStep * blockScale;
    vec3 projectionPerBlock = 1.0 / mix(projectionBlockStep, vec3(1e-12), lessThan(abs(projectionBlockStep), vec3(1e-12)));
#endif
    for (float k = kBegin; k < kEnd; k += 4.0) {
#if BLEND == 1 || BLEND == 2
        // Every sample in a block lies in the block's value range, so a block whose highest value
        // (MIP; lowest, MinIP) cannot beat the ray's extreme so far is left at once: the ray goes
        // on from its first sample past the block. The image is the one without skipping. No
        // branch: the step is chosen, as the compositing loop's skipping does.
        vec3 cell = (tcBase + k * tcStep) * blockScale - blockBias;
        vec3 block = clamp(floor(cell), vec3(0.0), blockCount - 1.0);
        vec2 range = texelFetch(blockRangeTex, ivec3(block), 0).rg * blockTableScale + blockTableOffset;
#if BLEND == 1
        bool useless = range.g <= best;
#else
        bool useless = range.r >= best;
#endif
        vec3 leave = max((block - cell) * projectionPerBlock, (block + 1.0 - cell) * projectionPerBlock);
        float exitStep = max(ceil(min(min(leave.x, leave.y), leave.z) - 1e-3), 0.0);
        k = useless ? min(k + exitStep, last) : k;
#endif
        float u0 = tableCoordAt(tcBase + k * tcStep);
        float u1 = tableCoordAt(tcBase + min(k + 1.0, last) * tcStep);
        float u2 = tableCoordAt(tcBase + min(k + 2.0, last) * tcStep);
        float u3 = tableCoordAt(tcBase + min(k + 3.0, last) * tcStep);
#if BLEND == 1
        best = max(best, max(max(u0, u1), max(u2, u3)));
#elif BLEND == 2
        best = min(best, min(min(u0, u1), min(u2, u3)));
#else
        best += u0 + (k + 1.0 < kEnd ? u1 : 0.0) + (k + 2.0 < kEnd ? u2 : 0.0) + (k + 3.0 < kEnd ? u3 : 0.0);
#endif
    }
    vec4 projected = taken > 0.0 ? tableAt(tfTex, BLEND == 3 ? best / taken : best) : vec4(0.0);
    fragColor = vec4(clamp(projected.rgb * projected.a + (1.0 - projected.a) * background, 0.0, 1.0), 1.0);
    return;
#endif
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
        front = tableCoordAt(tc);
        composite(classifyValue(front, alphaExponent), tc, true, dir, acc, counted);
        kBegin += 1.0;
    }
#endif
#if SKIPPING
    vec3 blockStep = tcStep * blockScale;  // block coordinates per sample
    vec3 perBlock = 1.0 / mix(blockStep, vec3(1e-12), lessThan(abs(blockStep), vec3(1e-12)));
#endif
    for (float k = kBegin; k < kEnd; k += 1.0) {
#if SKIPPING
        // Every block within d - 1 blocks of this sample's block is empty (d: emptyDistanceTex, the
        // chessboard distance to the nearest occupied block), so the samples before the ray
        // leaves that cube contribute nothing: the ray goes on from the last of them. That sample
        // is classified as usual (transparent), so the next slab has its front, and the slab
        // across the jump, between values of empty blocks only, is transparent too: the image is
        // the one without skipping. One nearest fetch and a few operations per iteration, and no
        // branch: on SIMD rasterisers such as llvmpipe every lane runs a branch any lane takes,
        // which made the exact per-block exits this replaces cost more than they saved on ch2.
        vec3 cell = (tcBase + k * tcStep) * blockScale - blockBias;
        vec3 block = clamp(floor(cell), vec3(0.0), blockCount - 1.0);
        float d = texelFetch(emptyDistanceTex, ivec3(block), 0).r * 255.0;
        vec3 leave = max((block - (d - 1.0) - cell) * perBlock, (block + d - cell) * perBlock);
        float jump = max(ceil(min(min(leave.x, leave.y), leave.z) - 1e-3) - 1.0, 0.0);
        k = d > 0.5 ? min(k + jump, kEnd - 1.0) : k;
#endif
        // Three samples per iteration: a software rasteriser pays the loop's bookkeeping (masks,
        // the exit test) per iteration, so this is 15-20 % faster than one sample per iteration
        // on llvmpipe (four measured the same as three). The second and third are taken only
        // inside the ray and before it is opaque, so the image is the one-sample loop's.
        march(tcBase + k * tcStep, true, dir, acc, front, counted);
        march(tcBase + (k + 1.0) * tcStep, k + 1.0 < kEnd && acc.a < 0.995, dir, acc, front, counted);
        march(tcBase + (k + 2.0) * tcStep, k + 2.0 < kEnd && acc.a < 0.995, dir, acc, front, counted);
        k += 2.0;
        if (acc.a >= 0.995) break;
    }
#if COUNT_SAMPLES
    fragColor = vec4(floor(counted / 256.0) / 255.0, mod(counted, 256.0) / 255.0, 0.0, 1.0);
#else
    fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * background, 0.0, 1.0), 1.0);
#endif
}
