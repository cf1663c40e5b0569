// two_stream.glsl - the delta-Eddington two-stream field of a plane-parallel slab
// (Joseph, Wiscombe & Weinman 1976; Eddington's I = I0 + mu I1), for the local-slab
// multiple-scattering model of multiple.glsl, which states the equations, the boundary
// conditions (Marshak's, sky above, Lambertian ground below) and the solution used here:
//   I0 = A phi1 + B phi2 + alpha exp(-tau/mu0),   I1 = (dI0/dtau - ...)/(1 - w g)
// with phi = cosh(k tau), sinh(k tau)/k where k tau* < 1 (exact as w -> 1) and
// exp(-k tau), exp(-k (tau* - tau)) beyond (no cancellation in float however thick),
// A and B from the two boundary rows by Cramer's rule. Units: radiance per unit sun
// irradiance (.xy) and per unit sky radiance (.zw); optical depths.
// C twin: ovc_two_stream (tests/twins/optics.c).

#include "lib/common.glsl"

const float OVC_TWO_THIRDS = 0.666666667;

// sinh(k t) / k, which is t at k = 0.
float ovc_sinhc(float k, float t)
{
    float x = k * t;
    return abs(x) < 1e-3 ? t * (1.0 + x * x * (1.0 / 6.0)) : sinh(x) / k;
}

// The two-stream field at scaled depth t of a slab of scaled thickness depth_total:
// (I0, I1) per unit sun irradiance in .xy and per unit sky radiance in .zw. w, g: the scaled
// albedo and asymmetry; mu0 > 0; ground: Lambertian albedo under the slab; cover: the
// fraction of the ground the cloud covers (1 for a deck): the rest is lit by the open sun
// and sky, mu0 E + pi L_sky, and the bottom row becomes
//   I0 + 2/3 I1 = A c (I0 - 2/3 I1) + A c mu0 E exp(-tau*/mu0) / pi
//                 + A (1 - c) (mu0 E / pi + L_sky).
vec4 two_stream(float w, float g, float mu0, float t, float depth_total, float ground,
                float cover)
{
    float k2 = 3.0 * (1.0 - w) * (1.0 - w * g);
    float k = sqrt(max(k2, 0.0));
    // Past k tau* = 40 the bottom no longer reaches the top (exp(-40)).
    float big = 40.0 / max(k, 1e-6);
    float T = min(depth_total, big);
    t = clamp(t, 0.0, T);
    float iw = 1.0 / (1.0 - w * g);
    float q = 3.0 * w * OVC_INV_4PI;
    float den = 1.0 - k2 * mu0 * mu0;
    den = abs(den) < 1e-3 ? (den < 0.0 ? -1e-3 : 1e-3) : den; // k = 1/mu0: no w of a cloud
    float alpha = -q * (1.0 + g * (1.0 - w)) * mu0 * mu0 / den;
    float beta = (-alpha / mu0 - q * g * mu0) * iw;
    // Basis (value, I1 per unit) at 0, T and t.
    vec2 f1_0, f2_0, f1_T, f2_T, f1_t, f2_t;
    if (k * T < 1.0) {
        f1_0 = vec2(1.0, 0.0);
        f2_0 = vec2(0.0, iw);
        float C = cosh(k * T), S = ovc_sinhc(k, T);
        f1_T = vec2(C, iw * k2 * S);
        f2_T = vec2(S, iw * C);
        float Ct = cosh(k * t), St = ovc_sinhc(k, t);
        f1_t = vec2(Ct, iw * k2 * St);
        f2_t = vec2(St, iw * Ct);
    } else {
        float P = k * iw, eT = exp(-k * T);
        f1_0 = vec2(1.0, -P);
        f2_0 = vec2(eT, P * eT);
        f1_T = vec2(eT, -P * eT);
        f2_T = vec2(1.0, P);
        float e1 = exp(-k * t), e2 = exp(-k * (T - t));
        f1_t = vec2(e1, -P * e1);
        f2_t = vec2(e2, P * e2);
    }
    // Top row: I0 - 2/3 I1; bottom row: (1 - A c) I0 + 2/3 (1 + A c) I1.
    float ac = ground * cover;
    vec2 bc_top = vec2(1.0, -OVC_TWO_THIRDS);
    vec2 bc_bot = vec2(1.0 - ac, OVC_TWO_THIRDS * (1.0 + ac));
    float m11 = dot(bc_top, f1_0), m12 = dot(bc_top, f2_0);
    float m21 = dot(bc_bot, f1_T), m22 = dot(bc_bot, f2_T);
    float det = m11 * m22 - m12 * m21;
    float eb = exp(-T / mu0), et = exp(-t / mu0);
    float r1 = -dot(bc_top, vec2(alpha, beta));
    float r2 = ground * mu0 * mix(1.0, eb, cover) / OVC_PI - dot(bc_bot, vec2(alpha, beta)) * eb;
    float a = (r1 * m22 - m12 * r2) / det, b = (m11 * r2 - m21 * r1) / det;
    float rs = ground * (1.0 - cover); // the sky: r1 = 1, r2 = A (1 - c)
    float as = (m22 - m12 * rs) / det, bs = (m11 * rs - m21) / det;
    vec2 sun = a * f1_t + b * f2_t + vec2(alpha, beta) * et;
    vec2 sky = as * f1_t + bs * f2_t;
    return vec4(sun, sky);
}
