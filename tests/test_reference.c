/*
 * test_reference.c - the ground truth is checked before anything is judged by it:
 *  - slabs with published answers (tests/shaders/slab_flux.comp.glsl, the path tracer's own
 *    sampling code): van de Hulst's slab (tau 2, albedo 0.9, HG g 0.75, normal incidence:
 *    R = 0.09739, T = 0.66096) within 1 %; albedo-1 slabs conserve energy (R + T = 1 within
 *    0.5 %) with HG and the Jendersie-d'Eon phase; single scattering matches its closed form;
 *  - ratio and delta tracking give exp(-tau) through a heterogeneous medium;
 *  - the tracer on a cumulus scene (truth/shaders/reference.comp.glsl): finite everywhere, the same
 *    image for the same seed, and noise that falls as 1 / sqrt(samples).
 */
#include "check.h"
#include "overcast_truth.h"
#include "test_env.h"
#include "test_gl.h"
#include "twins/optics.h"
#include "test_scene.h"

#include <stdlib.h>

#define M_PI_TEST 3.14159265358979323846
enum { INVOCATIONS = 4096 };

typedef struct slab_run {
    double r, t, r_error, t_error;
} slab_run;

static slab_run run_kernel(GLuint program, int mode, int photons, float tau, float albedo,
                           int kind, const float phase[4], float s0, float lambda)
{
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, INVOCATIONS * 4 * sizeof(float), NULL, GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_OUT, buffer);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_mode"), mode);
    glUniform1i(glGetUniformLocation(program, "u_photons"), photons);
    glUniform1ui(glGetUniformLocation(program, "u_seed"), 77u);
    glUniform1f(glGetUniformLocation(program, "u_tau"), tau);
    glUniform1f(glGetUniformLocation(program, "u_albedo"), albedo);
    glUniform1i(glGetUniformLocation(program, "u_kind"), kind);
    glUniform4fv(glGetUniformLocation(program, "u_phase"), 1, phase);
    glUniform2f(glGetUniformLocation(program, "u_medium"), s0, lambda);
    glDispatchCompute(INVOCATIONS / OVC_TEST_GROUP, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const float *sums = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0,
                                         INVOCATIONS * 4 * sizeof(float), GL_MAP_READ_BIT);
    double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
    for (int i = 0; sums && i < INVOCATIONS; i++) {
        double x = (double)sums[4 * i] / photons, y = (double)sums[4 * i + 1] / photons;
        sx += x;
        sy += y;
        sxx += x * x;
        syy += y * y;
    }
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glDeleteBuffers(1, &buffer);
    slab_run r;
    r.r = sx / INVOCATIONS;
    r.t = sy / INVOCATIONS;
    r.r_error = sqrt(fmax(sxx / INVOCATIONS - r.r * r.r, 0.0) / (INVOCATIONS - 1));
    r.t_error = sqrt(fmax(syy / INVOCATIONS - r.t * r.t, 0.0) / (INVOCATIONS - 1));
    return r;
}

static void test_slabs(GLuint program)
{
    const float hg75[4] = {0.75f, 0.0f, 0.0f, 0.0f};
    /* 4096 x 256 photons: R's standard error ~3e-4, T's ~5e-4, below 1 % of each. */
    slab_run v = run_kernel(program, 0, 256, 2.0f, 0.9f, 1, hg75, 0.0f, 1.0f);
    printf("van de Hulst slab (tau 2, albedo 0.9, HG 0.75): R %.5f +- %.5f (0.09739), "
           "T %.5f +- %.5f (0.66096)\n", v.r, v.r_error, v.t, v.t_error);
    CHECK_NEAR(v.r, 0.09739, 0.01 * 0.09739);
    CHECK_NEAR(v.t, 0.66096, 0.01 * 0.66096);

    ovc_jd_params p = ovc_jd_fit(20.0);
    const float jd[4] = {(float)p.g_hg, (float)p.g_d, (float)p.alpha, (float)p.w};
    const float iso[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const struct {
        const char *name;
        int kind;
        const float *phase;
        float tau;
    } conserve[3] = {{"HG 0.75, tau 2", 1, hg75, 2.0f},
                     {"JD d = 20, tau 5", 3, jd, 5.0f},
                     {"isotropic, tau 10", 0, iso, 10.0f}};
    for (int i = 0; i < 3; i++) {
        slab_run c = run_kernel(program, 0, 64, conserve[i].tau, 1.0f, conserve[i].kind,
                                conserve[i].phase, 0.0f, 1.0f);
        printf("albedo 1, %s: R %.5f + T %.5f = %.6f\n", conserve[i].name, c.r, c.t, c.r + c.t);
        CHECK_NEAR(c.r + c.t, 1.0, 0.005);
    }

    /* Single scattering: with albedo 0.001 the photons that leave have almost all scattered at
     * most once; R / albedo tends to the closed form
     *   R1 / a = integral_0^1 2 pi p(-mu) (1 - exp(-tau (1 + 1/mu))) / (1 + 1/mu) dmu
     * (normal incidence; mu the exit cosine), and double scattering adds O(a) relatively. */
    double closed = 0.0;
    const int q = 20000;
    for (int k = 0; k < q; k++) {
        double mu = (k + 0.5) / q;
        closed += 2.0 * M_PI_TEST * ovc_phase_hg(-mu, 0.3) *
                  (1.0 - exp(-2.0 * (1.0 + 1.0 / mu))) / (1.0 + 1.0 / mu) / q;
    }
    const float hg3[4] = {0.3f, 0.0f, 0.0f, 0.0f};
    slab_run s = run_kernel(program, 0, 1024, 2.0f, 0.001f, 1, hg3, 0.0f, 1.0f);
    double r1 = s.r / 0.001, r1_error = s.r_error / 0.001;
    printf("single scattering (tau 2, HG 0.3): R / albedo %.4f +- %.4f, closed form %.4f\n", r1,
           r1_error, closed);
    /* 4 standard errors (a statistical check; ~6 % of R1 here, plus O(a) = 0.1 %). */
    CHECK_NEAR(r1, closed, 4.0 * r1_error + 0.001 * closed);
}

static void test_transmittance(GLuint program)
{
    const float none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const double s0 = 0.02, lambda = 70.0;
    for (double length = 50.0; length <= 200.0; length *= 2.0) {
        double tau = s0 * (length + 0.8 * lambda / (2.0 * M_PI_TEST) *
                                        (1.0 - cos(2.0 * M_PI_TEST * length / lambda)));
        slab_run e = run_kernel(program, 1, 64, (float)length, 0.0f, 0, none, (float)s0,
                                (float)lambda);
        printf("transmittance over %.0f m (tau %.4f): exp(-tau) %.5f, ratio tracking %.5f +- "
               "%.5f, delta tracking %.5f +- %.5f\n", length, tau, exp(-tau), e.r, e.r_error,
               e.t, e.t_error);
        CHECK_NEAR(e.r, exp(-tau), 4.0 * e.r_error + 1e-5);
        CHECK_NEAR(e.t, exp(-tau), 4.0 * e.t_error + 1e-5);
        CHECK(e.r_error < e.t_error); /* ratio tracking is the lower-variance estimator */
    }
}

static double rms_difference(const overcast_truth_image *a, const overcast_truth_image *b)
{
    double sum = 0.0;
    int n = a->width * a->height;
    for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            sum += pow(a->rgbt[4 * i + c] - b->rgbt[4 * i + c], 2.0);
    return sqrt(sum / (3.0 * n));
}

static void test_tracer(void)
{
    overcast_sky *sky = test_cumulus_sky(7);
    if (!sky)
        return;
    /* HG 0.6 for the noise measurement: next-event estimation with the d = 20 um lobe
     * (p(1) = 2500 / sr) gives rare paths toward the sun a weight thousands of times the mean,
     * and 576 pixels' RMS then measures those fireflies, not the convergence rate. */
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.phase = OVERCAST_PHASE_HG;
    l.g = 0.6;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    overcast_view v = support_view_at(47.45, -122.31, 900.0, 115.0, 12.0, 32, 18, 60.0);
    /* Two independent images at each sample count: their RMS difference is sqrt(2) times the
     * noise of one, and must halve as the samples quadruple. */
    const int counts[3] = {4, 16, 64};
    double noise[3];
    int bad = 0;
    for (int i = 0; i < 3; i++) {
        overcast_truth_image a, b;
        CHECK_EQ_INT(overcast_truth_render(sky, &v, counts[i], 1u, &a), OVERCAST_OK);
        CHECK_EQ_INT(overcast_truth_render(sky, &v, counts[i], 2u, &b), OVERCAST_OK);
        noise[i] = a.rgbt ? rms_difference(&a, &b) / sqrt(2.0) : 0.0;
        CHECK(a.paths_cut == 0 && b.paths_cut == 0); /* every walk ended by itself */
        for (int k = 0; a.rgbt && k < a.width * a.height * 4; k++)
            bad += !isfinite(a.rgbt[k]) || a.rgbt[k] < 0.0f || !isfinite(b.rgbt[k]);
        if (i == 0) {
            overcast_truth_image c;
            CHECK_EQ_INT(overcast_truth_render(sky, &v, counts[i], 1u, &c), OVERCAST_OK);
            CHECK(c.rgbt && a.rgbt && memcmp(a.rgbt, c.rgbt, 32 * 18 * 4 * sizeof(float)) == 0);
            overcast_truth_release(sky, &c);
        }
        overcast_truth_release(sky, &a);
        overcast_truth_release(sky, &b);
    }
    printf("tracer noise (RMS per channel) at 4, 16, 64 paths per pixel: %.5f, %.5f, %.5f "
           "(ratios %.2f, %.2f; 1/sqrt(N) gives 2); %d invalid values\n", noise[0], noise[1],
           noise[2], noise[0] / noise[1], noise[1] / noise[2], bad);
    CHECK_EQ_INT(bad, 0);
    /* 2 within 20 %: the RMS over 576 pixels of heavy-tailed path contributions. */
    CHECK_NEAR(noise[0] / noise[1], 2.0, 0.4);
    CHECK_NEAR(noise[1] / noise[2], 2.0, 0.4);
    /* The default Jendersie-d'Eon phase (its 0.3 deg HG lobe delta-scaled in the tracer): the
     * noise must fall too (before delta-scaling it did not: 30 % at 16 and at 256 paths). */
    CHECK_EQ_INT(overcast_set_lighting(sky, NULL), OVERCAST_OK);
    double jd_noise[2];
    for (int i = 0; i < 2; i++) {
        overcast_truth_image a, b;
        CHECK_EQ_INT(overcast_truth_render(sky, &v, i == 0 ? 8 : 32, 1u, &a), OVERCAST_OK);
        CHECK_EQ_INT(overcast_truth_render(sky, &v, i == 0 ? 8 : 32, 2u, &b), OVERCAST_OK);
        jd_noise[i] = a.rgbt && b.rgbt ? rms_difference(&a, &b) / sqrt(2.0) : 0.0;
        overcast_truth_release(sky, &a);
        overcast_truth_release(sky, &b);
    }
    printf("tracer noise with the d = 20 um phase at 8 and 32 paths: %.5f, %.5f (ratio %.2f)\n",
           jd_noise[0], jd_noise[1], jd_noise[0] / jd_noise[1]);
    /* Heavier tails than HG, so a looser bound than 2 +- 0.4: clearly falling. */
    CHECK(jd_noise[0] / jd_noise[1] > 1.4);
    overcast_truth_image bad_call;
    CHECK_EQ_INT(overcast_truth_render(sky, &v, 0, 1u, &bad_call), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "samples = 0");
    overcast_destroy(sky);
}

int main(void)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_reference");
    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, false, &msg);
    GLuint program = 0;
    CHECK_EQ_INT(ovc_program_build(&env, "tests/slab_flux.comp.glsl", NULL, &program), OVERCAST_OK);
    if (program) {
        test_slabs(program);
        test_transmittance(program);
        glDeleteProgram(program);
    } else {
        printf("%s\n", msg.text);
    }
    test_tracer();
    hgl_destroy(ctx);
    return check_summary("test_reference");
}
