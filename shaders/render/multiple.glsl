// multiple.glsl - multiple scattering that holds from thin cloud to a thick deck: each cloud
// sample is lit as if it sat in a plane-parallel slab (the local-slab model), whose diffuse
// light is the delta-Eddington two-stream solution and whose forward-scattered sunlight is a
// series of orders. Replaces the octave sum and the height-fraction ambient when
// lighting.multiple_scattering is TWO_STREAM or TWO_STREAM_SERIES (interface.h OVC_MS_*).
//
// Delta-Eddington (Joseph, Wiscombe & Weinman 1976): the phase function's forward peak, a
// fraction f = g^2, is treated as unscattered: tau' = (1 - w f) tau, w' = (1 - f) w / (1 - w f),
// g' = g / (1 + g). Eddington's radiance I = I0 + mu I1 (mu the cosine of the propagation
// direction with the local up) then solves, per unit sun irradiance E and depth tau' from the
// top (Chandrasekhar's convention, tau downward, sun at mu0):
//   dI1/dtau = 3 (1 - w) I0 - 3 w E / (4 pi) exp(-tau / mu0)
//   dI0/dtau = (1 - w g) I1 + 3 w E g mu0 / (4 pi) exp(-tau / mu0)
// with Marshak's boundary conditions: at the top the downward diffuse flux is the sky's,
// pi (I0 - 2 I1 / 3) = pi L_sky; at the bottom the ground reflects what reaches it,
// I0 + 2 I1 / 3 = A (I0 - 2 I1 / 3) + A mu0 E exp(-tau*/mu0) / pi (Lambertian albedo A).
// Homogeneous solutions exp(+-k tau), k^2 = 3 (1 - w) (1 - w g) (cosh and sinh(k tau)/k
// where k tau* < 1, which stays exact as w -> 1, k -> 0); the particular one
//   I0p = alpha exp(-tau/mu0), alpha = -(3 w E / 4 pi) (1 + g (1 - w)) mu0^2 / (1 - k^2 mu0^2)
//   I1p = beta exp(-tau/mu0),  beta = (-alpha / mu0 - 3 w E g mu0 / 4 pi) / (1 - w g).
// The light a sample scatters toward the camera (propagation cosine mu_s, cosine u with the
// sun's propagation) is then, per unit scattering coefficient (the march multiplies by
// albedo sigma_t):
//   L = p(u) E exp(-tau_sun)                                 single scattering, exact
//     + f (I0 + mu_s I1) + (1 - f) (I0 + g' mu_s I1)         the diffuse field, scattered by
//                                                            the peak (unchanged) and by the
//                                                            rest of the phase function
//     + beam                                                 sunlight scattered by the peak
// The march attenuates with the full extinction, so the peak's scattering of the diffuse light
// toward the camera (f I(mu_s)) is part of the source. TWO_STREAM scatters the peak-scattered
// sunlight E (exp(-tau_sun') - exp(-tau_sun)) with p' = HG(g') only (delta-Eddington's
// beam); TWO_STREAM_SERIES splits it into orders n >= 1 of forward scattering, weighted by
// the Poisson law exp(-tau_sun) (w f tau_sun)^n / n!, each spread around the sun as
// HG(g_f^n) (HG's Legendre moments g^l multiply under convolution) and scattered toward the
// camera by the peak, f HG(u; g_f^n), and by the rest, (1 - f) HG(u; g' g_f^n); g_f is the
// peak's eccentricity that keeps the phase function's third moment, g_f^3 = g (1 - (1 - g) /
// (1 + g)^2). Orders past 8 are lumped into the 8th (energy exact).
// Local slab: uniform layers give tau above and below the sample exactly (extinction times
// the height to the top and from the base); in shaped clouds tau above is tau_sun mu0 (the
// light march's; a three-sample probe straight up where there is no sun) and tau below a
// three-sample probe straight down to the layer base (clouds.comp.glsl).
// mu0 below 0.2 is taken as 0.2 for the slab's geometry (clouds lit from the side). The
// ground under a shaped layer is lit as the layer's coverage says: the covered part through
// the local slab, the rest by the open sun and sky; under a uniform layer all of it is
// covered. Units: radiance per unit sun irradiance (or per the sky's radiance), 1/sr; optical
// depths.
// The solver is render/two_stream.glsl. Checked on the slabs of tests/test_truth_slab.c by
// overcast-bench --slabs (README "Multiple scattering").

#include "render/two_stream.glsl"

// The asymmetry of the whole phase function (its mean cosine), from the CPU.
float ms_phase_g() { return ovc_render.phase_g; }

// The light per unit scattering coefficient that a sample scatters toward the camera:
// u = dot(d, l); mu_s, mu0: the cosines of the scattered light's propagation (-d) and of the
// sun with the local up; tau_sun the light march's optical depth toward the sun (>= 1e3: in
// the planet's shadow); depth_above, depth_below the local slab's optical depths (vertical);
// cover the fraction of the ground under cloud (two_stream.glsl).
vec3 ms_light(float u, float mu_s, float mu0, float tau_sun, float depth_above,
              float depth_below, float albedo, float cover)
{
    float g = ms_phase_g();
    float f = g > 0.0 ? g * g : 0.0;
    float w = albedo;
    float scale = 1.0 - w * f;
    float wp = (1.0 - f) * w / scale;
    float gp = (g - f) / (1.0 - f);
    bool lit = ovc_render.sun_visible != 0 && tau_sun < 1e3 && mu0 > -0.2;
    float mu0s = max(mu0, 0.2);
    vec4 field = two_stream(wp, gp, mu0s, scale * depth_above,
                            scale * (depth_above + depth_below), ovc_render.ground_albedo,
                            cover);
    vec3 sun_e = lit ? ovc_render.sun_irradiance : vec3(0.0);
    vec3 i0 = sun_e * field.x + ovc_render.ambient_sky * field.z;
    vec3 i1 = sun_e * field.y + ovc_render.ambient_sky * field.w;
    vec3 light = f * (i0 + mu_s * i1) + (1.0 - f) * (i0 + gp * mu_s * i1);
    if (!lit)
        return light;
    float direct = exp(-tau_sun);
    float beam = 0.0;
    beam += cloud_phase(u, 1.0) * direct;
    if (ovc_render.ms_model == OVC_MS_TWO_STREAM_SERIES && f > 0.0) {
        float gf = pow(g * (1.0 - (1.0 - g) / ((1.0 + g) * (1.0 + g))), 1.0 / 3.0);
        float x = w * f * tau_sun, term = direct, sum = direct, gn = 1.0;
        float total = exp(-scale * tau_sun);
        for (int n = 1; n <= 8; n++) {
            term *= x / float(n);
            gn *= gf;
            float weight = n == 8 ? max(total - sum, 0.0) : term;
            sum += term;
            beam += weight * (f * phase_hg(u, gn) + (1.0 - f) * phase_hg(u, gp * gn));
        }
    } else {
        beam += (1.0 - f) * phase_hg(u, gp) * max(exp(-scale * tau_sun) - direct, 0.0);
    }
    return light + ovc_render.sun_irradiance * beam;
}
