/*
 * test_density.c - the cloud field (shaders/model/density.glsl) read back through a test compute
 * shader: exactly 0 outside every layer's shell and wherever coverage is 0, finite and in
 * [0, 1] everywhere, altitudes as the double-precision geometry gives them, and the coverage
 * maps uniformised as documented.
 */
#include "check.h"
#include "test_env.h"
#include "test_sky.h"
#include "test_gl.h"
#include "test_hooks.h"

#include <stdio.h>
#include <stdlib.h>

enum { N = 16384 };

static const overcast_layer test_layers[4] = {
    {OVERCAST_CLOUD_STRATUS, 1.0, 300.0, 400.0, 5.0, 200.0, 0.0, 0.0, 0},
    {OVERCAST_CLOUD_CUMULUS, 0.5, 1200.0, 1800.0, 10.0, 270.0, 0.0, 0.0, 0},
    {OVERCAST_CLOUD_ALTOSTRATUS, 0.0, 4000.0, 1000.0, 20.0, 250.0, 0.0, 0.0, 0},
    {OVERCAST_CLOUD_CIRRUS, 0.3, 9000.0, 500.0, 40.0, 260.0, 0.0, 0.0, 0},
};

static overcast_view test_view(void)
{
    overcast_view v;
    memset(&v, 0, sizeof v);
    v.latitude_deg = 47.45;
    v.longitude_deg = -122.31;
    v.height_m = 2000.0;
    v.projection[0] = 1.0f;
    v.projection[5] = 1.0f;
    v.projection[10] = -1.0f;
    v.projection[11] = -1.0f;
    v.projection[14] = -2.0f;
    v.viewport[2] = 64;
    v.viewport[3] = 64;
    v.time_s = 600.0;
    return v;
}

/* Altitude above the anchor sphere of a camera-relative anchor-ENU offset, in double. */
static double altitude_of(const ovc_anchor *a, const ovc_frame *f, const float o[3])
{
    double q[3] = {(double)f->camera_anchor_m[0] + o[0], (double)f->camera_anchor_m[1] + o[1],
                   (double)f->camera_anchor_m[2] + o[2] + a->sphere_radius_m};
    return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - a->sphere_radius_m;
}

static void check_maps(overcast_sky *sky)
{
    /* The coverage channel is the field uniformised: its histogram is flat. */
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    float *px = malloc((size_t)OVC_MAP_SIZE * OVC_MAP_SIZE * 4 * sizeof(float));
    for (int layer = 0; layer < 2; layer++) {
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, sky->model.maps, 0, layer);
        CHECK_EQ_INT(glCheckFramebufferStatus(GL_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
        glReadPixels(0, 0, OVC_MAP_SIZE, OVC_MAP_SIZE, GL_RGBA, GL_FLOAT, px);
        double mean = 0.0, above = 0.0, type_mean = 0.0, raw2 = 0.0;
        size_t n = (size_t)OVC_MAP_SIZE * OVC_MAP_SIZE;
        for (size_t i = 0; i < n; i++) {
            double u = px[4 * i];
            mean += u;
            above += u > 0.7;
            type_mean += px[4 * i + 1];
            double raw = (px[4 * i + 2] - 0.5) * 4.0 * OVC_COVERAGE_FIELD_SIGMA / 0.5;
            raw2 += raw * raw;
        }
        mean /= (double)n;
        above /= (double)n;
        type_mean /= (double)n;
        printf("map %d: coverage field mean %.3f (uniform: 0.5), P(u > 0.7) = %.3f (0.3), "
               "type field mean %.3f; raw field sigma %.4f (OVC_COVERAGE_FIELD_SIGMA %.4f)\n",
               layer, mean, above, type_mean, sqrt(raw2 / (double)n), OVC_COVERAGE_FIELD_SIGMA);
        /* 256 km of 4 km features: about 4000 independent cells, so sampling alone moves the
         * mean by ~0.3/sqrt(4000) = 0.005; 0.04 allows for sigma_F's seed-to-seed spread. */
        CHECK_NEAR(mean, 0.5, 0.04);
        CHECK_NEAR(above, 0.3, 0.04);
        CHECK(type_mean > 0.2 && type_mean < 0.8);
        /* The constant is the seeds' mean; one map of ~4000 cells scatters by a few %. */
        CHECK_NEAR(sqrt(raw2 / (double)n), OVC_COVERAGE_FIELD_SIGMA, 0.1 * OVC_COVERAGE_FIELD_SIGMA);
    }
    free(px);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
}

/* Densities at camera-relative offsets through the probe kernel. */
static void probe_density(overcast_sky *sky, GLuint program, const ovc_frame *f, const float (*pts)[4],
                          float (*res)[4], int n)
{
    ovc_frame_block block;
    ovc_frame_block_fill(f, &block);
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    glBufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)(n * sizeof *pts), pts, GL_STATIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_IN, buffers[1]);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[2]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)(n * sizeof *res), NULL, GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_OUT, buffers[2]);
    test_bind_model(sky, buffers[0]);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_count"), n);
    glDispatchCompute((GLuint)(n + OVC_TEST_GROUP - 1) / OVC_TEST_GROUP, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const float *got = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, (GLsizeiptr)(n * sizeof *res),
                                        GL_MAP_READ_BIT);
    CHECK(got != NULL);
    if (got)
        memcpy(res, got, (size_t)n * sizeof *res);
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glUseProgram(0);
    glDeleteBuffers(3, buffers);
}

/* Clouds stay where the world has them: fixed ECEF points keep their density while the
 * camera moves within one anchor (to float precision), and across a re-centre, whose new
 * maps resample the same field on another grid, up to that resampling. */
/* m points at random in the cumulus layer (1250..2950 m) within +-extent_m of the anchor, as
 * ECEF positions. */
static void layer_points(overcast_sky *sky, unsigned seed, double extent_m, int m, double (*x)[3])
{
    for (int i = 0; i < m; i++) {
        double enu[3];
        for (int k = 0; k < 3; k++) {
            seed = seed * 1664525u + 1013904223u;
            double r = (double)(seed >> 8) / 16777216.0;
            enu[k] = k < 2 ? (r * 2.0 - 1.0) * extent_m : 1250.0 + 1700.0 * r;
        }
        ovc_geo_enu_to_ecef(&sky->anchor.enu, enu, x[i]);
    }
}

/* The camera-relative anchor-ENU offsets of ECEF points x + shift (ECEF, m). */
static void relative_points(const overcast_sky *sky, const ovc_frame *f, const double (*x)[3],
                            const double shift[3], int m, float (*pts)[4])
{
    for (int i = 0; i < m; i++) {
        double rel[3];
        for (int k = 0; k < 3; k++)
            rel[k] = x[i][k] + shift[k] - f->camera_ecef[k];
        for (int k = 0; k < 3; k++)
            pts[i][k] = (float)(sky->anchor.enu.enu_to_ecef[k] * rel[0] +
                                sky->anchor.enu.enu_to_ecef[3 + k] * rel[1] +
                                sky->anchor.enu.enu_to_ecef[6 + k] * rel[2]);
    }
}

static void test_world_anchored(overcast_sky *sky, GLuint program)
{
    enum { M = 4096 };
    float (*pts)[4] = calloc(M, sizeof *pts);
    float (*res)[3][4] = calloc(M, sizeof *res);
    double (*x)[3] = calloc(M, sizeof *x);
    overcast_view v = test_view();
    v.height_m = 1000.0;
    ovc_frame f;
    CHECK_EQ_INT(test_sky_frame(sky, &v, &f), OVERCAST_OK);
    layer_points(sky, 11u, 20000.0, M, x);
    const double moves_km[3] = {0.0, 5.0, 15.0};
    unsigned anchors[3];
    for (int m = 0; m < 3; m++) {
        overcast_view w = v;
        w.latitude_deg += moves_km[m] / 111.2;
        CHECK_EQ_INT(test_sky_frame(sky, &w, &f), OVERCAST_OK);
        anchors[m] = sky->anchor.recentres;
        const double none[3] = {0.0, 0.0, 0.0};
        relative_points(sky, &f, (const double (*)[3])x, none, M, pts);
        float (*out)[4] = calloc(M, sizeof *out);
        probe_density(sky, program, &f, (const float (*)[4])pts, out, M);
        for (int i = 0; i < M; i++)
            memcpy(res[i][m], out[i], sizeof out[i]);
        free(out);
    }
    double same_anchor = 0.0, mean_recentre = 0.0;
    int cloudy = 0, flips = 0;
    for (int i = 0; i < M; i++) {
        same_anchor = fmax(same_anchor, fabs(res[i][1][0] - res[i][0][0]));
        mean_recentre += fabs(res[i][2][0] - res[i][0][0]) / M;
        cloudy += res[i][0][0] > 0.0f;
        flips += (res[i][2][0] > 0.05f) != (res[i][0][0] > 0.05f) &&
                 fabs(res[i][2][0] - res[i][0][0]) > 0.05f;
    }
    printf("world-anchored: %d of %d points cloudy; camera moved 5 km (same anchor): worst "
           "density change %.2g; re-centred after 15 km: mean change %.4f, %d points changed "
           "cloudy/clear by more than 0.05\n", cloudy, M, same_anchor, mean_recentre, flips);
    CHECK_EQ_INT(anchors[1], anchors[0]);
    CHECK_EQ_INT(anchors[2], anchors[0] + 1);
    CHECK(cloudy > M / 10);
    /* Same anchor: texture coordinates differ only by float rounding of the offsets
     * (ulp of 2e4 m is 2 mm), far below a 64 m noise texel. */
    CHECK_NEAR(same_anchor, 0.0, 0.01);
    /* Re-centre: the maps are the same field sampled on a grid shifted by up to a 500 m
     * texel. Bilinear resampling errs by (h / L)^2 / 8 of the field's range for features of
     * size L = 4 km, h = 500 m: 0.2 %, which the coverage edge (0.12 wide) turns into ~2 % of
     * density at a cloud's rim and nothing inside; averaged, 0.005 bounds it. */
    CHECK_NEAR(mean_recentre, 0.0, 0.005);
    CHECK(flips < M / 200);
    free(pts);
    free(res);
    free(x);
}

/* The wind carries whole clouds: coverage and noise alike. The cumulus layer's 10 m/s wind
 * from 270 moves a point's density 3 km east in 300 s, both with the maps made at time 0
 * (their lookup shifted by the drift) and with maps remade at 300 s (the drift inside them).
 * (Over tens of km a straight ECEF drift leaves the curved layer, d^2 / 2R: 125 m at 40 km,
 * so the noise rises through the layer as clouds travel far; over 3 km it is 0.7 m.) */
static void test_wind_carries(overcast_sky *sky, GLuint program)
{
    enum { M = 2048 };
    float (*pts)[4] = calloc(M, sizeof *pts);
    float (*before)[4] = calloc(M, sizeof *before), (*after)[4] = calloc(M, sizeof *after);
    double (*x)[3] = calloc(M, sizeof *x);
    overcast_view v = test_view();
    v.height_m = 1000.0;
    ovc_frame f;
    CHECK_EQ_INT(test_sky_frame(sky, &v, &f), OVERCAST_OK);
    layer_points(sky, 23u, 15000.0, M, x);
    double east[3];
    for (int k = 0; k < 3; k++)
        east[k] = sky->model.wind_to_ecef[3 * k]; /* the wind's frame: its east column */
    const double times[3] = {0.0, 300.0, 300.0};
    double carried[2] = {0.0, 0.0}, left = 0.0;
    for (int t = 0; t < 3; t++) {
        for (int pass = 0; pass < (t == 1 ? 2 : 1); pass++) {
            overcast_view w = v;
            w.time_s = times[t];
            if (t == 2) /* the same layers again: the maps are remade, now at 300 s */
                CHECK_EQ_INT(overcast_set_layers(sky, test_layers, 4), OVERCAST_OK);
            CHECK_EQ_INT(test_sky_frame(sky, &w, &f), OVERCAST_OK);
            double metres = pass == 0 ? 10.0 * times[t] : 0.0;
            const double shift[3] = {metres * east[0], metres * east[1], metres * east[2]};
            relative_points(sky, &f, (const double (*)[3])x, shift, M, pts);
            probe_density(sky, program, &f, (const float (*)[4])pts, t == 0 ? before : after, M);
            if (t == 0)
                continue;
            double diff = 0.0;
            for (int i = 0; i < M; i++)
                diff += fabs(after[i][0] - before[i][0]) / M;
            if (pass == 0)
                carried[t - 1] = diff;
            else
                left = diff;
        }
    }
    printf("wind: mean density change of points carried downwind 3 km in 300 s: maps from 0 s "
           "%.4f, maps remade at 300 s %.4f; of points left in place %.4f\n", carried[0],
           carried[1], left);
    /* Carried points keep their density up to the maps' resampling (a remade map samples the
     * field on a grid shifted by part of a 500 m texel: 0.005, as for a re-centre) and the
     * tangent-plane drift's curvature error (3 km at 15 km from the anchor: under 1 m). */
    CHECK_NEAR(carried[0], 0.0, 0.005);
    CHECK_NEAR(carried[1], 0.0, 0.005);
    CHECK(left > 10.0 * fmax(carried[0], 1e-4));
    free(pts);
    free(before);
    free(after);
    free(x);
}

/* Empty-space skipping (density.glsl layer_empty_run): from points in the cumulus layer
 * (layer 1, coverage 0.5) and at coverage 0.15, along horizontal directions, a run the cells
 * allow holds no cloud at 32 points spread over it (the cloud test's base shape, which bounds
 * the full density), and runs do occur. */
static void test_empty_runs(overcast_sky *sky, ovc_shader_env *env, const ovc_frame *f,
                            double coverage)
{
    overcast_layer layers[4];
    memcpy(layers, test_layers, sizeof layers);
    layers[1].coverage = coverage;
    CHECK_EQ_INT(overcast_set_layers(sky, layers, 4), OVERCAST_OK);
    overcast_view v = test_view();
    ovc_frame g;
    CHECK_EQ_INT(test_sky_frame(sky, &v, &g), OVERCAST_OK);
    GLuint program = 0;
    CHECK_EQ_INT(ovc_program_build(env, "tests/empty_probe.comp.glsl", NULL, &program),
                 OVERCAST_OK);
    if (!program)
        return;
    float (*pts)[4] = calloc(N, sizeof *pts), (*res)[4] = calloc(N, sizeof *res);
    unsigned seed = 11u;
    for (int i = 0; i < N; i++)
        for (int k = 0; k < 4; k++) {
            seed = seed * 1664525u + 1013904223u;
            double r = (double)(seed >> 8) / 16777216.0;
            pts[i][k] = (float)(k < 2 ? (r * 2.0 - 1.0) * 60000.0
                                : k == 2 ? 1250.0 + 1700.0 * r - f->height_m : 6.2831853 * r);
        }
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_layer"), 1);
    probe_density(sky, program, &g, (const float (*)[4])pts, res, N);
    int runs = 0, cloudy_runs = 0;
    double length = 0.0;
    for (int i = 0; i < N; i++) {
        if (!(res[i][0] > 0.0f))
            continue;
        runs++;
        length += res[i][0];
        cloudy_runs += res[i][1] != 0.0f;
    }
    printf("empty-space skipping at coverage %.2f: %d of %d points may skip, mean run %.0f m, "
           "runs with cloud in them %d\n", coverage, runs, N, runs ? length / runs : 0.0,
           cloudy_runs);
    CHECK(runs > N / 50);
    CHECK_EQ_INT(cloudy_runs, 0);
    glDeleteProgram(program);
    free(pts);
    free(res);
    CHECK_EQ_INT(overcast_set_layers(sky, test_layers, 4), OVERCAST_OK);
}

static void run_on(hgl_api api, int major, int minor)
{
    hgl_context *ctx = test_gl_context(api, major, minor);
    if (!ctx)
        return;
    counting_allocator counter = {0, 0, 0};
    overcast_desc d = {0};
    d.allocator = counting_hooks(&counter);
    d.seed = 7;
    overcast_sky *sky = NULL;
    CHECK_EQ_INT(overcast_create(&d, &sky), OVERCAST_OK);
    if (!sky) {
        hgl_destroy(ctx);
        return;
    }
    CHECK_EQ_INT(overcast_set_layers(sky, test_layers, 4), OVERCAST_OK);
    overcast_view v = test_view();
    ovc_frame f;
    CHECK_EQ_INT(test_sky_frame(sky, &v, &f), OVERCAST_OK);
    check_maps(sky);

    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, api == HGL_GLES, &msg);
    GLuint program = 0;
    CHECK_EQ_INT(ovc_program_build(&env, "tests/density_probe.comp.glsl", NULL, &program),
                 OVERCAST_OK);
    if (!program) {
        printf("%s\n", msg.text);
        overcast_destroy(sky);
        hgl_destroy(ctx);
        return;
    }
    /* Points within 60 km horizontally, -200 m .. 11 km in altitude, half of them in the
     * cumulus layer so that clouds are hit. */
    float (*pts)[4] = calloc(N, sizeof *pts);
    float (*res)[4] = calloc(N, sizeof *res);
    unsigned seed = 5u;
    for (int i = 0; i < N; i++) {
        for (int k = 0; k < 3; k++) {
            seed = seed * 1664525u + 1013904223u;
            double r = (double)(seed >> 8) / 16777216.0;
            pts[i][k] = (float)(k < 2 ? (r * 2.0 - 1.0) * 60000.0
                                      : (i % 2 ? 1200.0 + 1800.0 * r : -200.0 + 11200.0 * r) -
                                            f.height_m);
        }
    }
    probe_density(sky, program, &f, (const float (*)[4])pts, res, N);

    int outside = 0, outside_nonzero = 0, zero_cov = 0, zero_cov_nonzero = 0, bad = 0;
    int in_cumulus = 0, cumulus_cloudy = 0, in_stratus = 0, stratus_cloudy = 0;
    double worst_alt = 0.0;
    for (int i = 0; i < N; i++) {
        double alt = altitude_of(&sky->anchor, &f, pts[i]);
        worst_alt = fmax(worst_alt, fabs(res[i][2] - alt));
        if (!isfinite(res[i][0]) || res[i][0] < 0.0f || res[i][0] > 1.0f || !isfinite(res[i][3]))
            bad++;
        /* 1 m from a shell boundary: beyond the float altitude's error (checked below). */
        bool inside = false;
        for (int l = 0; l < 4; l++)
            if (alt > test_layers[l].base_m - 1.0 &&
                alt < test_layers[l].base_m + test_layers[l].thickness_m + 1.0)
                inside = true;
        if (!inside) {
            outside++;
            outside_nonzero += res[i][0] != 0.0f;
        }
        if (alt > 4001.0 && alt < 4999.0) {
            zero_cov++;
            zero_cov_nonzero += res[i][0] != 0.0f;
        }
        if (alt > 1201.0 && alt < 2999.0) {
            in_cumulus++;
            cumulus_cloudy += res[i][0] > 0.0f;
            CHECK_EQ_INT((int)res[i][1], 1);
        }
        if (alt > 301.0 && alt < 699.0) {
            in_stratus++;
            stratus_cloudy += res[i][0] > 0.0f;
        }
    }
    printf("%d points outside every shell: %d non-zero; %d in the coverage-0 layer: %d "
           "non-zero; cumulus (c = 0.5) cloudy at %d of %d points, stratus (c = 1) at %d of %d; "
           "%d invalid; worst altitude error %.3g m\n",
           outside, outside_nonzero, zero_cov, zero_cov_nonzero, cumulus_cloudy, in_cumulus,
           stratus_cloudy, in_stratus, bad, worst_alt);
    CHECK(outside > 1000);
    CHECK_EQ_INT(outside_nonzero, 0);
    CHECK(zero_cov > 100);
    CHECK_EQ_INT(zero_cov_nonzero, 0);
    CHECK_EQ_INT(bad, 0);
    CHECK(cumulus_cloudy > in_cumulus / 20 && cumulus_cloudy < in_cumulus * 3 / 4);
    CHECK(stratus_cloudy > in_stratus / 2);
    /* Float altitude: q is ~6e4 m (ulp 4e-3), the quotient adds a few ulps of 1e4: 0.05 m. */
    CHECK_NEAR(worst_alt, 0.0, 0.05);

    free(pts);
    free(res);
    test_world_anchored(sky, program);
    test_wind_carries(sky, program);
    glDeleteProgram(program);
    test_empty_runs(sky, &env, &f, 0.5);
    test_empty_runs(sky, &env, &f, 0.15);
    overcast_destroy(sky);
    CHECK_EQ_INT(counter.live_blocks, 0);
    hgl_destroy(ctx);
}

int main(void)
{
    run_on(HGL_GL_CORE, 4, 3);
    run_on(HGL_GLES, 3, 1);
    return check_summary("test_density");
}
