/*
 * optics.h (tests/twins) - the scattering math of the renderer in double-precision C: phase functions,
 * Wrenninge's multiple-scattering octaves, Hillaire's step integration. Each function is the C
 * twin of a GLSL function of the same name in shaders/ (ovc_phase_hg <-> phase_hg, ...); tests
 * compare the two, and the C side against published values (REFERENCE.md sections 1-3).
 * Convention: u = cos(theta), theta between the incident and the scattered propagation
 * directions (u = 1 straight forward); phase functions are in 1/sr and integrate to 1 over the
 * sphere.
 */
#ifndef OVERCAST_TWINS_OPTICS_H
#define OVERCAST_TWINS_OPTICS_H

#include "render/optics.h"

/* Henyey-Greenstein: (1/4pi) (1 - g^2) / (1 + g^2 - 2 g u)^(3/2), -1 < g < 1. */
double ovc_phase_hg(double u, double g);

/* Draine 2003: HG times (1 + alpha u^2) / (1 + alpha (1 + 2 g^2) / 3). alpha = 0 is HG,
 * alpha = 1 is Cornette-Shanks. */
double ovc_phase_draine(double u, double g, double alpha);

/* (1 - w) p_HG(u; g_hg) + w p_D(u; g_d, alpha). */
double ovc_phase_jd(double u, ovc_jd_params p);

/* Wrenninge et al. 2013 octaves with an HG lobe:
 * sum_{i<n} b^i sigma_s p_HG(u; c^i g) exp(-a^i tau). */
double ovc_octaves_hg(double sigma_s, double tau, double u, double g, int n, double a, double b,
                      double c);

/* The phase kinds of the renderer (shaders/render/phase.glsl phase_kind): 0 isotropic, 1 HG(p[0]),
 * 2 two-lobe (1 - p[2]) HG(p[0]) + p[2] HG(p[1]), 3 Jendersie-d'Eon with p = (g_hg, g_d,
 * alpha, w). Every eccentricity is multiplied by scale. */
double ovc_phase_kind(double u, int kind, const double p[4], double scale);

/* Wrenninge's octave sum with any phase kind, per unit sun irradiance:
 * sum_{i<n} b^i p_kind(u; c^i) exp(-a^i tau). */
double ovc_octave_sum(double u, double tau, int kind, const double p[4], int n, double a,
                      double b, double c);

/* Henyey-Greenstein importance sampling: the cosine u for a uniform xi in [0, 1), by the
 * inverse CDF u = (1 + g^2 - ((1 - g^2) / (1 - g + 2 g xi))^2) / (2 g); u = 2 xi - 1 for
 * |g| < 1e-4. */
double ovc_sample_hg(double g, double xi);

/* The CDF of Draine's phase function in u, P(u) = 2 pi integral_{-1}^{u} p_D(x) dx, in closed
 * form: with a = 1 + g^2, b = 2 g, D(x) = a - b x,
 *   integral (1 + alpha x^2) D^(-3/2) dx = (2 / b) D^(-1/2)
 *       + (alpha / b^3) (2 a^2 D^(-1/2) + 4 a D^(1/2) - (2/3) D^(3/2)),
 * normalised by its value at u = 1. Valid for 0.05 <= |g| (b^3 cancels below). */
double ovc_draine_cdf(double u, double g, double alpha);

/* Draine importance sampling: the u with ovc_draine_cdf(u) = xi, by bisection of the closed
 * form CDF to 1e-12 (the CDF is monotonic; no special cases away from g = 0). */
double ovc_sample_draine(double g, double alpha, double xi);

/* Hillaire 2015: the scattered light of one step of length dt through a homogeneous piece,
 * (S - S exp(-sigma_t dt)) / sigma_t, with its limit S dt as sigma_t -> 0. */
double ovc_step_scattering(double s, double sigma_t, double dt);

/* The delta-Eddington two-stream field of a plane-parallel slab (shaders/render/two_stream.glsl,
 * equations in multiple.glsl): at depth t of a slab of optical thickness depth_total, scaled
 * albedo w and asymmetry g, sun at cosine mu0 > 0, Lambertian ground albedo `ground` below, of
 * which the fraction `cover` lies under the cloud (the rest is lit by the open sun and sky):
 * out = (I0, I1) per unit sun irradiance, then (I0, I1) per unit sky radiance at the top. */
void ovc_two_stream(double w, double g, double mu0, double t, double depth_total, double ground,
                    double cover, double out[4]);

/* The local-slab light of shaders/render/multiple.glsl ms_light for a lit sample, per unit
 * scattering coefficient, sun irradiance 1 and sky radiance `sky`: series 1 is
 * TWO_STREAM_SERIES, 0 TWO_STREAM; g the phase function's mean cosine, phase_u its value at u. */
double ovc_ms_light(int series, double u, double mu_s, double mu0, double tau_sun, double above,
                    double below, double w, double g, double phase_u, double ground, double cover,
                    double sky);

#endif
