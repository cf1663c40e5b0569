// lighting.glsl - the light a cloud sample scatters toward the camera: Wrenninge's octaves of
// the sun's attenuated light with the chosen phase function, plus ambient light from the sky
// above and the ground below. One std140 block (C mirror ovc_render_block, module/src/render/render.h).
//
//   L_ms(u, tau) = E_sun sum_{i<N} b^i p(u; c^i g) exp(-a^i tau)        (Wrenninge et al. 2013)
//   S = sigma_s (L_ms + L_amb),  sigma_s = albedo sigma_t
//   L_amb = L_sky (0.4 + 0.6 f) + rho_g E_sun max(mu_sun, 0) / pi (1 - f) 0.5
// u = dot(d, l), d the marched ray's direction (away from the camera) and l the direction
// toward the sun: sunlight propagates along -l and reaches the camera along -d, and the cosine
// between those propagation directions is u, so u = 1 looking straight at the sun (forward
// scattering, the silver lining); tau the optical depth toward the sun; f the height
// fraction in the layer (sky light reaches tops better; the ground lights bases). The ambient
// terms are a cheap stand-in for the sky's multiple scattering: the atmosphere work replaces
// L_sky and E_sun. Phase kinds (interface.h OVC_PHASE_*): isotropic, HG(g), two-lobe HG,
// HG + Draine (Jendersie-d'Eon, parameters from the diameter fit on the CPU, or a hand-set
// blend). For HG kinds phase = (g, g2, w).
// Units: radiance relative to a sun of irradiance 1 at normal incidence; 1/m; m.
// C twins: ovc_phase_kind and ovc_octave_sum (tests/twins/optics.c).

#include "render/phase.glsl"

layout(std140, binding = OVC_UBO_RENDER) uniform OvcRender {
    vec3 sun_dir;              // unit, toward the sun, anchor ENU
    int sun_visible;           // 1 while the sun's disk is above the horizon
    vec3 sun_irradiance;       // linear RGB
    float ground_albedo;
    vec3 ambient_sky;          // linear RGB sky radiance
    float phase_g;             // the phase function's mean cosine (multiple.glsl)
    vec4 phase_params;         // JD: (g_hg, g_d, alpha, w); HG kinds: (g, g2, lobe weight, 0)
    float octave_a;            // Wrenninge's a (extinction), b (contribution), c (eccentricity)
    float octave_b;
    float octave_c;
    int octave_count;          // N
    float max_distance_m;
    int steps;                 // primary samples per layer crossing
    int light_steps;           // samples toward the sun
    float light_step_m;        // the first light step, m
    vec2 target_size;          // the cloud texture, px
    float light_step_growth;   // each light step is this times the one before
    float step_growth_m;       // distance at which the primary step has doubled, m
    int depth_kind;            // OVC_DEPTH_*
    float log_depth_c;         // logarithmic depth's C
    float log_depth_far_m;     // and its far distance, m
    int phase_kind;            // OVC_PHASE_*
    vec2 taa_rooks;            // this frame's N-rooks offset (0..1)
    int taa_segment;           // frame segment k mod N
    int taa_window;            // N (the TAA window; 1 without TAA)
    vec2 taa_noise_phase;      // this frame's shifts of the blue noise, primary and light march
                               // (R2 sequence, formed in double on the CPU)
    int ms_model;              // OVC_MS_*: octaves, two-stream, two-stream with the series
    int interleave;            // b: one texel of each b x b block is marched per frame
    ivec2 block_offset;        // which one, 0..b-1
    float lod_distance_m;      // beyond it a sample skips the detail erosion and takes half
                               // the light steps (0: never), m
    int pad1;
} ovc_render;

vec4 octave_params()
{
    return vec4(ovc_render.octave_a, ovc_render.octave_b, ovc_render.octave_c,
                float(ovc_render.octave_count));
}

float cloud_phase(float u, float scale)
{
    return phase_kind(u, ovc_render.phase_kind, ovc_render.phase_params, scale);
}

// Sun light scattered at u after optical depth tau toward the sun: the octave sum.
vec3 sun_octaves(float u, float tau)
{
    return ovc_render.sun_irradiance *
           octave_sum(u, tau, ovc_render.phase_kind, ovc_render.phase_params, octave_params());
}

vec3 ambient_light(float f)
{
    vec3 sky = ovc_render.ambient_sky * (0.4 + 0.6 * f);
    float sun_up = max(ovc_render.sun_dir.z, 0.0);
    vec3 ground = ovc_render.ground_albedo * ovc_render.sun_irradiance * sun_up *
                  (1.0 / OVC_PI) * (1.0 - f) * 0.5;
    return sky + ground;
}

#include "render/multiple.glsl"
