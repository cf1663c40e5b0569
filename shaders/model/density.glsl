// density.glsl - the cloud field: density (dimensionless, 0..1) and extinction (1/m) at a
// point, after Schneider 2015 (Horizon Zero Dawn; GPU Pro 7) with the seed's three lookup
// textures (coverage map, type map, height gradient) and 3D noise.
//
// For the point at camera-relative offset o (metres, anchor ENU axes), in each layer:
//   altitude      a = |q - c| - R = (q.x^2 + q.y^2 + q.z^2 + 2 R q.z) / (|q - c| + R),
//                 q = camera_anchor + o, c = (0, 0, -R): no difference of planet-sized floats
//   fraction      f = (a - base) / thickness; outside [0, 1] the layer adds exactly 0
//   maps          u, t at the point's foot on the sphere, tangent-plane coordinates R s.xy,
//                 s = (q - c) / |q - c|  (weather_map.comp.glsl wrote them the same way),
//                 less the maps' wind drift since they were made (optics.zw): the coverage
//                 advects with the wind as the noise does
//   coverage      kappa = 1 if c >= 1, else saturate((u - theta) / edge); kappa = 0 adds 0
//   domes         core = saturate((u - theta) / (1 - theta)), 0 at a cloud's edge, 1 at its
//                 core; the cloud's top fraction top = mix(1, 0.25 + 0.75 sqrt(core), dome)
//                 with the type's dome strength, so heaped clouds rise toward their cores
//   profile       P = gradient(row = mix(lo, hi, t), f / top), 0 above the top     (clouds.c)
//   base shape    n = base noise at (fold(x) - v t + f skew dir) / 8192 m:
//                 shape = remap(n.r, L - 1, 1, 0, 1), L = 0.625 n.g + 0.25 n.b + 0.125 n.a
//   coverage cut  d0 = saturate(remap(shape P, 1 - kappa, 1, 0, 1)) kappa
//   erosion       D = detail fBm at (noise coordinate + 60 m curl (1 - f)) / 1024 m, wispy
//                 (D) at the base turning billowy (1 - D) by 20 % of the height;
//                 d = saturate(remap(d0, 0.35 (1 - d0) D', 1, 0, 1)): the edges, where d0
//                 is small, lose most
//   extinction    sigma_t = d * layer extinction
//   uniform layer d = 1 and sigma_t = the layer's extinction everywhere in its shell
// The layers are disjoint shells, so at most one contributes.
// Mapped weather (layers.glsl): each slot's coverage c, base, top and rows come from the
// weather map at the point (wmap_slot); its threshold theta = 1 - g(c) from the calibration
// table (the C twin ovc_coverage_threshold), its extinction and dome those of the row
// nearest row_hi, and overlapping slots add their extinctions. Units: metres, 1/m. The
// textures are bound by module/src/model/model.c at interface.h's units: the base and detail
// noise, the curl, the height-gradient table, the coverage/type maps (an array, one layer per
// cloud layer).

#include "lib/common.glsl"
#include "lib/frame.glsl"
#include "model/layers.glsl"

layout(binding = OVC_UNIT_NOISE_BASE) uniform highp sampler3D ovc_noise_base;
layout(binding = OVC_UNIT_NOISE_DETAIL) uniform highp sampler3D ovc_noise_detail;
layout(binding = OVC_UNIT_NOISE_CURL) uniform highp sampler2D ovc_noise_curl;
layout(binding = OVC_UNIT_PROFILE) uniform highp sampler2D ovc_profile;
layout(binding = OVC_UNIT_MAPS) uniform highp sampler2DArray ovc_maps;
layout(binding = OVC_UNIT_WEATHER_MAP) uniform highp sampler2DArray ovc_weather_map;
layout(binding = OVC_UNIT_MAPS_MAX) uniform highp sampler2DArray ovc_maps_max;

// Altitude above the anchor sphere and the foot's tangent-plane coordinates of offset o.
float cloud_altitude(vec3 o, out vec2 foot)
{
    float r = ovc_frame.planet_radius_m;
    vec3 q = ovc_frame.camera_anchor_m + o;
    vec3 d = vec3(q.xy, q.z + r);
    float len = length(d);
    foot = r * d.xy / len;
    return (dot(q, q) + 2.0 * r * q.z) / (len + r);
}

// The height above the anchor sphere of camera-relative point o and its local up.
float cloud_frame(vec3 o, out vec3 up)
{
    vec3 q = ovc_frame.camera_anchor_m + o;
    up = normalize(vec3(q.xy, q.z + ovc_frame.planet_radius_m));
    vec2 foot;
    return cloud_altitude(o, foot);
}

// The height fraction of `altitude` in layer i, or -1 outside its shell.
float layer_fraction(int i, float altitude)
{
    float f = (altitude - ovc_layer[i].base_m) * ovc_layer[i].inv_thickness;
    return (f >= 0.0 && f <= 1.0) ? f : -1.0;
}

// The procedural field (u, t) of layer i at a foot, less the maps' wind drift since they were
// made.
vec2 layer_field(int i, vec2 foot)
{
    vec2 moved = foot - ovc_layer[i].map_drift_m;
    return textureLod(ovc_maps, vec3(moved / (2.0 * ovc_layer[i].map_half_m) + 0.5,
                                     float(ovc_layer[i].map_layer)), 0.0).rg;
}

// Empty-space skipping (model/maps_max.comp.glsl): how far a ray from offset o along the unit
// direction d (anchor axes) may skip in shaped layer i because the 2 km coverage cell under
// it holds no cloud (its largest field value is <= the layer's threshold, so kappa is 0 in
// all of it), i.e. the distance until its foot leaves that cell; 0 where the cell may hold
// cloud. The foot moves with the horizontal part of d to within altitude / R (0.2 % at
// 13 km) and the cell's border of one map texel (500 m) covers more than that over a cell.
// Cells follow the maps' mirrored wrap beyond their 256 km.
float layer_empty_run(int i, vec3 o, vec3 d)
{
    float c = ovc_layer[i].coverage;
    if (ovc_layer[i].uniform_slab != 0 || c >= 1.0)
        return 0.0;
    vec2 foot;
    cloud_altitude(o, foot);
    float extent = 2.0 * ovc_layer[i].map_half_m, n = float(OVC_MAPS_CELLS);
    vec2 at = ((foot - ovc_layer[i].map_drift_m) / extent + 0.5) * n; // in cells
    vec2 cell = floor(at);
    vec2 m = mod(cell, 2.0 * n);
    m = mix(m, 2.0 * n - 1.0 - m, step(n, m)); // the mirrored wrap
    float top = texelFetch(ovc_maps_max, ivec3(ivec2(m), ovc_layer[i].map_layer), 0).r;
    if (c > 0.0 && top > ovc_layer[i].threshold)
        return 0.0;
    vec2 v = d.xy / extent * n; // cells per metre along the ray
    vec2 run = vec2(3.0e38);
    if (v.x > 1e-12) run.x = (cell.x + 1.0 - at.x) / v.x;
    if (v.x < -1e-12) run.x = (cell.x - at.x) / v.x;
    if (v.y > 1e-12) run.y = (cell.y + 1.0 - at.y) / v.y;
    if (v.y < -1e-12) run.y = (cell.y - at.y) / v.y;
    return min(run.x, run.y);
}

// Coverage edge kappa where the field is u, for coverage c and threshold theta (0 where the
// layer has no cloud), and the cloud's top as a fraction of the layer (domes).
float coverage_kappa(float u, float c, float theta, float edge, float dome, out float top)
{
    float core = clamp((u - theta) / max(1.0 - theta, 1e-3), 0.0, 1.0);
    top = mix(1.0, 0.25 + 0.75 * sqrt(core), dome);
    if (c <= 0.0)
        return 0.0;
    if (c >= 1.0)
        return 1.0;
    return clamp((u - theta) / edge, 0.0, 1.0);
}

// Coverage edge kappa of layer i at a foot, the type field and the cloud's top.
float layer_coverage(int i, vec2 foot, out float type_t, out float top)
{
    vec2 ut = layer_field(i, foot);
    type_t = ut.g;
    return coverage_kappa(ut.r, ovc_layer[i].coverage, ovc_layer[i].threshold,
                          ovc_layer[i].edge, ovc_layer[i].dome, top);
}

float layer_profile(int i, float type_t, float f)
{
    float row = mix(ovc_layer[i].row_lo, ovc_layer[i].row_hi, type_t);
    return textureLod(ovc_profile, vec2(f, (row + 0.5) / float(OVC_PROFILE_ROWS)), 0.0).r;
}

// The noise-shaped density of layer i at offset o, height fraction f, footprint kappa and
// profile value `profile`, with the layer medium's `extinction` (see the top).
float shaped_density(int i, vec3 o, float f, float kappa, float profile, float extinction,
                     bool detailed, out float sigma_t)
{
    sigma_t = 0.0;
    vec3 x = world_noise_coord(o) - ovc_layer[i].wind_offset_m +
             f * ovc_layer[i].skew_m * ovc_layer[i].wind_dir;
    vec4 n = texture(ovc_noise_base, x / OVC_NOISE_PERIOD_M);
    float low = 0.625 * n.g + 0.25 * n.b + 0.125 * n.a;
    float shape = remap(n.r, low - 1.0, 1.0, 0.0, 1.0);
    float d0 = clamp(remap(shape * profile, 1.0 - kappa, 1.0, 0.0, 1.0), 0.0, 1.0) * kappa;
    if (d0 <= 0.0)
        return 0.0;
    if (!detailed) {
        sigma_t = d0 * extinction;
        return d0;
    }
    vec2 curl = texture(ovc_noise_curl, x.xy / OVC_NOISE_PERIOD_M).rg * 2.0 - 1.0;
    vec3 xd = x + vec3(curl * 60.0 * (1.0 - f), 0.0);
    vec3 dn = texture(ovc_noise_detail, xd / OVC_DETAIL_PERIOD_M).rgb;
    float detail = 0.625 * dn.r + 0.25 * dn.g + 0.125 * dn.b;
    detail = mix(detail, 1.0 - detail, clamp(f * 5.0, 0.0, 1.0));
    float d = clamp(remap(d0, 0.35 * (1.0 - d0) * detail, 1.0, 0.0, 1.0), 0.0, 1.0);
    sigma_t = d * extinction;
    return d;
}

// ---- mapped weather (layers.glsl) ------------------------------------------------------------

// The weather map texture coordinate of anchor point q in generation g.
vec2 wmap_uv(int g, vec3 q)
{
    vec3 p = ovc_wgen[g].to_map * q + ovc_wgen[g].anchor_in_map_m;
    float r = ovc_wgen[g].radius_m;
    vec3 c = vec3(p.xy, p.z + r);
    vec2 xy = r * c.xy / length(c);
    vec2 lo = ovc_wgen[g].window_min_m + 0.5 * ovc_wmap_texel_m;
    vec2 hi = ovc_wgen[g].window_min_m + (1.0 / ovc_wgen[g].inv_extent - 0.5 * ovc_wmap_texel_m);
    return clamp(xy, lo, hi) * ovc_wgen[g].inv_extent;
}

// Weather slot i's weather at texture coordinates uv[g]: (coverage, base, top, row_lo) and
// row_hi, the two generations blended by their weights (heights and rows by weight times
// coverage).
vec4 wmap_slot(int i, vec2 uv0, vec2 uv1, out float row_hi)
{
    float w0 = ovc_wgen[0].weight, w1 = ovc_wgen[1].weight;
    vec4 a0 = vec4(0.0), a1 = vec4(0.0);
    float h0 = 0.0, h1 = 0.0;
    if (w0 > 0.0) {
        a0 = textureLod(ovc_weather_map, vec3(uv0, float(ovc_wgen[0].layer0 + i)), 0.0);
        h0 = textureLod(ovc_weather_map, vec3(uv0, float(ovc_wgen[0].layer0 + 4)), 0.0)[i];
    }
    if (w1 > 0.0) {
        a1 = textureLod(ovc_weather_map, vec3(uv1, float(ovc_wgen[1].layer0 + i)), 0.0);
        h1 = textureLod(ovc_weather_map, vec3(uv1, float(ovc_wgen[1].layer0 + 4)), 0.0)[i];
    }
    if (w1 <= 0.0) {
        row_hi = h0;
        return a0;
    }
    if (w0 <= 0.0) {
        row_hi = h1;
        return a1;
    }
    float c0 = w0 * a0.x, c1 = w1 * a1.x, sum = c0 + c1;
    float f0 = sum > 0.0 ? c0 / sum : w0;
    row_hi = mix(h1, h0, f0);
    return vec4(sum, mix(a1.yzw, a0.yzw, f0));
}

// The calibration g(c) (model.h): water rows' table, the cirriform row's, blended between
// rows 6 and 7 as a type blends toward cirrus.
float calibration_at(int table, float c)
{
    float x = clamp(c, 0.0, 1.0) * float(OVC_CALIBRATION_STEPS);
    int k = min(int(floor(x)), OVC_CALIBRATION_STEPS - 1);
    float t = x - float(k);
    int a = table * 20 + k, b = a + 1;
    float ga = ovc_calibration[a >> 2][a & 3], gb = ovc_calibration[b >> 2][b & 3];
    return ga + t * (gb - ga);
}

// Weather slot layer i's density at o (0 where it has none), with its extinction s and height
// fraction f; the point's weather map coordinates uv0, uv1 (wmap_uv) and altitude given.
float mapped_layer(int i, vec3 o, vec2 foot, float altitude, vec2 uv0, vec2 uv1, bool detailed,
                   out float s, out float f)
{
    s = 0.0;
    f = 0.0;
    float row_hi;
    vec4 a = wmap_slot(ovc_layer[i].map_layer, uv0, uv1, row_hi); // the layer's slot
    float c = a.x;
    if (c <= 0.0)
        return 0.0;
    f = (altitude - a.y) / max(a.z - a.y, 10.0);
    if (f < 0.0 || f > 1.0)
        return 0.0;
    int row = clamp(int(row_hi + 0.5), 0, OVC_PROFILE_ROWS - 1);
    float theta = 1.0 - mix(calibration_at(0, c), calibration_at(1, c),
                            clamp(row_hi - 6.0, 0.0, 1.0));
    vec2 ut = layer_field(i, foot);
    float top;
    float kappa = coverage_kappa(ut.r, c, theta, ovc_layer[i].edge,
                                 ovc_row_dome[row >> 2][row & 3], top);
    if (kappa <= 0.0 || f > top)
        return 0.0;
    float rowf = mix(a.w, row_hi, ut.g);
    float profile = textureLod(ovc_profile, vec2(f / top, (rowf + 0.5) /
                                                 float(OVC_PROFILE_ROWS)), 0.0).r;
    if (profile <= 0.0)
        return 0.0;
    return shaped_density(i, o, f, kappa, profile, ovc_row_extinction[row >> 2][row & 3],
                          detailed, s);
}

// Density (0..1) of the cloud field at camera-relative offset o; `layer` receives the layer
// index (-1 for none), `sigma_t` the extinction in 1/m and `fraction` the height fraction in
// that layer. With `uniform_layers` false, uniform layers read as empty (the light march
// takes their optical depth in closed form). With `detailed` false the detail erosion is
// skipped (the base shape d0, an upper bound). Mapped weather sums the slots that overlap
// there and names the one with the most extinction.
float cloud_density_full(vec3 o, bool uniform_layers, bool detailed, out int layer,
                         out float sigma_t, out float fraction)
{
    layer = -1;
    sigma_t = 0.0;
    fraction = 0.0;
    vec2 foot;
    float altitude = cloud_altitude(o, foot);
    // The program's variant (render.h's OVC_WEATHER_MAPPED_DEFINE) decides which kind of
    // weather this loop reads, so the other kind's code is compiled out. One loop for both:
    // llvmpipe counts every loop iteration of an invocation toward its limit, so a second
    // loop would shorten the reference tracer's longest walks.
    const bool mapped = OVC_WEATHER_MAPPED != 0;
    bool located = false;
    vec2 uv0 = vec2(0.0), uv1 = vec2(0.0);
    float best = 0.0, density = 0.0;
    for (int i = 0; i < ovc_layer_count; i++) {
        if (mapped) { // the slots that overlap here add; the densest names the point
            if (altitude < ovc_layer[i].base_m || altitude > ovc_layer[i].top_m)
                continue;
            if (!located) {
                if (ovc_wgen[0].weight > 0.0)
                    uv0 = wmap_uv(0, ovc_frame.camera_anchor_m + o);
                if (ovc_wgen[1].weight > 0.0)
                    uv1 = wmap_uv(1, ovc_frame.camera_anchor_m + o);
                located = true;
            }
            float s, f;
            float d = mapped_layer(i, o, foot, altitude, uv0, uv1, detailed, s, f);
            if (d <= 0.0)
                continue;
            sigma_t += s;
            if (s > best) {
                best = s;
                layer = i;
                density = d;
                fraction = f;
            }
            continue;
        }
        float f = layer_fraction(i, altitude);
        if (f < 0.0)
            continue;
        layer = i;
        fraction = f;
        if (ovc_layer[i].uniform_slab != 0) { // a uniform layer: the homogeneous slab
            if (!uniform_layers)
                return 0.0;
            sigma_t = ovc_layer[i].extinction;
            return 1.0;
        }
        float type_t, top;
        float kappa = layer_coverage(i, foot, type_t, top);
        if (kappa <= 0.0 || f > top)
            return 0.0;
        float profile = layer_profile(i, type_t, f / top);
        if (profile <= 0.0)
            return 0.0;
        return shaped_density(i, o, f, kappa, profile, ovc_layer[i].extinction, detailed,
                              sigma_t);
    }
    return density;
}

float cloud_density_at(vec3 o, bool uniform_layers, bool detailed, out int layer,
                       out float sigma_t)
{
    float fraction;
    return cloud_density_full(o, uniform_layers, detailed, layer, sigma_t, fraction);
}

float cloud_density(vec3 o, bool uniform_layers, out int layer, out float sigma_t)
{
    return cloud_density_at(o, uniform_layers, true, layer, sigma_t);
}

// The march's "cloud test" (the seed's cheap sample): the base shape d0 without the detail
// erosion. Erosion only removes density (d <= d0), so d0 = 0 proves the point empty.
float cloud_density_cheap(vec3 o, out int layer)
{
    float sigma_t;
    return cloud_density_at(o, true, false, layer, sigma_t);
}
