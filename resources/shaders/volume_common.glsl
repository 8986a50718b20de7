// Shared by both GL back-ends (the ray caster and the slicer), prepended to each fragment shader:
// the classification of a ray segment by the TF (post-classified, simplified or full
// pre-integration, or a map TF) and Blinn-Phong shading. The same maths as the CPU reference
// renderer (core/src/CpuRenderer.cpp), which the tests hold these shaders to.

uniform vec3 halfExtent;
uniform vec3 spacing;          // of the texture's voxels, mm
uniform sampler3D volumeTex;   // normalised to [0, 1] over the data range
uniform sampler2D tfTex;       // N x 1 RGBA lookup table
uniform float tableScale;      // normalised sample -> table coordinate
uniform float tableOffset;
uniform float tableSize;
uniform vec3 background;
uniform bool clipEnabled;
uniform vec3 clipNormal;
uniform float clipOffset;
uniform bool shading;
uniform float ambient;
uniform float diffuseK;
uniform float specularK;
uniform float shininess;
uniform bool headlight;
uniform vec3 lightDir;         // towards the light, volume frame, unit (when not a headlight)
uniform int preIntegration;    // 0: post-classification; 1: simplified; 2: full (fullTex)
uniform sampler2D cumTex;      // N x 1: running integrals of tau*r, tau*g, tau*b, tau (simplified)
uniform sampler2D fullTex;     // N x N: premultiplied slab colour and opacity, row = front entry
// Map TFs (the SOM designer): per-voxel map coordinates, the TF over the map.
uniform int classification;    // 0: 1D table; 1: grid map (2D texture); 2: spherical map (cube map);
                               // 3: pre-classified RGBA volume (the map's high-quality option)
uniform sampler3D coordTex;    // grid: x, y, foreground flag; sphere: (x, y, z + 1) / 2
uniform sampler2D mapTex;
uniform samplerCube mapCube;
uniform sampler3D rgbaTex;     // classification 3: the TF evaluated per voxel

vec3 texCoord(vec3 p) { return (p + halfExtent) / (2.0 * halfExtent); }
vec4 rgbaAt(vec3 p) { return texture(rgbaTex, texCoord(p)); }
vec4 cumAt(float u) { return texture(cumTex, vec2((u + 0.5) / tableSize, 0.5)); }
float sampleAt(vec3 p) { return texture(volumeTex, texCoord(p)).r; }
float tableCoord(vec3 p) { return clamp(sampleAt(p) * tableScale + tableOffset, 0.0, tableSize - 1.0); }
bool clipped(vec3 p) { return clipEnabled && dot(p, clipNormal) > clipOffset; }

// The segment ending at p, `lengthVoxels` long, whose front had table coordinate `front` (< 0:
// none, e.g. after a clipped gap). Returns premultiplied colour and opacity.
vec4 classifySegment(vec3 p, float u, float front, float lengthVoxels) {
    if (classification == 3) {
        vec4 c = rgbaAt(p);
        if (c.a <= 0.0) return vec4(0.0);
        float a = 1.0 - pow(1.0 - min(c.a, 0.9999), lengthVoxels);
        return vec4(c.rgb * a, a);
    }
    if (classification != 0) {
        // Map TF: the TF at the voxel's map coordinates; background fades by a smooth step of the
        // flag (grid) or of the coordinate vector's norm (sphere).
        vec3 mc = texture(coordTex, texCoord(p)).rgb;
        vec4 c;
        float fade;
        if (classification == 1) {
            fade = smoothstep(0.25, 0.75, mc.b);
            c = texture(mapTex, mc.rg);
        } else {
            vec3 v = mc * 2.0 - 1.0;
            fade = smoothstep(0.25, 0.75, length(v));
            c = texture(mapCube, v);
        }
        float a0 = c.a * fade;
        if (a0 <= 0.0) return vec4(0.0);
        float a = 1.0 - pow(1.0 - min(a0, 0.9999), lengthVoxels);
        return vec4(c.rgb * a, a);
    }
    if (preIntegration == 2 && front >= 0.0) {
        // Full pre-integration: the slab with the attenuation inside it, from the 2D table.
        return texture(fullTex, vec2((u + 0.5) / tableSize, (front + 0.5) / tableSize));
    }
    if (preIntegration == 1 && front >= 0.0 && abs(u - front) > 1e-3) {
        // Simplified pre-integration (no attenuation inside the slab): the mean extinction and
        // extinction-weighted colour between the slab's two values, from the integral table.
        vec4 d = (cumAt(u) - cumAt(front)) / (u - front);
        if (d.a <= 0.0) return vec4(0.0);
        float a = 1.0 - exp(-d.a * lengthVoxels);
        return vec4(d.rgb / d.a * a, a);
    }
    vec4 c = texture(tfTex, vec2((u + 0.5) / tableSize, 0.5));
    if (c.a <= 0.0) return vec4(0.0);
    float a = 1.0 - pow(1.0 - min(c.a, 0.9999), lengthVoxels);
    return vec4(c.rgb * a, a);
}

vec3 gradientAt(vec3 p) {
    if (classification == 3)
        return -vec3(rgbaAt(p + vec3(spacing.x, 0, 0)).a - rgbaAt(p - vec3(spacing.x, 0, 0)).a,
                     rgbaAt(p + vec3(0, spacing.y, 0)).a - rgbaAt(p - vec3(0, spacing.y, 0)).a,
                     rgbaAt(p + vec3(0, 0, spacing.z)).a - rgbaAt(p - vec3(0, 0, spacing.z)).a) / (2.0 * spacing);
    return vec3(sampleAt(p + vec3(spacing.x, 0, 0)) - sampleAt(p - vec3(spacing.x, 0, 0)),
                sampleAt(p + vec3(0, spacing.y, 0)) - sampleAt(p - vec3(0, spacing.y, 0)),
                sampleAt(p + vec3(0, 0, spacing.z)) - sampleAt(p - vec3(0, 0, spacing.z))) / (2.0 * spacing);
}

// Blinn-Phong with a two-sided normal on premultiplied colour (opacity unchanged).
vec4 shade(vec4 c, vec3 p, vec3 toEye) {
    if (!shading || c.a <= 0.0) return c;
    vec3 g = gradientAt(p);
    float len = length(g);
    if (len <= 1e-6) return c;
    vec3 n = g / len;
    if (dot(n, toEye) < 0.0) n = -n;
    vec3 toLight = headlight ? toEye : lightDir;
    float diffuse = max(dot(n, toLight), 0.0);
    float specular = specularK * pow(max(dot(n, normalize(toLight + toEye)), 0.0), shininess);
    return vec4(c.rgb * (ambient + diffuseK * diffuse) + specular * c.a, c.a);
}
