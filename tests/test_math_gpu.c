/*
 * test_math_gpu.c - the GLSL math (shaders/render/phase.glsl, integration.glsl, run through
 * tests/shaders/math_eval.comp.glsl) against its double-precision C twins (tests/twins/optics.c), on
 * OpenGL 4.3 core and OpenGL ES 3.1. Inputs are rounded to float first and the same floats go
 * to both sides, so the difference measures only the GPU's float arithmetic.
 *
 * Tolerance 2e-5 relative: GLSL guarantees exp to (3 + 2|x|) ulp and sqrt/division to a few
 * ulp in highp; each function chains about ten such operations on values near 1, giving
 * below 1e-5 relative (float ulp 6e-8), and step_scattering's closed form loses at most 4e-6
 * to cancellation above its series threshold (see integration.glsl). The octave sum adds
 * exp(-a^i tau) for tau up to 30, (3 + 60) ulp = 4e-6, and float powers a^i, c^i that drift
 * by i ulp each: still below 1e-5 for N <= 8 (measured worst 2.5e-6).
 */
#include "check.h"
#include "test_env.h"
#include "test_gl.h"
#include "twins/optics.h"

#include <stdio.h>
#include <stdlib.h>

#define REL_TOL 2e-5

enum { N = 512 };

typedef struct case_set {
    int function;
    int kind;          /* code 6: phase kind */
    float octaves[4];  /* code 6: a, b, c, N */
    float args[N][4];
    double expected[N];
} case_set;

static void run_cases(GLuint program, const case_set *c, const float jd[4], float *results)
{
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof c->args, c->args, GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, N * sizeof(float), NULL, GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_IN, buffers[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_OUT, buffers[1]);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_function"), c->function);
    glUniform1i(glGetUniformLocation(program, "u_count"), N);
    glUniform4fv(glGetUniformLocation(program, "u_jd"), 1, jd);
    glUniform1i(glGetUniformLocation(program, "u_kind"), c->kind);
    glUniform4fv(glGetUniformLocation(program, "u_octaves"), 1, c->octaves);
    glDispatchCompute(N / OVC_TEST_GROUP, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
    const float *mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, N * sizeof(float),
                                           GL_MAP_READ_BIT);
    CHECK(mapped != NULL);
    if (mapped)
        memcpy(results, mapped, N * sizeof(float));
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glUseProgram(0);
    glDeleteBuffers(2, buffers);
}

static double frand(unsigned *state)
{
    *state = *state * 1664525u + 1013904223u;
    return (double)(*state >> 8) / 16777216.0;
}

static void compare(const char *what, const case_set *c, const float *got)
{
    double worst = 0.0;
    int worst_i = 0;
    for (int i = 0; i < N; i++) {
        double rel = fabs(got[i] - c->expected[i]) / fmax(fabs(c->expected[i]), 1e-30);
        if (rel > worst) {
            worst = rel;
            worst_i = i;
        }
    }
    printf("%-16s worst relative error %.3g at args (%g, %g, %g): GPU %.9g, C %.9g\n", what,
           worst, c->args[worst_i][0], c->args[worst_i][1], c->args[worst_i][2], got[worst_i],
           c->expected[worst_i]);
    CHECK_NEAR(worst, 0.0, REL_TOL);
}

static void run_on(hgl_api api, int major, int minor)
{
    hgl_context *ctx = test_gl_context(api, major, minor);
    if (!ctx)
        return;
    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, api == HGL_GLES, &msg);
    GLuint program = 0;
    CHECK_EQ_INT(ovc_program_build(&env, "tests/math_eval.comp.glsl", NULL, &program), OVERCAST_OK);
    if (!program) {
        printf("%s\n", msg.text);
        hgl_destroy(ctx);
        return;
    }
    case_set *c = calloc(1, sizeof *c);
    float *got = calloc(N, sizeof *got);
    unsigned seed = 12345u;
    ovc_jd_params p = ovc_jd_fit(20.0);
    float jd[4] = {(float)p.g_hg, (float)p.g_d, (float)p.alpha, (float)p.w};
    ovc_jd_params pf = {jd[0], jd[1], jd[2], jd[3]};

    /* HG over g in [-0.995, 0.995] and all u, u = +-1 included. */
    c->function = 0;
    for (int i = 0; i < N; i++) {
        float u = i < 8 ? (i % 2 ? 1.0f : -1.0f) : (float)(2.0 * frand(&seed) - 1.0);
        float g = (float)(1.99 * frand(&seed) - 0.995);
        c->args[i][0] = u;
        c->args[i][1] = g;
        c->expected[i] = ovc_phase_hg(u, g);
    }
    run_cases(program, c, jd, got);
    compare("phase_hg", c, got);

    c->function = 1;
    for (int i = 0; i < N; i++) {
        c->args[i][0] = (float)(2.0 * frand(&seed) - 1.0);
        c->args[i][1] = (float)(0.9 * frand(&seed));
        c->args[i][2] = (float)(40.0 * frand(&seed));
        c->expected[i] = ovc_phase_draine(c->args[i][0], c->args[i][1], c->args[i][2]);
    }
    run_cases(program, c, jd, got);
    compare("phase_draine", c, got);

    c->function = 2;
    for (int i = 0; i < N; i++) {
        c->args[i][0] = i == 0 ? 1.0f : (float)(1.0 - 2.0 * pow(frand(&seed), 3.0));
        c->expected[i] = ovc_phase_jd(c->args[i][0], pf);
    }
    run_cases(program, c, jd, got);
    compare("phase_jd(d=20)", c, got);

    c->function = 3;
    for (int i = 0; i < N; i++) {
        c->args[i][0] = (float)(0.1 + 10.0 * frand(&seed));
        c->args[i][1] = (float)pow(10.0, -6.0 + 5.0 * frand(&seed));
        c->args[i][2] = (float)(1.0 + 500.0 * frand(&seed));
        c->expected[i] = ovc_step_scattering(c->args[i][0], c->args[i][1], c->args[i][2]);
    }
    run_cases(program, c, jd, got);
    compare("step_scattering", c, got);

    /* The octave sum, every phase kind, three octave sets: the seed's a = 0.82 > b = 0.69
     * preset, Wrenninge's a <= b guidance, and one octave; tau up to 30 (exp(-30) = 1e-13 is
     * still a normal float, so relative error stays meaningful). */
    static const float sets[3][4] = {{0.82f, 0.69f, 0.75f, 8.0f},
                                     {0.5f, 0.6f, 0.7f, 4.0f},
                                     {1.0f, 1.0f, 1.0f, 1.0f}};
    const float two_lobe[4] = {0.8f, -0.3f, 0.25f, 0.0f};
    const float hg[4] = {0.6f, 0.0f, 0.0f, 0.0f};
    c->function = 6;
    for (int kind = 0; kind < 4; kind++) {
        const float *pk = kind == 3 ? jd : kind == 2 ? two_lobe : hg;
        const double pd[4] = {pk[0], pk[1], pk[2], pk[3]};
        for (int s = 0; s < 3; s++) {
            c->kind = kind;
            memcpy(c->octaves, sets[s], sizeof c->octaves);
            for (int i = 0; i < N; i++) {
                c->args[i][0] = i == 0 ? 1.0f : (float)(1.0 - 2.0 * pow(frand(&seed), 2.0));
                c->args[i][1] = (float)(30.0 * frand(&seed) * frand(&seed));
                c->expected[i] = ovc_octave_sum(c->args[i][0], c->args[i][1], kind, pd,
                                                (int)sets[s][3], sets[s][0], sets[s][1],
                                                sets[s][2]);
            }
            float pass[4];
            memcpy(pass, pk, sizeof pass);
            run_cases(program, c, pass, got);
            char what[40];
            snprintf(what, sizeof what, "octaves k%d N%d", kind, (int)sets[s][3]);
            compare(what, c, got);
        }
    }

    /* The two-stream field (render/two_stream.glsl), both of its branches: albedo 0.5-1,
     * asymmetry 0-0.6, mu0 0.2-1, depth anywhere in slabs of 0.2-100, black and grey ground
     * under a deck or 45 % covered,
     * each of the four outputs. Compared absolutely, against the field's scale (the sky's
     * top radiance 1, the sun's up to 3 mu0 / 4 pi ~ 0.24): the terms added (cosh, sinh,
     * exp up to 40, Cramer's rule) reach about 10 and cancel near the bottom of thick slabs,
     * where the field is small; float keeps 10 x 6e-8 x a few dozen operations, 2e-5. */
    const float depths[4] = {0.2f, 3.0f, 25.0f, 100.0f};
    double worst_ts = 0.0;
    c->function = 7;
    for (int d = 0; d < 4; d++)
        for (int comp = 0; comp < 4; comp++) {
            float ground = comp % 2 ? 0.25f : 0.0f;
            c->octaves[0] = depths[d];
            c->octaves[1] = ground;
            c->octaves[2] = (float)comp;
            c->octaves[3] = d % 2 ? 0.45f : 1.0f; /* the ground covered: all, or 45 % */
            for (int i = 0; i < N; i++) {
                float w = i < 64 ? 1.0f : (float)(0.5 + 0.5 * frand(&seed));
                c->args[i][0] = w;
                c->args[i][1] = (float)(0.6 * frand(&seed));
                c->args[i][2] = (float)(0.2 + 0.8 * frand(&seed));
                c->args[i][3] = (float)(depths[d] * frand(&seed));
                double out[4];
                ovc_two_stream(c->args[i][0], c->args[i][1], c->args[i][2], c->args[i][3],
                               depths[d], ground, c->octaves[3], out);
                c->expected[i] = out[comp];
            }
            run_cases(program, c, jd, got);
            for (int i = 0; i < N; i++)
                worst_ts = fmax(worst_ts, fabs(got[i] - c->expected[i]));
        }
    printf("two_stream       worst absolute error %.3g\n", worst_ts);
    CHECK_NEAR(worst_ts, 0.0, 2e-5);

    free(c);
    free(got);
    glDeleteProgram(program);
    hgl_destroy(ctx);
}

int main(void)
{
    run_on(HGL_GL_CORE, 4, 3);
    run_on(HGL_GLES, 3, 1);
    return check_summary("test_math_gpu");
}
