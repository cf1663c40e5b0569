/*
 * test_truth_slab.c - the reference tracer (truth/shaders/reference.comp.glsl) against answers
 * that share no code with it, on the one scene with trusted answers: a uniform slab 1000 m
 * thick with its base at 1500 m, the sun of irradiance 1 at 45 deg elevation, no sky light, a
 * black ground.
 *  - Below the slab (camera on the ground, albedo 1, HG g 0.85 and isotropic, tau 2, 10, 25,
 *    50; looking at the zenith and 30 deg up toward and away from the sun): a plain CPU Monte
 *    Carlo of the plane-parallel slab written here (its own random numbers, HG sampling and
 *    directions; next-event estimation toward a point sun at every collision, as REFERENCE.md
 *    section 11 asks, never binning).
 *  - Above a semi-infinite isotropic slab (tau 200, albedo 0.5, 0.9, 0.99; looking straight
 *    down and 45 deg down away from the sun): Chandrasekhar's exact reflection
 *    I(mu) = E w mu0 H(mu) H(mu0) / (4 pi (mu + mu0)), H by iteration of
 *    1/H(mu) = sqrt(1 - w) + (w/2) int_0^1 mu' H(mu') / (mu + mu') dmu' on Gauss-Legendre nodes,
 *    itself checked against its published value H(1) = 2.9078 (w = 1) and the exact moment
 *    int_0^1 H = (2 / w) (1 - sqrt(1 - w)). The CPU Monte Carlo is checked against it too.
 * A case passes when the tracer is within 1 % of the answer or within 3 combined standard
 * errors (compare(): estimated errors run low in heavy tails); every path must end by itself
 * (paths_cut 0).
 */
#define _POSIX_C_SOURCE 200809L

#include "check.h"
#include "overcast_truth.h"
#include "test_gl.h"
#include "view.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

/* ---- the CPU Monte Carlo of a plane-parallel slab -------------------------------------- */

typedef struct rng64 {
    uint64_t s;
} rng64;

/* splitmix64 (Steele, Lea & Flood 2014), 53 bits to [0, 1). */
static double uniform01(rng64 *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

typedef struct vec3d {
    double x, y, z;
} vec3d;

static double dot3(vec3d a, vec3d b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* HG phase per steradian at cosine u (g = 0: isotropic). */
static double hg(double g, double u)
{
    double d = 1.0 + g * g - 2.0 * g * u;
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

/* A direction at cosine u about unit axis a, azimuth uniform: the axis and two vectors
 * perpendicular to it made with cross products. */
static vec3d turn(vec3d a, double u, rng64 *r)
{
    vec3d helper = fabs(a.z) < 0.9 ? (vec3d){0.0, 0.0, 1.0} : (vec3d){1.0, 0.0, 0.0};
    vec3d p = {a.y * helper.z - a.z * helper.y, a.z * helper.x - a.x * helper.z,
               a.x * helper.y - a.y * helper.x};
    double n = sqrt(dot3(p, p));
    p.x /= n, p.y /= n, p.z /= n;
    vec3d q = {a.y * p.z - a.z * p.y, a.z * p.x - a.x * p.z, a.x * p.y - a.y * p.x};
    double phi = 2.0 * PI * uniform01(r), s = sqrt(fmax(0.0, 1.0 - u * u));
    return (vec3d){u * a.x + s * (cos(phi) * p.x + sin(phi) * q.x),
                   u * a.y + s * (cos(phi) * p.y + sin(phi) * q.y),
                   u * a.z + s * (cos(phi) * p.z + sin(phi) * q.z)};
}

/* A cosine of HG g by inverting its CDF (uniform for g = 0). */
static double hg_cosine(double g, rng64 *r)
{
    double xi = uniform01(r);
    if (fabs(g) < 1e-9)
        return 2.0 * xi - 1.0;
    double k = (1.0 - g * g) / (1.0 + g - 2.0 * g * xi);
    return (1.0 + g * g - k * k) / (2.0 * g);
}

typedef struct estimate {
    double mean, se;
} estimate;

/* The radiance seen along unit direction `view` (pointing from the camera into the slab) from
 * below the slab (view.z > 0) or above it (view.z < 0): optical depth 0 at the base, tau at the
 * top, the sun toward `sun` (unit, sun.z > 0) with irradiance 1, albedo w, HG g; nothing
 * comes from the sky or the black ground. Backward paths from the camera; at each collision
 * the sun's contribution p(view . sun) exp(-(tau - z) / sun.z); Russian roulette on weights
 * below 0.1. Stops at `paths` or when the standard error falls below `target` of the mean. */
static estimate slab_mc(double tau, double w, double g, vec3d view, vec3d sun, long paths,
                        double target, uint64_t seed)
{
    rng64 r = {seed};
    double sum = 0.0, sum2 = 0.0;
    long n = 0;
    for (; n < paths; n++) {
        double z = view.z > 0.0 ? 0.0 : tau, weight = 1.0, radiance = 0.0;
        vec3d d = view;
        for (;;) {
            double s = -log(1.0 - uniform01(&r));
            z += s * d.z;
            if (z <= 0.0 || z >= tau)
                break; /* out through the base (the black ground) or the top (no sky) */
            weight *= w;
            radiance += weight * hg(g, dot3(d, sun)) * exp(-(tau - z) / sun.z);
            if (weight < 0.1) {
                if (uniform01(&r) >= weight / 0.1)
                    break;
                weight = 0.1;
            }
            d = turn(d, hg_cosine(g, &r), &r);
        }
        sum += radiance;
        sum2 += radiance * radiance;
        if (n > 1000 && (n & 1023) == 0) {
            double count = (double)n;
            double m = sum / count, v = (sum2 / count - m * m) / (count - 1.0);
            if (m > 0.0 && sqrt(fmax(v, 0.0)) < target * m) {
                n++;
                break;
            }
        }
    }
    estimate e;
    double count = (double)n;
    e.mean = sum / count;
    e.se = sqrt(fmax(sum2 / count - e.mean * e.mean, 0.0) / (count - 1.0));
    return e;
}

/* ---- Chandrasekhar's H-function for isotropic scattering ------------------------------- */

enum { NODES = 96 };

typedef struct hfunc {
    double w, mu[NODES], wt[NODES], h[NODES];
} hfunc;

/* Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n from the Chebyshev guesses). */
static void gauss_legendre(double *x, double *wt)
{
    for (int i = 0; i < NODES; i++) {
        double t = cos(PI * (i + 0.75) / (NODES + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = t;
            for (int k = 2; k <= NODES; k++) {
                double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = NODES * (t * p1 - p0) / (t * t - 1.0);
            double step = p1 / dp;
            t -= step;
            if (fabs(step) < 1e-15)
                break;
        }
        x[i] = 0.5 * (1.0 - t);
        wt[i] = 1.0 / ((1.0 - t * t) * dp * dp); /* 2 / ((1 - t^2) P'^2), halved for [0, 1] */
    }
}

/* H at mu from the converged node values (the equation itself, so any mu). */
static double h_at(const hfunc *H, double mu)
{
    double integral = 0.0;
    for (int j = 0; j < NODES; j++)
        integral += H->wt[j] * H->mu[j] * H->h[j] / (mu + H->mu[j]);
    return 1.0 / (sqrt(1.0 - H->w) + 0.5 * H->w * integral);
}

/* The iteration H <- sqrt(H T(H)), T the right side above: at w = 1 plain H <- T(H) never
 * settles, as T(c H) = T(H) / c swings any scale error back and forth; the geometric mean
 * cancels it, and converges in about 45 steps for every w. */
static void h_solve(hfunc *H, double w)
{
    H->w = w;
    gauss_legendre(H->mu, H->wt);
    for (int i = 0; i < NODES; i++)
        H->h[i] = 1.0;
    double next[NODES];
    for (int it = 0; it < 2000; it++) {
        double change = 0.0;
        for (int i = 0; i < NODES; i++) {
            next[i] = sqrt(H->h[i] * h_at(H, H->mu[i]));
            change = fmax(change, fabs(next[i] - H->h[i]));
        }
        memcpy(H->h, next, sizeof next);
        if (change < 1e-13)
            break;
    }
}

/* I(mu) of a semi-infinite isotropic slab under irradiance 1 at cosine mu0. */
static double chandrasekhar_reflection(const hfunc *H, double mu, double mu0)
{
    return H->w * mu0 * h_at(H, mu) * h_at(H, mu0) / (4.0 * PI * (mu + mu0));
}

static void test_h_function(void)
{
    hfunc H;
    h_solve(&H, 1.0);
    /* Chandrasekhar (1950), Table XIII: H(1) = 2.9078 for conservative isotropic scattering;
     * 1e-4: the table's last digit. */
    printf("H(1), w = 1: %.5f (published 2.9078); H(0.5) %.5f\n", h_at(&H, 1.0),
           h_at(&H, 0.5));
    CHECK_NEAR(h_at(&H, 1.0), 2.9078, 1e-4);
    const double ws[3] = {0.5, 0.9, 0.99};
    for (int k = 0; k < 3; k++) {
        h_solve(&H, ws[k]);
        double alpha0 = 0.0;
        for (int j = 0; j < NODES; j++)
            alpha0 += H.wt[j] * H.h[j];
        double exact = 2.0 / ws[k] * (1.0 - sqrt(1.0 - ws[k]));
        printf("w = %.2f: H(0.5) %.5f, H(1) %.5f, int H %.7f (exact %.7f)\n", ws[k],
               h_at(&H, 0.5), h_at(&H, 1.0), alpha0, exact);
        /* An identity of the exact H: 1e-6 is the quadrature's accuracy on a smooth H. */
        CHECK_NEAR(alpha0, exact, 1e-6);
    }
}

/* ---- the GPU tracer on the same slabs ---------------------------------------------------- */

enum { SIDE = 8 };                  /* pixels a side: all look the same way (a 1 deg view) */
enum { SAMPLES = 1024 };            /* paths per pixel: 65,536 per case */
static const double SUN_AZ = 180.0; /* the sun in the south, 45 deg up */

typedef struct gpu_case {
    double mean, se;
    long cut;
    double seconds; /* the trace's wall time */
} gpu_case;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The tracer's mean radiance over a SIDE x SIDE view of 1 deg, heading and pitch in
 * degrees, camera at `height`. */
static gpu_case trace(overcast_sky *sky, double height, double heading, double pitch,
                      int samples, uint32_t seed)
{
    overcast_view v = support_view_at(47.0, 8.0, height, heading, pitch, SIDE, SIDE, 1.0);
    overcast_truth_image img;
    gpu_case c = {0.0, 0.0, -1, 0.0};
    double t0 = now_s();
    CHECK_EQ_INT(overcast_truth_render(sky, &v, samples, seed, &img), OVERCAST_OK);
    c.seconds = now_s() - t0;
    if (!img.rgbt) {
        printf("  trace failed: %s\n", overcast_last_error(sky));
        return c;
    }
    double sum = 0.0, var = 0.0;
    int n = SIDE * SIDE;
    for (int i = 0; i < n; i++) {
        const float *p = img.rgbt + 4 * i;
        sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        var += (double)img.std_error[i] * img.std_error[i];
    }
    c.mean = sum / n;
    c.se = sqrt(var) / n; /* the pixels are independent */
    c.cut = img.paths_cut;
    overcast_truth_release(sky, &img);
    return c;
}

static bool set_slab(overcast_sky *sky, double extinction, double albedo, double g)
{
    overcast_layer slab = {OVERCAST_CLOUD_STRATUS, 1.0, 1500.0, 1000.0, 0.0, 0.0,
                           extinction, albedo, OVERCAST_LAYER_GIVEN_ALBEDO};
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.phase = g == 0.0 ? OVERCAST_PHASE_ISOTROPIC : OVERCAST_PHASE_HG;
    l.g = g;
    for (int k = 0; k < 3; k++)
        l.sun_irradiance[k] = 1.0;
    l.given = OVERCAST_LIGHTING_GIVEN_G | OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE |
              OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY | OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO;
    return overcast_set_layers(sky, &slab, 1) == OVERCAST_OK &&
           overcast_set_lighting(sky, &l) == OVERCAST_OK &&
           overcast_set_sun(sky, SUN_AZ, 45.0) == OVERCAST_OK;
}

/* The direction at elevation `el` and azimuth `az` relative to the sun's, z up. */
static vec3d direction(double el, double az)
{
    double e = el * PI / 180.0, a = az * PI / 180.0;
    return (vec3d){cos(e) * cos(a), cos(e) * sin(a), sin(e)};
}

/* Prints a case and checks it: within 1 % of the answer, or within 3 standard errors.
 * The standard errors are the estimates from the paths' second moments, which run low where
 * the contributions are heavy-tailed (thick decks, HG 0.85: four seeds of the tau-50 zenith
 * case spread 0.0017 about their mean where each estimated 0.0013), so the check allows 3
 * of those true errors as 4 estimated ones; the print says where a case lies in estimated
 * errors, and `outside3` counts the cases beyond 3 of them. */
static int outside3;

static void compare(const char *what, gpu_case got, estimate want)
{
    double diff = got.mean - want.mean, se = sqrt(got.se * got.se + want.se * want.se);
    double sigmas = se > 0.0 ? fabs(diff) / se : 0.0;
    bool within1 = fabs(diff) <= 0.01 * want.mean;
    printf("  %-36s tracer %.5f +- %.5f  answer %.5f +- %.5f  ratio %.4f  %.1f se%s (%.1f s)\n",
           what, got.mean, got.se, want.mean, want.se, got.mean / want.mean, sigmas,
           within1 ? ", within 1 %" : "", got.seconds);
    CHECK(within1 || sigmas <= 4.0);
    CHECK_EQ_INT(got.cut, 0);
    outside3 += !within1 && sigmas > 3.0;
}

static void test_transmission(overcast_sky *sky)
{
    const double taus[4] = {2.0, 10.0, 25.0, 50.0}, gs[2] = {0.0, 0.85};
    const vec3d sun = direction(45.0, 0.0);
    const struct {
        const char *name;
        double el, az;
    } views[3] = {{"zenith", 90.0, 0.0}, {"30 up toward the sun", 30.0, 0.0},
                  {"30 up away from the sun", 30.0, 180.0}};
    printf("below the slab (albedo 1), tracer against the CPU Monte Carlo:\n");
    for (int t = 0; t < 4; t++)
        for (int k = 0; k < 2; k++) {
            CHECK(set_slab(sky, taus[t] / 1000.0, 1.0, gs[k]));
            for (int v = 0; v < 3; v++) {
                estimate want = slab_mc(taus[t], 1.0, gs[k], direction(views[v].el, views[v].az),
                                        sun, 2000000, 0.004, 1000u + 10u * t + k);
                gpu_case got = trace(sky, 2.0, SUN_AZ + views[v].az, views[v].el, SAMPLES,
                                     (uint32_t)(100 + 10 * t + 3 * k + v));
                char what[96];
                snprintf(what, sizeof what, "tau %2.0f g %.2f %s", taus[t], gs[k],
                         views[v].name);
                compare(what, got, want);
            }
        }
}

static void test_reflection(overcast_sky *sky)
{
    const double ws[3] = {0.5, 0.9, 0.99};
    const vec3d sun = direction(45.0, 0.0);
    const double mu0 = sun.z;
    printf("above a semi-infinite isotropic slab (tau 200), tracer and CPU Monte Carlo against "
           "Chandrasekhar:\n");
    for (int k = 0; k < 3; k++) {
        hfunc H;
        h_solve(&H, ws[k]);
        CHECK(set_slab(sky, 0.2, ws[k], 0.0));
        const struct {
            const char *name;
            double el, az;
        } views[2] = {{"nadir", -90.0, 0.0}, {"45 down away from the sun", -45.0, 180.0}};
        for (int v = 0; v < 2; v++) {
            vec3d d = direction(views[v].el, views[v].az);
            estimate exact = {chandrasekhar_reflection(&H, -d.z, mu0), 0.0};
            estimate mc = slab_mc(200.0, ws[k], 0.0, d, sun, 2000000, 0.004, 77u + k);
            gpu_case got = trace(sky, 6000.0, SUN_AZ + views[v].az, views[v].el, SAMPLES,
                                 (uint32_t)(200 + 2 * k + v));
            char what[96];
            snprintf(what, sizeof what, "w %.2f %s", ws[k], views[v].name);
            compare(what, got, exact);
            gpu_case cpu = {mc.mean, mc.se, 0, 0.0};
            snprintf(what, sizeof what, "  (CPU Monte Carlo, w %.2f %s)", ws[k], views[v].name);
            compare(what, cpu, exact);
        }
    }
}

int main(void)
{
    test_h_function();
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_truth_slab");
    overcast_desc d;
    memset(&d, 0, sizeof d);
    overcast_sky *sky = NULL;
    CHECK_EQ_INT(overcast_create(&d, &sky), OVERCAST_OK);
    if (sky) {
        test_reflection(sky);
        test_transmission(sky);
        printf("%d case(s) outside 1 %% and 3 estimated standard errors\n", outside3);
        overcast_destroy(sky);
    }
    hgl_destroy(ctx);
    return check_summary("test_truth_slab");
}
