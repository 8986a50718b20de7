// The slicer back-end (the source system's): view-aligned slices composited back to front with
// C = a C_s + (1 - a) C_d (blending ONE, ONE_MINUS_SRC_ALPHA on premultiplied colour). Each
// fragment is the slab from its slice to the next one away from the eye, classified by its front
// and back values, so the pre-integration tables apply as in the ray caster.
in vec3 volumePos;
out vec4 fragColor;

uniform vec3 eye;            // volume frame; for orthographic views, far along -forward
uniform vec3 forward;        // unit view axis, volume frame
uniform bool perspective;
uniform float sliceMm;       // distance between slices along the view axis
uniform float sliceVoxels;   // the same, in voxel lengths
uniform int planeCount;      // the enabled clipping planes: normal in xyz, offset in w
uniform vec4 planes[6];
uniform bool planesAllRemove;
uniform bool cropEnabled;
uniform bool cropKeepInside;
uniform vec3 cropLower;      // the cropping box, mm in the volume's centred frame
uniform vec3 cropUpper;

// Removed by the clipping planes or the cropping box (ViewState::removes).
bool clipped(vec3 p) {
    int removing = 0;
    for (int i = 0; i < planeCount; ++i) removing += dot(p, planes[i].xyz) > planes[i].w ? 1 : 0;
    bool byPlanes = planesAllRemove ? planeCount > 0 && removing == planeCount : removing > 0;
    bool inBox = all(greaterThanEqual(p, cropLower)) && all(lessThanEqual(p, cropUpper));
    return byPlanes || (cropEnabled && inBox != cropKeepInside);
}

void main() {
    vec3 p = volumePos;
    vec3 dir = perspective ? normalize(p - eye) : forward;
    // The slab along the ray between this slice and the next: longer off the view axis.
    float stretch = 1.0 / max(dot(dir, forward), 0.2);
    vec3 back = p + dir * sliceMm * stretch;
    // As the ray caster: no sample beyond the box, none in the clipped part; after a clipped gap
    // the segment has no front.
    if (any(greaterThan(abs(back), halfExtent)) || clipped(back)) discard;
    vec3 toTex = 1.0 / (2.0 * halfExtent);
    vec3 tcBack = (back + halfExtent) * toTex;
#if CLASSIFICATION == 0 || (CLASSIFICATION == 5 && VISIBILITY)
    float u = tableCoordAt((p + halfExtent) * toTex);
    float ub = tableCoordAt(tcBack);
#else
    float u = 0.0, ub = 0.0;
#endif
    vec4 c = classifySegment(tcBack, ub, clipped(p) ? -1.0 : u, sliceVoxels * stretch);
#if SHADING
    if (c.a > 0.0) c = shade(c, tcBack, -dir);
#endif
    if (c.a <= 0.0) discard;
    fragColor = c;
}
