// Shared by both GL back-ends (the ray caster and the slicer), prepended to each fragment shader
// after the variant's defines: CLASSIFICATION (0: 1D table; 1: coordinate lookup into a plane
// texture; 2: coordinate lookup into a cube map; 3: per-voxel RGBA volume; 4: 2D table over the
// value texture and the attribute texture), PREINTEGRATION (0: post-classification; 1: simplified; 2: full),
// FRONT_KNOWN (ray caster, CLASSIFICATION 0 with PREINTEGRATION 2: every slab has a front),
// PAIRED (CLASSIFICATION 4: value and attribute in one texture), SHADING (0/1), ILLUMINATION (with SHADING: ambient occlusion and shadows from illumTex), GRADIENT_TEXTURE (normals from normalTex, else central differences) and CORRECTED_TABLE (tfTex already holds the opacity corrected for the step).
// Each variant is compiled on first use, so the loops carry no branches on settings. The maths
// is the CPU reference renderer's (core/src/CpuRenderer.cpp), which the tests hold these to.
// Positions are texture coordinates tc in [0, 1]^3 over the volume box.

uniform vec3 halfExtent;
uniform vec3 spacing;          // of the texture's voxels, mm
uniform vec3 texelStep;        // one voxel along each axis, in texture coordinates
uniform sampler3D volumeTex;   // the values: normalised over the data range, or the field's own texels (tableScale/Offset map either)
uniform sampler2D tfTex;       // N x 1 RGBA lookup table
uniform float tableScale;      // normalised sample -> table coordinate, in texture units
uniform float tableOffset;     // (entry centres at (i + 0.5) / tableSize, so lookups need no division)
uniform float tableSize;
uniform float halfTexel;       // 0.5 / tableSize: the clamp to the first and last entries' centres
uniform vec3 background;
uniform float ambient;
uniform float diffuseK;
uniform float specularK;
uniform float shininess;
uniform int lightCount;        // the light kit's enabled lights (Lighting::resolve)
uniform vec3 lightDirs[4];     // towards each light, volume frame, unit (unless at the eye)
uniform vec3 lightColours[4];  // intensity times warmth colour
uniform bool lightAtEye[4];    // the head light: from the eye
uniform sampler2D cumTex;      // N x 1: running integrals of tau*r, tau*g, tau*b, tau (simplified)
uniform sampler2D fullTex;     // N x N: premultiplied slab colour and opacity, row = front entry
uniform sampler3D coordTex;    // grid: x, y, foreground flag; sphere: (x, y, z + 1) / 2
uniform sampler2D mapTex;
uniform samplerCube mapCube;
uniform sampler3D rgbaTex;     // CLASSIFICATION 3: the TF evaluated per voxel
uniform sampler3D attrTex;     // CLASSIFICATION 4: the 2D table's second quantity, normalised (PAIRED: value in r, it in g)
uniform sampler2D table2Tex;   // CLASSIFICATION 4: width x height RGBA table
uniform vec2 table2Scale;      // normalised (value, attribute) -> table coordinates, texture units
uniform vec2 table2Offset;
uniform vec2 table2HalfTexel;
uniform sampler3D labelTex;       // CLASSIFICATION 5: row (r, read unfiltered) and membership (g, trilinear) per voxel;
                                  // where labels meet (labelsMeet), the other row (b, unfiltered) and the lower row's share (a, trilinear)
uniform sampler3D labelNormalTex; // CLASSIFICATION 5: the label surface's normals (rgb) and their trust (a)
uniform sampler2D labelRowsTex;   // CLASSIFICATION 5: a table per row, entries x 256
uniform vec3 labelDims;           // CLASSIFICATION 5: labelTex's size, voxels
uniform bool labelsMeet;          // CLASSIFICATION 5: labelTex is RGBA, with where labels meet
// CLASSIFICATION 5, LABEL_VALUE_PACKED: labelTex is RGBA16, (row * 256 + other row, membership,
// lower row's share, value); the value to table coordinates as tableScale and tableOffset do.
uniform float labelValueScale;
uniform float labelValueOffset;

float tableCoordAt(vec3 tc) { return clamp(textureLod(volumeTex, tc, 0.0).r * tableScale + tableOffset, halfTexel, 1.0 - halfTexel); }
vec4 tableAt(sampler2D table, float u) { return textureLod(table, vec2(u, 0.5), 0.0); }

vec4 correctedOpacity(vec3 rgb, float a0, float lengthVoxels) {
    float a = 1.0 - pow(1.0 - min(a0, 0.9999), lengthVoxels);
    return vec4(rgb * a, a);
}

// One sample of the 1D table at table coordinate u, post-classified: what a segment without a
// front gets. Premultiplied colour and opacity.
vec4 classifyValue(float u, float lengthVoxels) {
    vec4 c = tableAt(tfTex, u);
#if CORRECTED_TABLE
    return vec4(c.rgb * c.a, c.a);
#else
    return c.a <= 0.0 ? vec4(0.0) : correctedOpacity(c.rgb, c.a, lengthVoxels);
#endif
}

// The segment ending at tc, `lengthVoxels` long, whose front had table coordinate `front` (< 0:
// none, e.g. after a clipped gap) and whose back has `u` (both in texture units). Returns premultiplied colour and opacity.
vec4 classifySegment(vec3 tc, float u, float front, float lengthVoxels) {
#if CLASSIFICATION == 3
    vec4 c = textureLod(rgbaTex, tc, 0.0);
    return c.a <= 0.0 ? vec4(0.0) : correctedOpacity(c.rgb, c.a, lengthVoxels);
#elif CLASSIFICATION == 5
    // Label map (core/sdk LabelMap.h): the nearest voxel's row, its entry at the value, the opacity
    // corrected for the step and then faded across the smooth surface by the trilinear membership
    // (LabelSurface::kFadeLow/High), so the ray caster reads the correction from its table. Where
    // labels meet (the nearest voxel names another row), the two rows' entries blended by the fade
    // of this row's share (labels::shareOfRow), as the CPU reference does: the labels meet on a
    // smooth line, not on the voxels' faces. The callers read no value (u is 0): rows that ignore
    // it need none, and LABEL_VALUE_PACKED has it beside the membership, one fetch for both.
    vec4 filtered = textureLod(labelTex, tc, 0.0);  // the membership (g); where labels meet, the lower row's share
    float fade = smoothstep(0.45, 0.55, filtered.g);
    if (fade <= 0.0) return vec4(0.0);  // outside every visible label: the nearest texel is not read
    vec4 nearest = texelFetch(labelTex, ivec3(clamp(tc * labelDims, vec3(0.0), labelDims - 1.0)), 0);
#if LABEL_VALUE_PACKED
    float rows = floor(nearest.r * 65535.0 + 0.5);  // row * 256 + other row
    float row = floor(rows / 256.0);
    float other = rows - row * 256.0;
    float lowerShare = filtered.b;
    u = clamp(filtered.a * labelValueScale + labelValueOffset, halfTexel, 1.0 - halfTexel);
#else
    float row = nearest.r * 255.0;
    float other = labelsMeet ? nearest.b * 255.0 : 0.0;  // named only next to the other row
    float lowerShare = filtered.a;
#endif
    if (row < 0.5) return vec4(0.0);
    vec4 c = textureLod(labelRowsTex, vec2(u, (row + 0.5) / 256.0), 0.0);
    vec4 p = vec4(c.rgb * c.a, c.a);  // premultiplied
    if (other > 0.5) {
        float keep = smoothstep(0.45, 0.55, row < other ? lowerShare : 1.0 - lowerShare);
        vec4 e = textureLod(labelRowsTex, vec2(u, (other + 0.5) / 256.0), 0.0);
        p = keep * p + (1.0 - keep) * vec4(e.rgb * e.a, e.a);
    }
#if CORRECTED_TABLE
    return p * fade;  // the rows' opacity corrected for the step already
#else
    vec4 s = p.a <= 0.0 ? vec4(0.0) : correctedOpacity(p.rgb / p.a, p.a, lengthVoxels);
    return s * fade;
#endif
#elif CLASSIFICATION == 4
    // 2D table, post-classified: both quantities at the segment's end, the table bilinearly.
#if PAIRED
    vec2 q = textureLod(attrTex, tc, 0.0).rg;  // (value, attribute) interleaved: one fetch
#else
    vec2 q = vec2(textureLod(volumeTex, tc, 0.0).r, textureLod(attrTex, tc, 0.0).r);
#endif
    vec4 c = textureLod(table2Tex, clamp(q * table2Scale + table2Offset, table2HalfTexel, 1.0 - table2HalfTexel), 0.0);
    return c.a <= 0.0 ? vec4(0.0) : correctedOpacity(c.rgb, c.a, lengthVoxels);
#elif CLASSIFICATION != 0
    // Coordinate lookup: the texture at the voxel's coordinates; background fades by a smooth step
    // of the third coordinate (plane) or of the direction's length (cube map).
    vec3 mc = textureLod(coordTex, tc, 0.0).rgb;
#if CLASSIFICATION == 1
    float fade = smoothstep(0.25, 0.75, mc.b);
    vec4 c = textureLod(mapTex, mc.rg, 0.0);
#else
    vec3 v = mc * 2.0 - 1.0;
    float fade = smoothstep(0.25, 0.75, length(v));
    vec4 c = textureLod(mapCube, v, 0.0);
#endif
    float a0 = c.a * fade;
    return a0 <= 0.0 ? vec4(0.0) : correctedOpacity(c.rgb, a0, lengthVoxels);
#else
#if PREINTEGRATION == 2
    // Full pre-integration: the slab with the attenuation inside it, from the 2D table.
#if FRONT_KNOWN
    return textureLod(fullTex, vec2(u, front), 0.0);
#else
    if (front >= 0.0) return textureLod(fullTex, vec2(u, front), 0.0);
#endif
#elif PREINTEGRATION == 1
    // Simplified pre-integration (no attenuation inside the slab): the mean extinction and
    // extinction-weighted colour between the slab's two values, from the integral table.
    if (front >= 0.0 && abs(u - front) * tableSize > 1e-3) {
        vec4 d = (tableAt(cumTex, u) - tableAt(cumTex, front)) / ((u - front) * tableSize);
        if (d.a <= 0.0) return vec4(0.0);
        float a = 1.0 - exp(-d.a * lengthVoxels);
        return vec4(d.rgb / d.a * a, a);
    }
#endif
    return classifyValue(u, lengthVoxels);
#endif
}

#if SHADING
#if GRADIENT_TEXTURE
uniform sampler3D normalTex;   // precomputed unit gradients, rgb = n * 0.5 + 0.5

vec3 gradientAt(vec3 tc) { return textureLod(normalTex, tc, 0.0).rgb * 2.0 - 1.0; }
#else
float fieldAt(vec3 tc) {
#if CLASSIFICATION == 3
    return -textureLod(rgbaTex, tc, 0.0).a;  // normals from the negated opacity gradient
#else
    return textureLod(volumeTex, tc, 0.0).r;
#endif
}

uniform float gradientScale;   // texel -> normalised value (a field in its own texel format)

vec3 gradientAt(vec3 tc) {
    return vec3(fieldAt(tc + vec3(texelStep.x, 0, 0)) - fieldAt(tc - vec3(texelStep.x, 0, 0)),
                fieldAt(tc + vec3(0, texelStep.y, 0)) - fieldAt(tc - vec3(0, texelStep.y, 0)),
                fieldAt(tc + vec3(0, 0, texelStep.z)) - fieldAt(tc - vec3(0, 0, texelStep.z))) * (gradientScale / (2.0 * spacing));
}
#endif

#if ILLUMINATION
// Ambient occlusion and the key light's shadows (core/render Illumination.h): visibility in r,
// transmittance in g, over the volume box.
uniform sampler3D illumTex;
uniform float occlusionK;        // strengths, 0 to 1
uniform float shadowK;
uniform int shadowLight;         // the key light's index in the kit's arrays, -1: none
uniform vec3 occlusionOffset;    // IlluminationVolume's offsets in texture coordinates: along a unit normal,
uniform vec3 shadowOffset;       // and towards the key light
#endif

#if CLASSIFICATION == 5
// A label map shades by its surface's normal where the membership changes (its trust, a) and by
// the field's gradient elsewhere, the two made to agree in sign first (shading is two-sided).
vec3 normalAt(vec3 tc) {
    vec3 g = gradientAt(tc);
    float len = length(g);
    vec3 image = len > 1e-6 ? g / len : vec3(0.0);
    vec4 s = textureLod(labelNormalTex, tc, 0.0);
    vec3 surface = s.rgb * 2.0 - 1.0;
    image = dot(image, surface) < 0.0 ? -image : image;
    return mix(image, surface, s.a);
}
#else
vec3 normalAt(vec3 tc) { return gradientAt(tc); }
#endif

// Blinn-Phong with a two-sided normal on premultiplied colour (opacity unchanged).
vec4 shade(vec4 c, vec3 tc, vec3 toEye) {
    vec3 g = normalAt(tc);
    float len = length(g);
#if GRADIENT_TEXTURE
    if (len <= 1e-3) return c;
#else
    if (len <= 1e-6) return c;
#endif
    vec3 n = g / len;
    if (dot(n, toEye) < 0.0) n = -n;
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
#if ILLUMINATION
    float ao = 1.0 - occlusionK * (1.0 - textureLod(illumTex, tc + n * occlusionOffset, 0.0).r);
    float lit = 1.0 - shadowK * (1.0 - textureLod(illumTex, tc + shadowOffset, 0.0).g);
#endif
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightAtEye[i] ? toEye : lightDirs[i];
#if ILLUMINATION
        float shadowed = i == shadowLight ? lit : 1.0;
#else
        float shadowed = 1.0;
#endif
        diffuse += lightColours[i] * (shadowed * max(dot(n, toLight), 0.0));
        specular += lightColours[i] * (shadowed * pow(max(dot(n, normalize(toLight + toEye)), 0.0), shininess));
    }
#if ILLUMINATION
    return vec4(c.rgb * ao * (ambient + diffuseK * diffuse) + specularK * specular * c.a, c.a);
#else
    return vec4(c.rgb * (ambient + diffuseK * diffuse) + specularK * specular * c.a, c.a);
#endif
}
#endif
