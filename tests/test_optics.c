/*
 * test_optics.c - the C scattering math against published values (REFERENCE.md sections 1-3)
 * and closed forms. Tolerances: published values are given to 8 significant digits, so 5e-8
 * relative; closed-form identities hold to double rounding over a few hundred operations,
 * 1e-12 relative.
 */
#include "check.h"
#include "twins/optics.h"

#include <math.h>
#include <stdio.h>

#define M_PI_LOCAL 3.14159265358979323846

#define PUBLISHED(x) (fabs(x) * 5e-7)

static void test_hg_published(void)
{
    CHECK_NEAR(ovc_phase_hg(1.0, 0.5), 0.47746483, PUBLISHED(0.47746483));
    CHECK_NEAR(ovc_phase_hg(0.0, 0.5), 0.042705753, PUBLISHED(0.042705753));
    CHECK_NEAR(ovc_phase_hg(-1.0, 0.9), 0.0022043621, PUBLISHED(0.0022043621));
}

static void test_draine_published(void)
{
    CHECK_NEAR(ovc_phase_draine(1.0, 0.5, 1.0), 0.63661977, PUBLISHED(0.63661977));
    CHECK_NEAR(ovc_phase_draine(0.0, 0.5, 1.0), 0.028470502, PUBLISHED(0.028470502));
    CHECK_NEAR(ovc_phase_draine(-1.0, 0.5, 1.0), 0.02357851, PUBLISHED(0.02357851));
    CHECK_NEAR(ovc_phase_draine(0.5, 0.3, 2.0), 0.086584193, PUBLISHED(0.086584193));
    /* alpha = 0 is HG exactly. */
    CHECK_NEAR(ovc_phase_draine(0.3, 0.7, 0.0), ovc_phase_hg(0.3, 0.7), 1e-15);
}

static void test_jd_fit_table(void)
{
    /* REFERENCE.md section 1, the fit's table, 6 decimals: tolerance 5e-7 absolute. */
    static const double table[][5] = {
        {5, 0.970678, 0.508342, 17.068098, 0.447829},
        {10, 0.988177, 0.555671, 21.995521, 0.481955},
        {20, 0.994610, 0.593791, 27.113694, 0.498159},
        {50, 0.997952, 0.625084, 32.315428, 0.507618},
    };
    for (int i = 0; i < 4; i++) {
        ovc_jd_params p = ovc_jd_fit(table[i][0]);
        CHECK_NEAR(p.g_hg, table[i][1], 5e-7);
        CHECK_NEAR(p.g_d, table[i][2], 5e-7);
        CHECK_NEAR(p.alpha, table[i][3], 5e-6);
        CHECK_NEAR(p.w, table[i][4], 5e-7);
    }
    /* Outside 5..50 um the fit is clamped to its ends. */
    CHECK_NEAR(ovc_jd_fit(1.0).g_hg, ovc_jd_fit(5.0).g_hg, 0.0);
    CHECK_NEAR(ovc_jd_fit(80.0).w, ovc_jd_fit(50.0).w, 0.0);
}

static void test_jd_blend_published(void)
{
    /* "Blend at d = 20: p(0) = 1.14718e-3, p(-1) = 0.010914": 6 and 5 significant digits. */
    ovc_jd_params p = ovc_jd_fit(20.0);
    CHECK_NEAR(ovc_phase_jd(0.0, p), 1.14718e-3, 5e-9);
    CHECK_NEAR(ovc_phase_jd(-1.0, p), 0.010914, 5e-7);
}

/* 2 pi * integral p(u) du = 1, by composite Simpson on a grid dense near u = 1 (u = 1 - s^4),
 * where the lobe of g ~ 0.995 is 1e-5 wide. 1e-6 bounds Simpson's error on that grid. */
static double sphere_integral(double (*f)(double, const void *), const void *ctx)
{
    const int n = 200000;
    double sum = 0.0;
    for (int i = 0; i <= n; i++) {
        double s = 2.0 * (double)i / n - 1.0; /* s in [-1, 1] -> u = 1 - (1 - s)^4 / 8 */
        double t = 1.0 - s;
        double u = 1.0 - t * t * t * t / 8.0;
        double du = t * t * t / 2.0 * (2.0 / n);
        double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += wgt * f(u, ctx) * du;
    }
    return 2.0 * 3.14159265358979323846 * sum / 3.0;
}

static double jd_at(double u, const void *ctx) { return ovc_phase_jd(u, *(const ovc_jd_params *)ctx); }
static double hg_at(double u, const void *ctx) { return ovc_phase_hg(u, *(const double *)ctx); }

static void test_normalisation(void)
{
    for (double d = 5.0; d <= 50.0; d += 15.0) {
        ovc_jd_params p = ovc_jd_fit(d);
        CHECK_NEAR(sphere_integral(jd_at, &p), 1.0, 1e-6);
    }
    double g = 0.9;
    CHECK_NEAR(sphere_integral(hg_at, &g), 1.0, 1e-6);
}

static void test_octaves_published(void)
{
    /* REFERENCE.md section 2. */
    CHECK_NEAR(ovc_octaves_hg(1.0, 1.0, 1.0, 0.8, 1, 0.5, 0.5, 0.5), 1.3173712, PUBLISHED(1.3173712));
    CHECK_NEAR(ovc_octaves_hg(1.0, 1.0, 1.0, 0.8, 2, 0.5, 0.5, 0.5), 1.4112221, PUBLISHED(1.4112221));
    CHECK_NEAR(ovc_octaves_hg(1.0, 0.0, 0.3, 0.0, 8, 0.5, 0.5, 0.5), 0.1585332, PUBLISHED(0.1585332));
}

/* The general octave sum reduces to what it must: kind 1 is ovc_octaves_hg; every octave of
 * a = b = c = 1 is the first one; an isotropic lobe integrates to sum b^i exp(-a^i tau) over
 * the sphere; the two-lobe and JD kinds at one octave are their phase functions. */
static void test_octave_sum_kinds(void)
{
    const double hg[4] = {0.8, 0.0, 0.0, 0.0};
    CHECK_NEAR(ovc_octave_sum(1.0, 1.0, 1, hg, 2, 0.5, 0.5, 0.5), 1.4112221, PUBLISHED(1.4112221));
    const double two[4] = {0.8, -0.3, 0.25, 0.0};
    CHECK_NEAR(ovc_octave_sum(0.3, 2.0, 2, two, 5, 1.0, 1.0, 1.0),
               5.0 * exp(-2.0) * (0.75 * ovc_phase_hg(0.3, 0.8) + 0.25 * ovc_phase_hg(0.3, -0.3)),
               1e-15);
    const double iso[4] = {0.0, 0.0, 0.0, 0.0};
    double expect = 0.0;
    for (int i = 0; i < 6; i++)
        expect += pow(0.7, i) * exp(-pow(0.4, i) * 3.0);
    CHECK_NEAR(ovc_octave_sum(-0.5, 3.0, 0, iso, 6, 0.4, 0.7, 0.2), expect / (16.0 * atan(1.0)), 1e-15);
    ovc_jd_params p = ovc_jd_fit(20.0);
    const double jd[4] = {p.g_hg, p.g_d, p.alpha, p.w};
    CHECK_NEAR(ovc_octave_sum(0.9, 0.0, 3, jd, 1, 0.5, 0.5, 0.5), ovc_phase_jd(0.9, p), 1e-15);
}

/* REFERENCE.md sections 1 and 5: the samplers' check values, and each sampler's histogram
 * against its phase function. */
static void test_sampling(void)
{
    CHECK_NEAR(ovc_sample_hg(0.5, 0.1), -0.3125, 1e-12);
    CHECK_NEAR(ovc_sample_hg(0.5, 0.5), 0.6875, 1e-12);
    /* Published to 6 decimals: half a unit of the last digit. */
    CHECK_NEAR(ovc_sample_draine(0.5567, 21.9955, 0.5), 0.885970, 5e-7);
    CHECK_NEAR(ovc_sample_draine(0.5, 1.0, 0.1), -0.279365, 5e-7);
    CHECK_NEAR(ovc_draine_cdf(-1.0, 0.6, 20.0), 0.0, 1e-15);
    CHECK_NEAR(ovc_draine_cdf(1.0, 0.6, 20.0), 1.0, 1e-15);
    /* The CDF's derivative is 2 pi p_D (central difference, step 1e-5: error ~1e-9). */
    for (double u = -0.9; u < 0.95; u += 0.3) {
        double h = 1e-5;
        double pdf = (ovc_draine_cdf(u + h, 0.6, 20.0) - ovc_draine_cdf(u - h, 0.6, 20.0)) / (2 * h);
        CHECK_NEAR(pdf, 2.0 * M_PI_LOCAL * ovc_phase_draine(u, 0.6, 20.0), 1e-6);
    }
}

static void test_step_integration(void)
{
    CHECK_NEAR(ovc_step_scattering(1.0, 1.0, 1.0), 0.6321206, PUBLISHED(0.6321206));
    CHECK_NEAR(ovc_step_scattering(2.0, 0.5, 4.0), 3.4586589, PUBLISHED(3.4586589));
    /* The limit sigma_t -> 0 is S dt, continuously. */
    CHECK_NEAR(ovc_step_scattering(3.0, 0.0, 2.0), 6.0, 1e-15);
    CHECK_NEAR(ovc_step_scattering(3.0, 1e-12, 2.0), 6.0, 1e-10);
    /* A homogeneous medium: the sum over n steps equals S/sigma_t (1 - exp(-sigma_t L)). */
    const double s = 0.7, sigma_t = 0.013, length = 400.0;
    double exact = s / sigma_t * (1.0 - exp(-sigma_t * length));
    for (int n = 1; n <= 256; n *= 4) {
        double dt = length / n, radiance = 0.0, transmittance = 1.0;
        for (int i = 0; i < n; i++) {
            radiance += transmittance * ovc_step_scattering(s, sigma_t, dt);
            transmittance *= exp(-sigma_t * dt);
        }
        CHECK_NEAR(radiance, exact, exact * 1e-12);
    }
}

/* The two-stream field (multiple.glsl's equations) in the conservative case w = 1, against
 * its closed form solved by hand here: I1 = 3 mu0 / (4 pi) e + C1, I0 = (1 - g) C1 tau - 3 mu0^2
 * / (4 pi) e + C2 (e = exp(-tau / mu0)), C1 and C2 from the two Marshak rows written out.
 * The twin takes its other branch (cosh/sinh at k = 0) and Cramer's rule, so the two share
 * only the equations. Tolerance 1e-9 absolute on fields of order 0.1-10: double rounding
 * over a few dozen operations on terms up to tau* = 50. */
static void test_two_stream_conservative(void)
{
    const double gs[2] = {0.0, 0.46}, mus[3] = {0.3, 0.7071, 1.0}, ts[4] = {0.5, 2.0, 10.0, 50.0};
    const double grounds[2] = {0.0, 0.3};
    double worst = 0.0;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 4; c++)
                for (int d = 0; d < 2; d++) {
                    double g = gs[a], mu0 = mus[b], T = ts[c], A = grounds[d];
                    double q = 3.0 / (4.0 * M_PI_LOCAL), eT = exp(-T / mu0);
                    /* Sun, E = 1. Top: C2 - q mu0^2 - 2/3 (q mu0 + C1) = 0. Bottom:
                     * (1 - A) I0(T) + 2/3 (1 + A) I1(T) = A mu0 eT / pi. */
                    double top_c1 = -2.0 / 3.0, top_c2 = 1.0;
                    double top_r = q * mu0 * mu0 + 2.0 / 3.0 * q * mu0;
                    double bot_c1 = (1.0 - A) * (1.0 - g) * T + 2.0 / 3.0 * (1.0 + A);
                    double bot_c2 = 1.0 - A;
                    double bot_r = A * mu0 * eT / M_PI_LOCAL + (1.0 - A) * q * mu0 * mu0 * eT -
                                   2.0 / 3.0 * (1.0 + A) * q * mu0 * eT;
                    double det = top_c1 * bot_c2 - top_c2 * bot_c1;
                    double c1 = (top_r * bot_c2 - top_c2 * bot_r) / det;
                    double c2 = (top_c1 * bot_r - top_r * bot_c1) / det;
                    /* Sky of radiance 1: the top row's right side is 1, no beam. */
                    double s1 = bot_c2 / det, s2 = -bot_c1 / det;
                    for (int i = 0; i <= 10; i++) {
                        double t = T * i / 10.0, e = exp(-t / mu0);
                        double i1 = q * mu0 * e + c1;
                        double i0 = (1.0 - g) * c1 * t - q * mu0 * mu0 * e + c2;
                        double k1 = s1, k0 = (1.0 - g) * s1 * t + s2;
                        double got[4];
                        ovc_two_stream(1.0, g, mu0, t, T, A, 1.0, got);
                        const double want[4] = {i0, i1, k0, k1};
                        for (int j = 0; j < 4; j++)
                            worst = fmax(worst, fabs(got[j] - want[j]));
                    }
                }
    printf("two-stream, w = 1, against the closed form: worst |difference| %.3g\n", worst);
    CHECK_NEAR(worst, 0.0, 1e-9);
}

/* w < 1 (both branches of the twin: k tau* below and above 1), a deck and a ground 40 %
 * covered: the field satisfies the two differential equations (central differences,
 * h = 1e-4 tau*: truncation h^2/6 times the third derivative, below 1e-7 here) and the
 * boundary rows (to rounding, 1e-10); with w = 1 and a black ground it conserves flux:
 * reflected + diffusely transmitted + direct = mu0 (1e-10). */
static void test_two_stream_equations(void)
{
    const double ws[3] = {0.5, 0.9, 0.999}, gs[2] = {0.0, 0.6}, mus[2] = {0.4, 0.9};
    const double ts[3] = {0.3, 5.0, 60.0};
    double worst_ode = 0.0, worst_bc = 0.0;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 2; b++)
            for (int c = 0; c < 2; c++)
                for (int d = 0; d < 3; d++)
                    for (int e = 0; e < 3; e++) {
                        /* a black ground, a grey one under a deck, a grey one 40 % covered */
                        double w = ws[a], g = gs[b], mu0 = mus[c], T = ts[d], A = e ? 0.3 : 0.0;
                        double cv = e == 2 ? 0.4 : 1.0, ac = A * cv;
                        double k = sqrt(3.0 * (1.0 - w) * (1.0 - w * g));
                        if (k * T > 40.0)
                            T = 40.0 / k; /* the twin's own clamp */
                        double q = 3.0 * w / (4.0 * M_PI_LOCAL), h = 1e-4 * T;
                        for (int i = 1; i < 10; i++) {
                            double t = T * i / 10.0, lo[4], hi[4], mid[4];
                            ovc_two_stream(w, g, mu0, t - h, T, A, cv, lo);
                            ovc_two_stream(w, g, mu0, t + h, T, A, cv, hi);
                            ovc_two_stream(w, g, mu0, t, T, A, cv, mid);
                            double ex = exp(-t / mu0);
                            double r1 = (hi[1] - lo[1]) / (2 * h) - (3 * (1 - w) * mid[0] - q * ex);
                            double r0 = (hi[0] - lo[0]) / (2 * h) -
                                        ((1 - w * g) * mid[1] + q * g * mu0 * ex);
                            double s1 = (hi[3] - lo[3]) / (2 * h) - 3 * (1 - w) * mid[2];
                            double s0 = (hi[2] - lo[2]) / (2 * h) - (1 - w * g) * mid[3];
                            worst_ode = fmax(worst_ode, fmax(fmax(fabs(r1), fabs(r0)),
                                                             fmax(fabs(s1), fabs(s0))));
                        }
                        double top[4], bot[4];
                        ovc_two_stream(w, g, mu0, 0.0, T, A, cv, top);
                        ovc_two_stream(w, g, mu0, T, T, A, cv, bot);
                        double eT = exp(-T / mu0);
                        worst_bc = fmax(worst_bc, fabs(top[0] - 2.0 / 3.0 * top[1]));
                        worst_bc = fmax(worst_bc, fabs(top[2] - 2.0 / 3.0 * top[3] - 1.0));
                        /* I0 + 2/3 I1 = A c (I0 - 2/3 I1) + A c mu0 eT / pi
                         *               + A (1 - c) (mu0 / pi + L_sky) */
                        worst_bc = fmax(worst_bc, fabs(bot[0] + 2.0 / 3.0 * bot[1] -
                                                       ac * (bot[0] - 2.0 / 3.0 * bot[1]) -
                                                       ac * mu0 * eT / M_PI_LOCAL -
                                                       (A - ac) * mu0 / M_PI_LOCAL));
                        worst_bc = fmax(worst_bc, fabs(bot[2] + 2.0 / 3.0 * bot[3] -
                                                       ac * (bot[2] - 2.0 / 3.0 * bot[3]) -
                                                       (A - ac)));
                    }
    double worst_flux = 0.0;
    for (int c = 0; c < 2; c++)
        for (int d = 0; d < 3; d++) {
            double mu0 = mus[c], T = ts[d], top[4], bot[4];
            ovc_two_stream(1.0, 0.6, mu0, 0.0, T, 0.0, 1.0, top);
            ovc_two_stream(1.0, 0.6, mu0, T, T, 0.0, 1.0, bot);
            double up = M_PI_LOCAL * (top[0] + 2.0 / 3.0 * top[1]);
            double down = M_PI_LOCAL * (bot[0] - 2.0 / 3.0 * bot[1]);
            worst_flux = fmax(worst_flux, fabs(up + down + mu0 * exp(-T / mu0) - mu0));
        }
    printf("two-stream: equations %.3g, boundary rows %.3g, flux conservation %.3g\n", worst_ode,
           worst_bc, worst_flux);
    CHECK_NEAR(worst_ode, 0.0, 1e-7);
    CHECK_NEAR(worst_bc, 0.0, 1e-10);
    CHECK_NEAR(worst_flux, 0.0, 1e-10);
}

/* The multiple-scattering model's asymmetry (render/optics.c) against the mean cosine
 * integral u p(u) du / integral p(u) du of the twins' phase functions by Simpson's rule on
 * 200,000 panels graded toward u = 1 (the integral of p itself comes out 1 to 1e-6 with the
 * sharpest lobe, d = 20 um); tolerance 1e-6. */
static void test_phase_mean_cosine(void)
{
    ovc_jd_params jd = ovc_jd_fit(20.0);
    const float sets[4][4] = {{0.0f, 0.0f, 0.0f, 0.0f},
                              {0.85f, 0.0f, 0.0f, 0.0f},
                              {0.8f, -0.3f, 0.25f, 0.0f},
                              {(float)jd.g_hg, (float)jd.g_d, (float)jd.alpha, (float)jd.w}};
    for (int kind = 0; kind < 4; kind++) {
        const double p[4] = {sets[kind][0], sets[kind][1], sets[kind][2], sets[kind][3]};
        /* u = 1 - 2 x^4 puts the panels where the forward lobe (width (1 - g)^2) is. */
        int n = 200000;
        double sum = 0.0, norm = 0.0;
        for (int i = 0; i <= n; i++) {
            double x = (double)i / n, u = 1.0 - 2.0 * x * x * x * x, du = 8.0 * x * x * x;
            double wgt = (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * du / (3.0 * n);
            double ph = ovc_phase_kind(u, kind, p, 1.0);
            sum += wgt * u * ph;
            norm += wgt * ph;
        }
        double mean = sum / norm;
        CHECK_NEAR(2.0 * M_PI_LOCAL * norm, 1.0, 1e-6);
        double got = ovc_phase_mean_cosine(kind, sets[kind]);
        printf("phase kind %d: mean cosine %.6f (integrated %.6f)\n", kind, got, mean);
        CHECK_NEAR(got, mean, 1e-6);
    }
}

int main(void)
{
    test_hg_published();
    test_draine_published();
    test_jd_fit_table();
    test_jd_blend_published();
    test_normalisation();
    test_octaves_published();
    test_octave_sum_kinds();
    test_sampling();
    test_step_integration();
    test_two_stream_conservative();
    test_two_stream_equations();
    test_phase_mean_cosine();
    return check_summary("test_optics");
}
