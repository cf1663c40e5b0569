// reference.comp.glsl - the ground truth: a progressive volumetric path tracer of the same
// cloud field, sun and ambient as the real-time renderer (clouds.comp.glsl), with true
// multiple scattering. Persistent paths: every pixel keeps its path's whole state in a
// storage buffer (OvcPath) and each dispatch advances it by at most OVC_TRUTH_STEPS tentative
// collisions, so a walk of any length spans as many dispatches as it needs and no driver loop
// limit (llvmpipe ends a shader invocation's loops after about 65,000 iterations) can end it;
// a pixel that finishes a path starts its next sample in the same dispatch, until it has
// `u_samples`. module/src/reference.c dispatches until no pixel has work left.
//
// Radiance along the eye ray (Novak et al. 2018; pbrt-v4 ch. 14):
//   free flights by delta tracking inside the layers' shells (shells.glsl) against each
//   layer's majorant sigma_bar = its extinction at density 1 (density <= 1, so sigma_t <=
//   sigma_bar); every flight ends at the ground (the planet is solid). At a real collision
//   the path's weight is multiplied by the albedo (the absorption expectation) and continues
//   in a direction sampled from the phase function (pathtrace.glsl: HG, two-lobe,
//   HG + Draine, exact importance sampling, so the weight needs no phase ratio);
//   the sun is a disk of 0.2675 deg radius: at every real collision a next-event direction
//   uniform in the disk (weight x p(u) x E_sun x T_sun, T_sun by ratio tracking through the
//   shells, 0 behind the ground), combined by multiple importance sampling (power heuristic)
//   with the phase-sampled direction, which scores the disk's radiance when the path escapes
//   into it;
//   a path leaving upward collects the sky radiance L_sky (ambient_sky) once; one that reaches
//   the ground becomes a Lambertian bounce of albedo rho_g (ground_albedo; 0 absorbs): next
//   event to the sun (E_sun mu_sun rho_g / pi x T_sun) and a cosine-sampled direction up;
//   Russian roulette from bounce 8 on (survival = the weight's luminance, at most 1) and on
//   ratio-tracked transmittances below 1/20 (survival T / (1/20)): unbiased, with no cap on
//   bounces or collisions (u_max_order > 0 ends paths after that many scattering events: a
//   decomposition aid, overcast_truth_render_orders, never the truth).
//   The eye ray's own escape adds nothing: the host's background is seen through T.
// Delta-scaling of the Jendersie-d'Eon phase's near-delta HG lobe (delta_fraction below).
// Transmittance of the eye ray by ratio tracking to the same end (ground or max distance).
// Outputs (storage buffers, added to at the end of each path): accum.rgb radiance sum,
// accum.a transmittance sum, moments the luminance-squared sum, for the mean and its standard
// error per pixel; `busy_pixels` counts the pixels with work left after this dispatch.
// Units: radiance relative to a sun of irradiance 1 at normal incidence; metres; 1/m.

#include "model/density.glsl"
#include "render/shells.glsl"
#include "render/lighting.glsl"
#include "truth/pathtrace.glsl"
#include "truth/interface.glsl"

layout(local_size_x = OVC_GROUP_SIDE, local_size_y = OVC_GROUP_SIDE) in;
layout(std430, binding = OVC_TRUTH_SSBO_ACCUM) buffer Accum { vec4 accum[]; }; // per pixel, rows
layout(std430, binding = OVC_TRUTH_SSBO_MOMENTS) buffer Moments { float moments[]; };

// A pixel's path between dispatches (std430: eight 16-byte rows).
struct OvcPath {
    vec4 origin;   // xyz the current ray's origin (camera-relative, m), w its distance so far
    vec4 dir;      // xyz its direction (unit), w where it ends (m)
    vec4 weight;   // rgb the path's throughput, w the last phase pdf (-1: not from the medium)
    vec4 radiance; // rgb this sample's radiance so far, w its eye ray's transmittance
    vec4 pending;  // rgb a next event's contribution before its transmittance, w that
                   // transmittance so far (ratio tracking of the eye and shadow rays)
    vec4 next;     // xyz the direction the path takes after its shadow ray
    uvec4 state;   // x the random state, y the stage, z bounces, w samples finished
    uvec4 ray;     // x the current ray's segment (shells.glsl's order)
};
layout(std430, binding = OVC_TRUTH_SSBO_PATHS) buffer Paths { OvcPath paths[]; };
layout(std430, binding = OVC_TRUTH_SSBO_ACTIVE) buffer Busy { uint busy_pixels; };

uniform ivec2 u_size;       // pixels
uniform int u_samples;      // paths per pixel in all
uniform uint u_seed;
uniform int u_max_order;    // scattering events a path may have (0: no limit, the truth)

const uint OVC_START = 0u;  // the next sample begins
const uint OVC_EYE = 1u;    // ratio tracking of the eye ray (its transmittance)
const uint OVC_FLIGHT = 2u; // delta tracking of a free flight
const uint OVC_SHADOW = 3u; // ratio tracking of a next event's shadow ray
const uint OVC_DONE = 4u;   // every sample is in accum

// The distance to the ground along (o, d), or a huge value.
float ground_distance(vec3 d, vec3 up, float h)
{
    vec2 g = ray_sphere(d, up, h, ovc_frame.planet_radius_m);
    return ray_sphere_hit(g) && g.x > 0.0 ? g.x : 3.0e38;
}

// The shell segments of the ray from camera-relative point o along d, up to t_end.
int point_segments(vec3 o, vec3 d, float t_end, out vec2 seg[OVC_MAX_SEGMENTS],
                   out int layer_of[OVC_MAX_SEGMENTS])
{
    vec3 up;
    float h = cloud_frame(o, up);
    return shell_segments(d, up, h, t_end, seg, layer_of);
}

// Delta-scaling of a near-delta forward lobe (Joseph, Wiscombe & Weinman 1976): with the
// Jendersie-d'Eon phase, whose HG lobe (g 0.9946 at d = 20 um, half of the scattering) is
// 0.3 deg wide, that lobe counts as no scattering at all: sigma_t' = sigma_t (1 - a f),
// albedo a' = a (1 - f) / (1 - a f), phase the Draine lobe alone, f the lobe's weight.
// Without it paths sent toward the sun by the lobe are fireflies thousands of times the mean
// that 256 paths per pixel did not average out. Its cost: the single-scattered sunlight loses
// the lobe's share of the phase function, 0.51 at 5 deg from the sun, 0.13 at 10, 0.03 at 20,
// 0.13 at 90 (README "Ground truth"). 0 for the other phase kinds (HG is scattered as it is).
float delta_fraction()
{
    vec4 p = ovc_render.phase_params;
    return ovc_render.phase_kind == OVC_PHASE_HG_DRAINE && p.x > 0.99 ? 1.0 - p.w : 0.0;
}

// The sun as a disk of angular radius 0.004675 rad (REFERENCE.md section 7): the cap's
// 1 - cos(radius) = 2 sin^2(radius / 2), and the uniform pdf over its solid angle. Its
// radiance is E_sun x OVC_SUN_PDF, so E_sun is the irradiance at normal incidence.
const float OVC_SUN_CAP = 1.0928e-5;
const float OVC_SUN_PDF = 1.0 / (6.28318531 * OVC_SUN_CAP);

// The path's working copy during a dispatch, and the current ray's shell segments.
OvcPath P;
vec2 seg[OVC_MAX_SEGMENTS];
int layer_of[OVC_MAX_SEGMENTS];
int seg_count;

// Makes (o, d) up to `end` the current ray, at the start of its first segment.
void begin_ray(vec3 o, vec3 d, float end)
{
    P.origin = vec4(o, 0.0);
    P.dir = vec4(d, end);
    seg_count = point_segments(o, d, end, seg, layer_of);
    P.ray.x = 0u;
    if (seg_count > 0)
        P.origin.w = seg[0].x;
}

// The ground along (o, d) from a point of the medium, or 3e38 (the sky).
float flight_end(vec3 o, vec3 d)
{
    vec3 up;
    float h = cloud_frame(o, up);
    return ground_distance(d, up, max(h, 0.01));
}

void finish_sample(int i)
{
    float lum = dot(P.radiance.rgb, vec3(0.2126, 0.7152, 0.0722));
    accum[i] += P.radiance;
    moments[i] += lum * lum;
    P.state.w += 1u;
    P.state.y = OVC_START;
}

// Starts a shadow ray toward `l` from the ray's origin worth `contribution`, or, when it is
// worth nothing or the ground is in the way, goes on at once (continue_path).
bool begin_shadow(vec3 l, vec3 contribution)
{
    vec3 o = P.origin.xyz;
    if (max(contribution.r, max(contribution.g, contribution.b)) <= 0.0 ||
        flight_end(o, l) < 3.0e38)
        return false;
    P.pending = vec4(contribution, 1.0);
    begin_ray(o, l, 3.0e38);
    P.state.y = OVC_SHADOW;
    return true;
}

// After a collision or a ground bounce (and its shadow ray): Russian roulette, then the free
// flight in the direction sampled there. False when the path ends.
bool continue_path(inout uint rng)
{
    if (u_max_order > 0 && P.state.z + 1u >= uint(u_max_order))
        return false; // a truncated trace (overcast_truth_render_orders): no more orders
    if (P.state.z >= 8u) {
        float survive = min(dot(P.weight.rgb, vec3(0.2126, 0.7152, 0.0722)), 1.0);
        if (rng_next(rng) >= survive)
            return false;
        P.weight.rgb /= survive;
    }
    P.state.z += 1u;
    vec3 o = P.origin.xyz, d = P.next.xyz;
    begin_ray(o, d, flight_end(o, d));
    P.state.y = OVC_FLIGHT;
    return true;
}

void main()
{
    ivec2 ij = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = u_size;
    if (ij.x >= size.x || ij.y >= size.y)
        return;
    int i = ij.y * size.x + ij.x;
    P = paths[i];
    if (P.state.y == OVC_DONE)
        return;
    uint rng = P.state.x;
    vec3 l = ovc_render.sun_dir, sun = ovc_render.sun_irradiance;
    int kind = ovc_render.phase_kind;
    vec4 phase = ovc_render.phase_params;
    float f = delta_fraction();
    if (f > 0.0)
        phase.w = 1.0; // what is left scatters with the Draine lobe alone
    // The segments of the ray in flight when the dispatch began.
    if (P.state.y != OVC_START)
        seg_count = point_segments(P.origin.xyz, P.dir.xyz, P.dir.w, seg, layer_of);
    for (int step = 0; step < OVC_TRUTH_STEPS; step++) {
        uint stage = P.state.y;
        if (stage == OVC_START) {
            if (P.state.w >= uint(u_samples)) {
                P.state.y = OVC_DONE;
                break;
            }
            rng = pcg_hash(uint(ij.x) + 65536u * uint(ij.y)) ^
                  pcg_hash(P.state.w * 0x9E3779B9u + u_seed);
            vec2 jitter = vec2(rng_next(rng), rng_next(rng));
            vec2 window_pos = ovc_frame.viewport.xy +
                              (vec2(ij) + jitter) / vec2(size) * ovc_frame.viewport.zw;
            vec3 d = camera_ray(window_pos);
            float t_end = min(ovc_render.max_distance_m,
                              ground_distance(d, ovc_frame.planet_up, ovc_frame.camera_height_m));
            P.weight = vec4(1.0, 1.0, 1.0, -1.0);
            P.radiance = vec4(0.0);
            P.pending = vec4(0.0, 0.0, 0.0, 1.0);
            P.state.z = 0u;
            begin_ray(vec3(0.0), d, t_end);
            P.state.y = OVC_EYE;
            continue;
        }
        vec3 o = P.origin.xyz, d = P.dir.xyz;
        int s = int(P.ray.x);
        if (s >= seg_count) { // the ray has left the shells: what its end means
            if (stage == OVC_EYE) { // its transmittance known, the same ray is the first flight
                P.radiance.w = P.pending.w;
                begin_ray(o, d, P.dir.w);
                P.state.y = OVC_FLIGHT;
            } else if (stage == OVC_SHADOW) {
                P.radiance.rgb += P.pending.rgb * P.pending.w;
                if (!continue_path(rng))
                    finish_sample(i);
            } else if (P.state.z == 0u) { // the eye ray escaped: the host's background
                finish_sample(i);
            } else if (P.dir.w < 3.0e38) { // the ground: a Lambertian bounce, or the end
                if (ovc_render.ground_albedo <= 0.0) {
                    finish_sample(i);
                    continue;
                }
                vec3 x = o + P.dir.w * d;
                vec3 n = normalize(vec3(x.xy + ovc_frame.camera_anchor_m.xy,
                                        x.z + ovc_frame.camera_anchor_m.z +
                                            ovc_frame.planet_radius_m));
                x += n * 0.05;
                P.weight.rgb *= ovc_render.ground_albedo;
                P.weight.w = -1.0;
                P.origin = vec4(x, 0.0);
                P.next = vec4(direction_around(n, sqrt(rng_next(rng)),
                                               6.28318531 * rng_next(rng)), 0.0);
                float mu = dot(n, l);
                vec3 c = mu > 0.0 && ovc_render.sun_visible != 0
                             ? P.weight.rgb * sun * mu * (1.0 / 3.14159265) : vec3(0.0);
                if (!begin_shadow(l, c) && !continue_path(rng))
                    finish_sample(i);
            } else { // escaped: the sky above, and the sun's disk reached by phase sampling
                vec3 up;
                cloud_frame(o, up);
                if (dot(d, up) > 0.0)
                    P.radiance.rgb += P.weight.rgb * ovc_render.ambient_sky;
                float last_pdf = P.weight.w;
                if (last_pdf > 0.0 && ovc_render.sun_visible != 0 &&
                    1.0 - dot(d, l) <= OVC_SUN_CAP) {
                    float mis = last_pdf * last_pdf /
                                (OVC_SUN_PDF * OVC_SUN_PDF + last_pdf * last_pdf);
                    P.radiance.rgb += P.weight.rgb * sun * OVC_SUN_PDF * mis;
                }
                finish_sample(i);
            }
            continue;
        }
        // One tentative collision in segment s.
        float majorant = ovc_layer[layer_of[s]].extinction;
        float t = P.origin.w + free_path(majorant, rng);
        if (t >= seg[s].y) {
            P.ray.x = uint(s + 1);
            if (s + 1 < seg_count)
                P.origin.w = seg[s + 1].x;
            continue;
        }
        P.origin.w = t;
        int layer;
        float sigma_t;
        cloud_density(o + t * d, true, layer, sigma_t);
        if (stage != OVC_EYE && layer >= 0) // light paths see the delta-scaled medium
            sigma_t *= 1.0 - ovc_layer[layer].albedo * f;
        if (stage != OVC_FLIGHT) {
            float tr = P.pending.w * (1.0 - sigma_t / majorant);
            if (tr < 0.05) { // Russian roulette: kept with probability tr / 0.05
                tr = rng_next(rng) * 0.05 < tr ? 0.05 : 0.0;
            }
            P.pending.w = tr;
            if (tr <= 0.0) // the rest of the ray adds nothing
                P.ray.x = uint(seg_count);
            continue;
        }
        if (rng_next(rng) * majorant >= sigma_t)
            continue; // a null collision
        // A real collision at x: the albedo, a next event toward the sun, a new direction.
        vec3 x = o + t * d;
        float a = ovc_layer[layer].albedo;
        P.weight.rgb *= a * (1.0 - f) / (1.0 - a * f);
        vec3 c = vec3(0.0), wl = l;
        if (ovc_render.sun_visible != 0) {
            float cu = 1.0 - rng_next(rng) * OVC_SUN_CAP;
            wl = direction_around(l, cu, 6.28318531 * rng_next(rng));
            float p = phase_kind(dot(d, wl), kind, phase, 1.0);
            float mis = OVC_SUN_PDF * OVC_SUN_PDF / (OVC_SUN_PDF * OVC_SUN_PDF + p * p);
            c = P.weight.rgb * p * sun * mis;
        }
        float u = sample_phase_cos(kind, phase, rng);
        P.weight.w = phase_kind(u, kind, phase, 1.0);
        P.next = vec4(direction_around(d, u, 6.28318531 * rng_next(rng)), 0.0);
        P.origin = vec4(x, 0.0);
        if (!begin_shadow(wl, c) && !continue_path(rng))
            finish_sample(i);
    }
    P.state.x = rng;
    paths[i] = P;
    if (P.state.y != OVC_DONE)
        atomicAdd(busy_pixels, 1u);
}
