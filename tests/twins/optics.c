/*
 * optics.c (tests/twins) - scattering math in double precision, the twins of the shaders'
 * phase, octave and integration functions; see optics.h. Sources: Henyey & Greenstein
 * 1941; Draine 2003 (ApJ 598); Jendersie & d'Eon 2023, "An Approximate Mie Scattering Function
 * for Fog and Cloud Rendering" (SIGGRAPH talks), fit for 5-50 um; Wrenninge, Kulla & Lundqvist
 * 2013, "Oz: the great and volumetric"; Hillaire 2015, "Physically based and unified volumetric
 * rendering in Frostbite".
 */
#include "twins/optics.h"

#include <math.h>

#define OVC_INV_4PI 0.079577471545947667884

double ovc_phase_hg(double u, double g)
{
    double d = 1.0 + g * g - 2.0 * g * u;
    return OVC_INV_4PI * (1.0 - g * g) / (d * sqrt(d));
}

double ovc_phase_draine(double u, double g, double alpha)
{
    double norm = 1.0 + alpha * (1.0 + 2.0 * g * g) / 3.0;
    return ovc_phase_hg(u, g) * (1.0 + alpha * u * u) / norm;
}

double ovc_phase_jd(double u, ovc_jd_params p)
{
    return (1.0 - p.w) * ovc_phase_hg(u, p.g_hg) + p.w * ovc_phase_draine(u, p.g_d, p.alpha);
}

double ovc_octaves_hg(double sigma_s, double tau, double u, double g, int n, double a, double b,
                      double c)
{
    const double p[4] = {g, 0.0, 0.0, 0.0};
    return sigma_s * ovc_octave_sum(u, tau, 1, p, n, a, b, c);
}

double ovc_step_scattering(double s, double sigma_t, double dt)
{
    /* expm1 keeps 1 - exp(-x) exact to rounding for small x, where the plain difference would
     * cancel; the GLSL twin, lacking expm1, uses a series there instead. */
    if (sigma_t == 0.0)
        return s * dt;
    return s * -expm1(-sigma_t * dt) / sigma_t;
}

double ovc_phase_kind(double u, int kind, const double p[4], double scale)
{
    switch (kind) {
    case 0: return OVC_INV_4PI;
    case 1: return ovc_phase_hg(u, p[0] * scale);
    case 2: return (1.0 - p[2]) * ovc_phase_hg(u, p[0] * scale) + p[2] * ovc_phase_hg(u, p[1] * scale);
    default: {
        ovc_jd_params jd = {p[0] * scale, p[1] * scale, p[2], p[3]};
        return ovc_phase_jd(u, jd);
    }
    }
}

double ovc_octave_sum(double u, double tau, int kind, const double p[4], int n, double a,
                      double b, double c)
{
    double sum = 0.0, ai = 1.0, bi = 1.0, ci = 1.0;
    for (int i = 0; i < n; i++) {
        sum += bi * ovc_phase_kind(u, kind, p, ci) * exp(-ai * tau);
        ai *= a;
        bi *= b;
        ci *= c;
    }
    return sum;
}

double ovc_sample_hg(double g, double xi)
{
    if (fabs(g) < 1e-4)
        return 2.0 * xi - 1.0;
    double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * xi);
    double u = (1.0 + g * g - s * s) / (2.0 * g);
    return fmax(-1.0, fmin(1.0, u));
}

/* The antiderivative of (1 + alpha x^2) D(x)^(-3/2), D = a - b x (optics.h). */
static double draine_antiderivative(double x, double g, double alpha)
{
    double a = 1.0 + g * g, b = 2.0 * g, d = a - b * x, r = sqrt(d);
    return 2.0 / (b * r) + alpha / (b * b * b) * (2.0 * a * a / r + 4.0 * a * r -
                                                  2.0 / 3.0 * d * r);
}

double ovc_draine_cdf(double u, double g, double alpha)
{
    double lo = draine_antiderivative(-1.0, g, alpha);
    return (draine_antiderivative(u, g, alpha) - lo) / (draine_antiderivative(1.0, g, alpha) - lo);
}

double ovc_sample_draine(double g, double alpha, double xi)
{
    double lo = -1.0, hi = 1.0;
    for (int i = 0; i < 60 && hi - lo > 1e-12; i++) {
        double mid = 0.5 * (lo + hi);
        if (ovc_draine_cdf(mid, g, alpha) < xi)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* sinh(k t) / k, t at k = 0 (the series keeps it exact below k t = 1e-3). */
static double sinhc(double k, double t)
{
    double x = k * t;
    return fabs(x) < 1e-3 ? t * (1.0 + x * x / 6.0) : sinh(x) / k;
}

void ovc_two_stream(double w, double g, double mu0, double t, double depth_total, double ground,
                    double cover, double out[4])
{
    double k2 = 3.0 * (1.0 - w) * (1.0 - w * g), k = sqrt(fmax(k2, 0.0));
    double T = fmin(depth_total, 40.0 / fmax(k, 1e-6));
    t = fmin(fmax(t, 0.0), T);
    double iw = 1.0 / (1.0 - w * g), q = 3.0 * w * OVC_INV_4PI;
    double den = 1.0 - k2 * mu0 * mu0;
    if (fabs(den) < 1e-3)
        den = den < 0.0 ? -1e-3 : 1e-3;
    double alpha = -q * (1.0 + g * (1.0 - w)) * mu0 * mu0 / den;
    double beta = (-alpha / mu0 - q * g * mu0) * iw;
    /* basis[j][where][0 value, 1 I1], where: 0 top, 1 bottom, 2 at t */
    double f[2][3][2];
    if (k * T < 1.0) {
        const double at[3] = {0.0, T, t};
        for (int i = 0; i < 3; i++) {
            double c = cosh(k * at[i]), s = sinhc(k, at[i]);
            f[0][i][0] = c;
            f[0][i][1] = iw * k2 * s;
            f[1][i][0] = s;
            f[1][i][1] = iw * c;
        }
    } else {
        double p = k * iw;
        const double at[3] = {0.0, T, t};
        for (int i = 0; i < 3; i++) {
            double e1 = exp(-k * at[i]), e2 = exp(-k * (T - at[i]));
            f[0][i][0] = e1;
            f[0][i][1] = -p * e1;
            f[1][i][0] = e2;
            f[1][i][1] = p * e2;
        }
    }
    double ac = ground * cover;
    const double top[2] = {1.0, -2.0 / 3.0}, bot[2] = {1.0 - ac, 2.0 / 3.0 * (1.0 + ac)};
#define ROW(r, v) ((r)[0] * (v)[0] + (r)[1] * (v)[1])
    double m11 = ROW(top, f[0][0]), m12 = ROW(top, f[1][0]);
    double m21 = ROW(bot, f[0][1]), m22 = ROW(bot, f[1][1]);
    double det = m11 * m22 - m12 * m21;
    double eb = exp(-T / mu0), et = exp(-t / mu0);
    const double part[2] = {alpha, beta};
    double r1 = -ROW(top, part);
    double lit = cover * eb + (1.0 - cover);
    double r2 = ground * mu0 * lit * (4.0 * OVC_INV_4PI) - ROW(bot, part) * eb; /* 1/pi */
#undef ROW
    double a = (r1 * m22 - m12 * r2) / det, b = (m11 * r2 - m21 * r1) / det;
    double rs = ground * (1.0 - cover);
    double as = (m22 - m12 * rs) / det, bs = (m11 * rs - m21) / det;
    out[0] = a * f[0][2][0] + b * f[1][2][0] + alpha * et;
    out[1] = a * f[0][2][1] + b * f[1][2][1] + beta * et;
    out[2] = as * f[0][2][0] + bs * f[1][2][0];
    out[3] = as * f[0][2][1] + bs * f[1][2][1];
}

double ovc_ms_light(int series, double u, double mu_s, double mu0, double tau_sun, double above,
                    double below, double w, double g, double phase_u, double ground, double cover,
                    double sky)
{
    double f = g > 0.0 ? g * g : 0.0, scale = 1.0 - w * f;
    double wp = (1.0 - f) * w / scale, gp = (g - f) / (1.0 - f);
    double field[4];
    ovc_two_stream(wp, gp, fmax(mu0, 0.2), scale * above, scale * (above + below), ground, cover,
                   field);
    double i0 = field[0] + sky * field[2], i1 = field[1] + sky * field[3];
    double light = f * (i0 + mu_s * i1) + (1.0 - f) * (i0 + gp * mu_s * i1);
    double direct = exp(-tau_sun), beam = phase_u * direct;
    if (series && f > 0.0) {
        double gf = cbrt(g * (1.0 - (1.0 - g) / ((1.0 + g) * (1.0 + g))));
        double x = w * f * tau_sun, term = direct, sum = direct, gn = 1.0;
        double total = exp(-scale * tau_sun);
        for (int n = 1; n <= 8; n++) {
            term *= x / n;
            gn *= gf;
            double weight = n == 8 ? fmax(total - sum, 0.0) : term;
            sum += term;
            beam += weight * (f * ovc_phase_hg(u, gn) + (1.0 - f) * ovc_phase_hg(u, gp * gn));
        }
    } else {
        beam += (1.0 - f) * ovc_phase_hg(u, gp) * fmax(exp(-scale * tau_sun) - direct, 0.0);
    }
    return light + beam;
}
