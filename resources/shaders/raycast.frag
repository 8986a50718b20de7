#version 330 core
// Front-to-back ray casting of the volume-rendering integral, the same maths as the CPU
// reference renderer (core/src/CpuRenderer.cpp): post-classified TF lookup, opacity corrected for
// the sample distance, optional Phong shading with gradient normals and a headlight.
in vec2 ndc;
out vec4 fragColor;

uniform mat4 invViewProj;
uniform vec3 halfExtent;
uniform vec3 spacing;
uniform sampler3D volumeTex;   // normalised to [0, 1] over the data range
uniform sampler2D tfTex;       // N x 1 RGBA lookup table
uniform float tableScale;      // normalised sample -> table coordinate
uniform float tableOffset;
uniform float tableSize;
uniform float stepMm;
uniform float alphaExponent;   // sample distance in voxel lengths
uniform vec3 background;
uniform bool clipEnabled;
uniform vec3 clipNormal;
uniform float clipOffset;
uniform bool shading;
uniform bool preIntegrated;
uniform sampler2D cumTex;      // N x 1: running integrals of tau*r, tau*g, tau*b, tau (pre-integration)
// Map TFs (the SOM designer): per-voxel map coordinates, the TF over the map.
uniform int classification;    // 0: 1D table; 1: grid map (2D texture); 2: spherical map (cube map);
                               // 3: pre-classified RGBA volume (the map's high-quality option)
uniform sampler3D coordTex;    // grid: x, y, foreground flag; sphere: (x, y, z + 1) / 2
uniform sampler2D mapTex;
uniform samplerCube mapCube;
uniform sampler3D rgbaTex;     // classification 3: the TF evaluated per voxel

vec4 rgbaAt(vec3 p) { return texture(rgbaTex, (p + halfExtent) / (2.0 * halfExtent)); }

vec4 cumAt(float u) { return texture(cumTex, vec2((u + 0.5) / tableSize, 0.5)); }

float sampleAt(vec3 p) { return texture(volumeTex, (p + halfExtent) / (2.0 * halfExtent)).r; }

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
    vec4 acc = vec4(0.0);
    float previous = -1.0;  // table coordinate at the slab's front
    for (float t = t0 + 0.5 * stepMm; t < t1 && acc.a < 0.995; t += stepMm) {
        vec3 p = pNear + dir * t;
        if (clipEnabled && dot(p, clipNormal) > clipOffset) {
            previous = -1.0;
            continue;
        }
        float alpha;
        vec3 rgb;
        if (classification == 3) {
            vec4 c = rgbaAt(p);
            if (c.a <= 0.0) continue;
            alpha = 1.0 - pow(1.0 - min(c.a, 0.9999), alphaExponent);
            rgb = c.rgb;
        } else if (classification != 0) {
            // Map TF: look the TF up at the voxel's map coordinates; background fades by a smooth
            // step of the flag (grid) or of the coordinate vector's norm (sphere).
            vec3 mc = texture(coordTex, (p + halfExtent) / (2.0 * halfExtent)).rgb;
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
            if (a0 <= 0.0) continue;
            alpha = 1.0 - pow(1.0 - min(a0, 0.9999), alphaExponent);
            rgb = c.rgb;
        } else {
        float u = clamp(sampleAt(p) * tableScale + tableOffset, 0.0, tableSize - 1.0);
        if (preIntegrated && previous >= 0.0 && abs(u - previous) > 1e-3) {
            // Simplified pre-integration (no attenuation inside the slab): the mean extinction and
            // extinction-weighted colour between the slab's two values, from the integral table.
            vec4 d = (cumAt(u) - cumAt(previous)) / (u - previous);
            previous = u;
            if (d.a <= 0.0) continue;
            alpha = 1.0 - exp(-d.a * alphaExponent);
            rgb = d.rgb / d.a;
        } else {
            previous = u;
            vec4 c = texture(tfTex, vec2((u + 0.5) / tableSize, 0.5));
            if (c.a <= 0.0) continue;
            alpha = 1.0 - pow(1.0 - min(c.a, 0.9999), alphaExponent);
            rgb = c.rgb;
        }
        }
        if (shading) {
            vec3 g = classification == 3
                ? -vec3(rgbaAt(p + vec3(spacing.x, 0, 0)).a - rgbaAt(p - vec3(spacing.x, 0, 0)).a,
                        rgbaAt(p + vec3(0, spacing.y, 0)).a - rgbaAt(p - vec3(0, spacing.y, 0)).a,
                        rgbaAt(p + vec3(0, 0, spacing.z)).a - rgbaAt(p - vec3(0, 0, spacing.z)).a) / (2.0 * spacing)
                : vec3(sampleAt(p + vec3(spacing.x, 0, 0)) - sampleAt(p - vec3(spacing.x, 0, 0)),
                       sampleAt(p + vec3(0, spacing.y, 0)) - sampleAt(p - vec3(0, spacing.y, 0)),
                       sampleAt(p + vec3(0, 0, spacing.z)) - sampleAt(p - vec3(0, 0, spacing.z))) / (2.0 * spacing);
            float len = length(g);
            if (len > 1e-6) {
                float diffuse = abs(dot(g / len, -dir));
                float specular = pow(diffuse, 32.0);
                rgb = rgb * (0.25 + 0.75 * diffuse) + vec3(0.3 * specular);
            }
        }
        float w = (1.0 - acc.a) * alpha;
        acc += vec4(w * rgb, w);
    }
    fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * background, 0.0, 1.0), 1.0);
}
