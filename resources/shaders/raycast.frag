// The ray-casting back-end: one ray per pixel, front to back, with early ray termination,
// empty-space skipping over a coarse block grid (SKIPPING: runs of blocks where the TF is
// transparent are crossed in one step, as far as a distance map says they reach; the samples stay
// on the same lattice, so the image is the same as without skipping) and an optional jittered start that turns slicing rings into fine noise. The clipping
// planes and the cropping box cut each ray's sample range once, before the loop: planes that each
// remove their side and a box that keeps its inside narrow the range (so the skipping and the loop
// cover what is kept only); planes that remove only what all of them do (a wedge) and a box that
// scoops its inside out leave holes of samples the loop steps over.
in vec2 ndc;
out vec4 fragColor;

uniform mat4 invViewProj;
uniform float stepMm;
uniform float alphaExponent;   // sample distance in voxel lengths
uniform int planeCount;           // the enabled clipping planes: normal in xyz, offset in w
uniform vec4 planes[6];
uniform bool planesAllRemove;     // a voxel goes when every plane removes it (else: any plane)
uniform bool cropEnabled;
uniform bool cropKeepInside;
uniform vec3 cropLower;          // the box, mm in the volume's centred frame
uniform vec3 cropUpper;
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

#if VISIBILITY
// The visibility histogram (core/sdk Visibility.h; the CPU reference's measureVisibility): each
// sample's visibility, (1 - A) * alpha, added to the bin of the quantity the classification reads,
// in fixed point (visUnits per unit of opacity, at most 2^31 over all the pixels, so no bin and
// not the total can overflow). The last entry sums the pixels' accumulated opacity.
layout(std430, binding = 0) buffer VisibilityBins { uint visBins[]; };
uniform ivec2 visBinCount;
uniform float visUnits;
uniform float visValueScale;   // texel -> fraction of the value axis (classifications without a table axis)
uniform float visValueOffset;

#if CLASSIFICATION == 0 && PREINTEGRATION != 0
// A pre-integrated slab's opacity comes from inside it: it is binned at the slab's extinction-
// weighted centre (CpuRenderer.h, centroidTable), so a thin peak between two samples is credited.
uniform sampler2D centroidTex;

float slabCentre(float u, float front) {
    float dt = tableAt(cumTex, u).a - tableAt(cumTex, front).a;
    if (front < 0.0 || abs(u - front) * tableSize <= 1e-3 || abs(dt) < 1e-12) return u;
    return clamp((tableAt(centroidTex, u).a - tableAt(centroidTex, front).a) / dt, min(u, front), max(u, front));
}
#endif

void tally(float weight, vec3 tc, float u) {
#if CLASSIFICATION == 0 || CLASSIFICATION == 5
    vec2 f = vec2(u, 0.0);  // the table coordinate: the entry's place in the table's range
#elif CLASSIFICATION == 4
#if PAIRED
    vec2 q = textureLod(attrTex, tc, 0.0).rg;
#else
    vec2 q = vec2(textureLod(volumeTex, tc, 0.0).r, textureLod(attrTex, tc, 0.0).r);
#endif
    vec2 f = clamp(q * table2Scale + table2Offset, table2HalfTexel, 1.0 - table2HalfTexel);
#else
    vec2 f = vec2(textureLod(volumeTex, tc, 0.0).r * visValueScale + visValueOffset, 0.0);
#endif
    ivec2 b = clamp(ivec2(f * vec2(visBinCount)), ivec2(0), visBinCount - 1);
    uint units = uint(weight * visUnits + 0.5);
    if (units > 0u) atomicAdd(visBins[b.y * visBinCount.x + b.x], units);
}
#endif

// The classified sample c at tc (table coordinate u) shaded and composited behind acc, when
// `take` holds.
void composite(vec4 c, vec3 tc, float u, bool take, vec3 dir, inout vec4 acc, inout float counted) {
    counted += take ? 1.0 : 0.0;
#if VISIBILITY
    if (take && c.a > 0.0) tally((1.0 - acc.a) * c.a, tc, u);
#endif
#if SHADING
    if (c.a > 0.0) c = shade(c, tc, -dir);
#endif
    acc += take ? (1.0 - acc.a) * c : vec4(0.0);
}

// One sample of the ray at tc: its slab classified (front: the table coordinate of the sample
// before) and composited when `take` holds; `front` moves on either way.
void march(vec3 tc, bool take, vec3 dir, inout vec4 acc, inout float front, inout float counted) {
#if CLASSIFICATION == 0 || (CLASSIFICATION == 5 && VISIBILITY)
    float u = tableCoordAt(tc);
#else
    float u = 0.0;
#endif
#if VISIBILITY && CLASSIFICATION == 0 && PREINTEGRATION != 0
    composite(classifySegment(tc, u, front, alphaExponent), tc, slabCentre(u, front), take, dir, acc, counted);
#else
    composite(classifySegment(tc, u, front, alphaExponent), tc, u, take, dir, acc, counted);
#endif
    front = u;
}

// A run of samples [h.x, h.y) left out of the ray's [kBegin, kEnd): at an end it shortens the
// ray and returns no hole (1e30); in the middle it is returned as a hole.
vec2 cutHole(vec2 h, inout float kBegin, inout float kEnd) {
    if (!(h.x < h.y) || h.y <= kBegin || h.x >= kEnd) return vec2(1e30);
    if (h.x <= kBegin) {
        kBegin = h.y;
        return vec2(1e30);
    }
    if (h.y >= kEnd) {
        kEnd = h.x;
        return vec2(1e30);
    }
    return h;
}

// The first sample at or after k outside both holes.
float pastHoles(float k, vec2 a, vec2 b) {
    k = k >= a.x && k < a.y ? a.y : k;
    k = k >= b.x && k < b.y ? b.y : k;
    return k >= a.x && k < a.y ? a.y : k;
}

// Where the run of samples from k ends: the ray's end or the next hole.
float runEnd(float k, float kEnd, vec2 a, vec2 b) { return min(kEnd, min(k < a.x ? a.x : 1e30, k < b.x ? b.x : 1e30)); }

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
    // The sample range each removed half-space, dot(p, n) > offset, leaves: [lo, hi).
    vec2 wedge = vec2(-1e30, 1e30);  // AllRemove: the samples every plane removes (a convex run)
    for (int i = 0; i < planeCount; ++i) {
        float dn = dot(dir, planes[i].xyz), pn = dot(pNear, planes[i].xyz);
        vec2 removed;
        if (abs(dn) < 1e-9) {
            removed = pn > planes[i].w ? vec2(-1e30, 1e30) : vec2(1e30);
        } else {
            float k = ((planes[i].w - pn) / dn - base) / stepMm;
            removed = dn > 0.0 ? vec2(floor(k) + 1.0, 1e30) : vec2(-1e30, ceil(k));
        }
        if (planesAllRemove) {
            wedge = vec2(max(wedge.x, removed.x), min(wedge.y, removed.y));
        } else {
            // Any plane removes: each takes one end off the ray.
            kBegin = removed.x <= -1e29 ? max(kBegin, removed.y) : kBegin;
            kEnd = removed.y >= 1e29 ? min(kEnd, removed.x) : kEnd;
        }
    }
    if (planeCount == 0 || !planesAllRemove) wedge = vec2(1e30);
    // The samples inside the cropping box: kept alone, or a hole.
    vec2 box = vec2(1e30);
    if (cropEnabled) {
        vec3 ca = (cropLower - pNear) / safeDir, cb = (cropUpper - pNear) / safeDir;
        vec3 cmin = min(ca, cb), cmax = max(ca, cb);
        float c0 = max(max(cmin.x, cmin.y), cmin.z), c1 = min(min(cmax.x, cmax.y), cmax.z);
        float h0 = ceil((c0 - base) / stepMm), h1 = floor((c1 - base) / stepMm) + 1.0;
        bool hit = c0 <= c1 && h0 < h1;
        if (cropKeepInside) {
            kBegin = hit ? max(kBegin, h0) : 0.0;
            kEnd = hit ? min(kEnd, h1) : 0.0;
        } else if (hit) {
            box = vec2(h0, h1);
        }
    }
    // A hole at either end shortens the ray; one in its middle stays a hole, which the loops step
    // over. Trimming by one hole can bring the other to an end: three passes settle it.
    vec2 holeA = vec2(1e30), holeB = vec2(1e30);
    for (int pass = 0; pass < 3; ++pass) {
        holeA = cutHole(box, kBegin, kEnd);
        holeB = cutHole(wedge, kBegin, kEnd);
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
    float taken = max(kEnd - kBegin, 0.0);  // less the holes' samples (no hole: both 1e30)
    taken -= max(min(holeA.y, kEnd) - holeA.x, 0.0) + max(min(holeB.y, kEnd) - holeB.x, 0.0);
    // (Overlapping holes: their overlap counted twice.)
    taken += max(min(min(holeA.y, holeB.y), kEnd) - max(holeA.x, holeB.x), 0.0);
    // Four samples per iteration, as the compositing loop takes three: a software rasteriser pays
    // the loop's bookkeeping per iteration. Samples past the ray's end (or the cropping hole's
    // start) repeat the last one before it, which changes no maximum or minimum; the average
    // counts only the ones inside.
#if BLEND == 1 || BLEND == 2
    vec3 projectionBlockStep = tcStep * blockScale;
    vec3 projectionPerBlock = 1.0 / mix(projectionBlockStep, vec3(1e-12), lessThan(abs(projectionBlockStep), vec3(1e-12)));
#endif
    for (float k = kBegin; k < kEnd; k += 4.0) {
        // Out of the holes (the scooped box, the planes' wedge); this iteration's samples stay in
        // the run before the next one.
        k = pastHoles(k, holeA, holeB);
        float segEnd = runEnd(k, kEnd, holeA, holeB);
        float segLast = segEnd - 1.0;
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
        k = useless ? min(k + exitStep, segLast) : k;
#endif
        float u0 = tableCoordAt(tcBase + k * tcStep);
        float u1 = tableCoordAt(tcBase + min(k + 1.0, segLast) * tcStep);
        float u2 = tableCoordAt(tcBase + min(k + 2.0, segLast) * tcStep);
        float u3 = tableCoordAt(tcBase + min(k + 3.0, segLast) * tcStep);
#if BLEND == 1
        best = max(best, max(max(u0, u1), max(u2, u3)));
#elif BLEND == 2
        best = min(best, min(min(u0, u1), min(u2, u3)));
#else
        best += u0 + (k + 1.0 < segEnd ? u1 : 0.0) + (k + 2.0 < segEnd ? u2 : 0.0) + (k + 3.0 < segEnd ? u3 : 0.0);
#endif
        k = min(k, segEnd - 4.0);  // the next iteration starts at the run's end at the latest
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
        composite(classifyValue(front, alphaExponent), tc, front, true, dir, acc, counted);
        kBegin += 1.0;
    }
#endif
#if SKIPPING
    vec3 blockStep = tcStep * blockScale;  // block coordinates per sample
    vec3 perBlock = 1.0 / mix(blockStep, vec3(1e-12), lessThan(abs(blockStep), vec3(1e-12)));
#endif
    for (float k = kBegin; k < kEnd; k += 1.0) {
        // Past a hole, the ray starts over: the first sample after it has no front, as the ray's
        // first sample (the CPU reference's reset).
        float resumed = pastHoles(k, holeA, holeB);
        bool restart = resumed != k;
        k = resumed;
#if FRONT_KNOWN
        front = restart ? tableCoordAt(tcBase + k * tcStep) : front;
#else
        front = restart ? -1.0 : front;
#endif
        float segEnd = runEnd(k, kEnd, holeA, holeB);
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
        k = d > 0.5 ? min(k + jump, segEnd - 1.0) : k;
#endif
        // Three samples per iteration: a software rasteriser pays the loop's bookkeeping (masks,
        // the exit test) per iteration, so this is 15-20 % faster than one sample per iteration
        // on llvmpipe (four measured the same as three). The second and third are taken only
        // inside the ray and before it is opaque, so the image is the one-sample loop's.
        march(tcBase + k * tcStep, true, dir, acc, front, counted);
        march(tcBase + (k + 1.0) * tcStep, k + 1.0 < segEnd && acc.a < 0.995, dir, acc, front, counted);
        march(tcBase + (k + 2.0) * tcStep, k + 2.0 < segEnd && acc.a < 0.995, dir, acc, front, counted);
        k = min(k + 2.0, segEnd - 1.0);  // the next iteration starts at the run's end at the latest
        if (acc.a >= 0.995) break;
    }
#if VISIBILITY
    uint pixelUnits = uint(acc.a * visUnits + 0.5);
    if (pixelUnits > 0u) atomicAdd(visBins[visBinCount.x * visBinCount.y], pixelUnits);
#endif
#if COUNT_SAMPLES
    fragColor = vec4(floor(counted / 256.0) / 255.0, mod(counted, 256.0) / 255.0, 0.0, 1.0);
#else
    fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * background, 0.0, 1.0), 1.0);
#endif
}
