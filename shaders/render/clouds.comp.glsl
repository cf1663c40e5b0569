// clouds.comp.glsl - the cloud pass: per pixel of the cloud textures, march the visible
// segments of every layer's shell pair and integrate the volumetric radiance equation
// (Fong et al. 2017, the seed's "Fong's Radiance Equation"):
//
//   L(c, -v) = T(c, p) L_o + integral_0^|p-c| T(c, c + t v) S(c + t v) dt,   T = exp(-tau)
//
// with S = sigma_s (sun octaves + ambient) from lighting.glsl, each step integrated with
// Hillaire's energy-conserving formula (integration.glsl):
//   L += T S_int(S, sigma_t, dt),  T *= exp(-sigma_t dt)
// Segments: the ray is inside a layer between its base sphere (radius R + base) and its top
// sphere (R + top), both concentric with the anchor sphere: the interval inside the top sphere
// minus the interval inside the base sphere, up to two pieces per layer, from ray_sphere.glsl
// (exact in float at Earth radius). Steps: dt(t) = dt0 (1 + t / D), dt0 the layer's thickness
// over `march.y` (steps), D = `target.w` (the distance at which the step has doubled), each
// segment capped at 4 x steps samples by lengthening all its steps alike. TAA (the seed's
// unified TAA): the ray leaves from the pixel's blue-noise offset plus the N-rooks offset of
// the texel's visit v; each primary and light step samples inside frame segment v mod M of M,
// where the pixel's blue noise (shifted per frame) says (M: visits of a texel in the window);
// under reduced-rate marching (interleave b > 1) a frame marches one texel of every b x b
// block, the one its block_offset names, into a ring layer of the target's size over b; module/src/temporal/temporal.c combines the frames. Cheap march: outside cloud, samples stride two
// steps and skip the detail erosion (cloud_density_cheap, the seed's "cloud test"); a hit
// steps back to the stride's start and marches it with full samples, and 4 empty full samples
// in a row return to the cheap march. Empty-space skipping: a cheap step whose 2 km coverage
// cell holds no cloud (density.glsl layer_empty_run) jumps to where the ray leaves that cell
// (plain layers; a layer of coverage 0 is not marched at all, shells.glsl). The march ends at the planet's surface, at the host's
// depth, at `march.x`, or once T < 0.005 (early exit, which then sets T = 0).
// Light: per sample with cloud, `march.z` samples toward the sun of lengths l0 g^k (g the
// growth, 2 by default) give tau; l0 is lengthened where the steps would end inside the
// shaped layers, so a low sun's long way through them is always crossed (a tau cut short
// over-lights the cloud: at sunset 7x in single scattering; the local-slab models' beam falls
// as exp(-(1 - w g^2) tau), slower still), and the march stops once past that top (a thin
// deck under a high sun takes a few of its steps); fixed steps (growth 1, the seed preset's
// 10 x 19.6 m) stay as set. Uniform layers add theirs in closed form (extinction times the
// sun ray's length in the shell), so the slab's answer is exact. (Mesa llvmpipe ends a
// loop after 65535 iterations of its nested loops; in real use the march stays far below.)
// Hillaire's step formula is exact for any dt through a homogeneous piece, so the variable
// steps cost accuracy only where the density varies inside a step.
// Outputs: RGBA16F radiance (premultiplied RGB, transmittance A) and R32F the
// transmittance-weighted mean cloud distance sum (T_k-1 - T_k) t_k / (1 - T_final), in m.
// Units: metres, 1/m, radiance relative to a sun of irradiance 1 at normal incidence.

#include "model/density.glsl"
#include "render/shells.glsl"
#include "render/integration.glsl"
#include "render/lighting.glsl"

layout(local_size_x = OVC_GROUP_SIDE, local_size_y = OVC_GROUP_SIDE) in;
layout(rgba16f, binding = OVC_IMAGE_CLOUD_RADIANCE) writeonly uniform highp image2D u_radiance;
layout(r32f, binding = OVC_IMAGE_CLOUD_DISTANCE) writeonly uniform highp image2D u_distance;
layout(binding = OVC_UNIT_HOST_DEPTH) uniform highp sampler2D u_depth;
layout(binding = OVC_UNIT_BLUE_NOISE) uniform highp sampler2D u_blue_noise; // four channels

const float OVC_T_MIN = 0.005;         // early exit: what is left shows less than 1/200
const float OVC_SEGMENT_CAP = 4.0;     // at most 4 x steps samples per segment
const float OVC_CHEAP_STRIDE = 2.0;    // cheap samples stride two full steps
const int OVC_EMPTY_TO_CHEAP = 4;      // full samples in a row without cloud end the full march

// This pixel's blue noise (void-and-cluster, module/src/temporal/sampling.c): xy its sub-pixel offset,
// z and w where inside each primary and light step it samples.
vec4 pixel_noise(ivec2 pixel)
{
    return texelFetch(u_blue_noise, pixel & (OVC_BLUE_NOISE_SIDE - 1), 0);
}

// Where inside a step frame k samples, in [0, 1): frame segment k mod N of N, at the blue
// noise's point inside it, the noise shifted each frame (the seed's volumetric TAA).
float segment_jitter(float noise, float phase)
{
    return (float(ovc_render.taa_segment) + fract(noise + phase)) / float(ovc_render.taa_window);
}

// Distance along the eye ray `eye_dir` (unit, eye space) to the host's surface at window
// position `window_pos`, or a huge value where there is none.
float host_distance(vec2 window_pos, vec3 eye_dir)
{
    int kind = ovc_render.depth_kind;
    if (kind == OVC_DEPTH_NONE)
        return 3.0e38;
    ivec2 texel = ivec2(window_pos - ovc_frame.viewport.xy);
    float d = texelFetch(u_depth, texel, 0).r;
    if (kind == OVC_DEPTH_LOGARITHMIC) {
        float c = ovc_render.log_depth_c, far = ovc_render.log_depth_far_m;
        float w = (exp2(d * log2(c * far + 1.0)) - 1.0) / c;
        return d >= 1.0 ? 3.0e38 : w / max(-eye_dir.z, 1e-6);
    }
    float ndc_z = kind == OVC_DEPTH_GL ? 2.0 * d - 1.0 : d;
    vec2 ndc = (window_pos - ovc_frame.viewport.xy) / ovc_frame.viewport.zw * 2.0 - 1.0;
    vec4 eye = ovc_frame.inv_projection * vec4(ndc, ndc_z, 1.0);
    if (abs(eye.w) < 1e-20)
        return 3.0e38; // the infinite far plane
    vec3 p = eye.xyz / eye.w;
    return p.z < 0.0 ? length(p) : 3.0e38;
}

// The optical depth of uniform layers from offset o toward the sun, in closed form: each
// layer's extinction times the length of the sun ray inside its shell.
float uniform_depth_to_sun(vec3 o)
{
    vec3 l = ovc_render.sun_dir;
    float r = ovc_frame.planet_radius_m;
    vec3 up;
    float a = cloud_frame(o, up);
    float tau = 0.0;
    for (int i = 0; i < ovc_layer_count; i++) {
        if (ovc_layer[i].uniform_slab == 0)
            continue;
        float base = ovc_layer[i].base_m, top = ovc_layer[i].top_m;
        vec2 tt = ray_sphere(l, up, a - top, r + top);
        if (!ray_sphere_hit(tt) || tt.y <= 0.0)
            continue;
        vec2 inside = vec2(max(tt.x, 0.0), tt.y);
        float len = inside.y - inside.x;
        vec2 tb = ray_sphere(l, up, a - base, r + base);
        if (ray_sphere_hit(tb))
            len -= max(min(tb.y, inside.y) - max(tb.x, inside.x), 0.0);
        vec2 ground = ray_sphere(l, up, a, r);
        if (ray_sphere_hit(ground) && ground.x > 0.0)
            return 1e4; // the planet shadows the point
        tau += ovc_layer[i].extinction * max(len, 0.0);
    }
    return tau;
}

// How far the sun ray from offset o runs before it leaves the top of the highest shaped
// layer (0 where there is none, or the ray starts above it).
float shaped_reach(vec3 o)
{
    float top = -1e30;
    for (int i = 0; i < ovc_layer_count; i++)
        if (ovc_layer[i].uniform_slab == 0)
            top = max(top, ovc_layer[i].top_m);
    vec3 up;
    float a = cloud_frame(o, up), r = ovc_frame.planet_radius_m;
    if (top < a)
        return 0.0;
    vec2 tt = ray_sphere(ovc_render.sun_dir, up, a - top, r + top);
    return ray_sphere_hit(tt) ? max(tt.y, 0.0) : 0.0;
}

float optical_depth_to_sun(vec3 o, float jitter, int n)
{
    vec3 l = ovc_render.sun_dir;
    float tau = uniform_depth_to_sun(o), s = 0.0, step_len = ovc_render.light_step_m;
    // The steps reach out of the shaped layers: where l0 (g^n - 1) / (g - 1) falls short of
    // the way out (a low sun), every step is lengthened alike.
    float g = ovc_render.light_step_growth;
    float span = g > 1.0001 ? (pow(g, float(n)) - 1.0) / (g - 1.0) : float(n);
    float reach = 3.0e38;
    if (g > 1.0) { // growing steps; fixed ones (the seed's) stay as set
        reach = shaped_reach(o);
        step_len = max(step_len, reach / span);
    }
    for (int k = 0; k < OVC_MAX_LIGHT_STEPS; k++) {
        if (k >= n || s >= reach) // past the shaped layers' top nothing is left to sample
            break;
        int layer;
        float sigma_t;
        cloud_density(o + (s + jitter * step_len) * l, false, layer, sigma_t);
        tau += sigma_t * step_len;
        s += step_len;
        step_len *= ovc_render.light_step_growth;
    }
    return tau;
}

// The optical depth from offset o along the unit vector `dir` over `length` metres, from
// OVC_PROBE_SAMPLES samples of the base shape (no detail erosion) at the midpoints of equal
// pieces: the local slab's depth below a sample in a shaped cloud (straight down to its
// layer's base), and above it (straight up to the top) where the sun gives no tau.
const int OVC_PROBE_SAMPLES = 3;
float depth_probe(vec3 o, vec3 dir, float length)
{
    float piece = length / float(OVC_PROBE_SAMPLES), tau = 0.0;
    for (int k = 0; k < OVC_PROBE_SAMPLES; k++) {
        int layer;
        float sigma_t;
        cloud_density_at(o + (float(k) + 0.5) * piece * dir, true, false, layer, sigma_t);
        tau += sigma_t * piece;
    }
    return tau;
}

void main()
{
    // Reduced-rate marching: ring texel `texel` is the block_offset texel of the b x b block
    // `texel` of the cloud target (a block past the target's edge marches its edge texel, so
    // every ring texel holds a nearby value).
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(ovc_render.target_size);
    int b = ovc_render.interleave;
    if (texel.x * b >= size.x || texel.y * b >= size.y)
        return;
    ivec2 ij = min(texel * b + ovc_render.block_offset, size - 1);
    // The seed's pixel-area TAA: the ray starts at the pixel's blue-noise offset shifted by
    // this frame's N-rooks offset (toroidally: still one sample per row and column).
    vec4 noise = pixel_noise(ij);
    vec2 sub_pixel = fract(noise.xy + ovc_render.taa_rooks);
    vec2 window_pos = ovc_frame.viewport.xy + (vec2(ij) + sub_pixel) / vec2(size) * ovc_frame.viewport.zw;
    vec3 d = camera_ray(window_pos);
    vec3 eye_dir = transpose(ovc_frame.camera_to_anchor) * d;
    float t_end = min(ovc_render.max_distance_m, host_distance(window_pos, eye_dir));

    // The planet's surface hides what lies beyond it.
    vec3 up = ovc_frame.planet_up;
    float h = ovc_frame.camera_height_m, r = ovc_frame.planet_radius_m;
    vec2 ground = ray_sphere(d, up, h, r);
    if (ray_sphere_hit(ground) && ground.x > 0.0)
        t_end = min(t_end, ground.x);

    // Segments inside the shells, sorted by start.
    vec2 seg[OVC_MAX_SEGMENTS];
    int layer_of[OVC_MAX_SEGMENTS];
    int count = shell_segments(d, up, h, t_end, seg, layer_of);

    vec3 radiance = vec3(0.0);
    float transmittance = 1.0, distance_sum = 0.0;
    float u = dot(d, ovc_render.sun_dir);
    float steps = float(ovc_render.steps), growth = ovc_render.step_growth_m;
    float jitter = segment_jitter(noise.z, ovc_render.taa_noise_phase.x);
    float light_jitter = segment_jitter(noise.w, ovc_render.taa_noise_phase.y);
    for (int s = 0; s < OVC_MAX_SEGMENTS && transmittance > OVC_T_MIN; s++) {
        if (s >= count)
            break;
        int seg_layer = layer_of[s];
        float t0 = seg[s].x, t1 = seg[s].y;
        // dt(t) = dt0 (1 + t / D): a crossing from the camera takes `steps` samples; a
        // segment that would need more than 4 steps (e.g. along the horizon) has every step
        // lengthened alike.
        float dt0 = (ovc_layer[seg_layer].top_m - ovc_layer[seg_layer].base_m) / steps;
        float need = growth / dt0 * log((growth + t1) / (growth + t0));
        dt0 *= max(need / (OVC_SEGMENT_CAP * steps), 1.0);
        bool uniform_layer = ovc_layer[seg_layer].uniform_slab != 0;
        bool full = uniform_layer;
        int empty = 0;
        float t = t0;
        for (int k = 0; k < 16384 && t < t1 && transmittance > OVC_T_MIN; k++) {
            float dt = dt0 * (1.0 + t / growth) * (full ? 1.0 : OVC_CHEAP_STRIDE);
            dt = min(dt, t1 - t);
            float ts = t + jitter * dt;
            vec3 o = ts * d;
            int layer;
            if (!full) {
#if !OVC_WEATHER_MAPPED
                // Empty-space skipping: past a coverage cell without cloud in one step.
                float run = layer_empty_run(seg_layer, t * d, d);
                if (run > 0.0) {
                    t = min(t + run + 1.0, t1);
                    continue;
                }
#endif
                // The cloud test: a cheap sample over a long stride; on a hit, step back to
                // the stride's start and march it with full samples.
                if (cloud_density_cheap(o, layer) > 0.0) {
                    full = true;
                    empty = 0;
                } else {
                    t += dt;
                }
                continue;
            }
            // Level of detail: far samples skip the detail erosion and take half the light
            // steps (lod_distance_m; 0 never).
            bool far = ovc_render.lod_distance_m > 0.0 && ts > ovc_render.lod_distance_m;
            float sigma_t, f;
            float density = cloud_density_full(o, true, !far, layer, sigma_t, f);
            t += dt;
            if (density <= 0.0 || layer < 0) {
                if (!uniform_layer && ++empty >= OVC_EMPTY_TO_CHEAP)
                    full = false;
                continue;
            }
            empty = 0;
            int light_n = far ? max(1, ovc_render.light_steps / 2) : ovc_render.light_steps;
            float tau = ovc_render.sun_visible != 0 ? optical_depth_to_sun(o, light_jitter, light_n)
                                                    : 1e4;
            vec3 light;
            if (ovc_render.ms_model == OVC_MS_OCTAVES) {
                light = sun_octaves(u, tau) + ambient_light(f);
            } else {
                // The local slab (multiple.glsl): the sample's up, and its depths above and
                // below, exact in uniform layers.
                vec3 up_s;
                float alt = cloud_frame(o, up_s);
                float mu0 = dot(ovc_render.sun_dir, up_s);
                float drop = max(alt - ovc_layer[layer].base_m, 0.0);
                float rise = max(ovc_layer[layer].top_m - alt, 0.0);
                float below = sigma_t * drop, above = sigma_t * rise;
                if (ovc_layer[layer].uniform_slab == 0) {
                    below = depth_probe(o, -up_s, drop);
                    // Above: the light march's tau projected on the vertical; with no sun (or
                    // the planet's shadow) a probe up, so the sky still lights the tops.
                    above = tau < 1e3 ? tau * max(mu0, 0.2) : depth_probe(o, up_s, rise);
                }
                float cover = ovc_layer[layer].uniform_slab != 0
                                  ? 1.0 : clamp(ovc_layer[layer].coverage, 0.0, 1.0);
                light = ms_light(u, -dot(d, up_s), mu0, tau, above, below,
                                 ovc_layer[layer].albedo, cover);
            }
            vec3 source = ovc_layer[layer].albedo * sigma_t * light;
            vec3 step_light = vec3(step_scattering(source.r, sigma_t, dt),
                                   step_scattering(source.g, sigma_t, dt),
                                   step_scattering(source.b, sigma_t, dt));
            radiance += transmittance * step_light;
            float next = transmittance * exp(-sigma_t * dt);
            distance_sum += (transmittance - next) * ts;
            transmittance = next;
        }
    }
    // An early exit counts what is left as opaque: the last 1/200 would otherwise let the
    // sun's disk (10^5 times the sky) shine through a deck tens of optical depths thick.
    if (transmittance <= OVC_T_MIN)
        transmittance = 0.0;
    float covered = 1.0 - transmittance;
    imageStore(u_radiance, texel, vec4(radiance, transmittance));
    imageStore(u_distance, texel, vec4(covered > 1e-4 ? distance_sum / covered : 0.0));
}
