/*
 * test_sky_fraction.c - coverage means sky fraction: for every cloud type and coverage
 * c = 0, 1/8, ..., 1, the fraction of vertical columns through the layer with optical depth
 * above 0.1 is c within 0.05 over a large area, and at c = 1 every column is thicker than 3.
 * And the height profiles: the density field's mean by height fraction has its type's
 * table shape.
 */
#include "check.h"
#include "model/clouds.h"
#include "test_env.h"
#include "test_sky.h"
#include "test_gl.h"
#include "view.h"

#include <stdio.h>
#include <stdlib.h>

enum { SIDE = 192 };
/* 192 columns per side 800 m apart: a 154 km square, about 1500 independent 4 km cloud cells
 * and 25 of the 32 km clusters. */
#define SPACING_M 800.0f

static const overcast_cloud_type types[] = {
    OVERCAST_CLOUD_STRATUS, OVERCAST_CLOUD_STRATOCUMULUS, OVERCAST_CLOUD_CUMULUS,
    OVERCAST_CLOUD_CUMULONIMBUS, OVERCAST_CLOUD_ALTOSTRATUS, OVERCAST_CLOUD_ALTOCUMULUS,
    OVERCAST_CLOUD_NIMBOSTRATUS, OVERCAST_CLOUD_CIRRUS};
/* Typical bases and thicknesses (m) for each type. */
static const double geometry[][2] = {{400, 400}, {800, 700}, {1200, 1800}, {800, 9000},
                                     {3500, 1500}, {3500, 600}, {600, 3000}, {8500, 600}};

typedef struct probe {
    overcast_sky *sky;
    GLuint program, profile_program, buffers[2];
    float *tau;
} probe;

/* Sets one layer and binds the model for a camera on the ground at (10 N, 20 E). */
static void prepare(probe *p, overcast_layer l)
{
    /* A 16 x 16 view of 90 deg: only its position matters here. */
    overcast_view v = support_view_at(10.0, 20.0, 0.0, 0.0, 0.0, 16, 16, 90.0);
    CHECK_EQ_INT(overcast_set_layers(p->sky, &l, 1), OVERCAST_OK);
    CHECK_EQ_INT(test_probe_view(p->sky, &v, p->buffers[0], p->buffers[1]), OVERCAST_OK);
}

/* The fraction of columns with optical depth above 0.1 for one layer; min_tau gets the
 * thinnest column. */
static double sky_fraction(probe *p, overcast_layer l, double *min_tau)
{
    prepare(p, l);
    test_column_depths(p->program, p->buffers[1], 0, SIDE, SPACING_M, p->tau);
    int cloudy = 0;
    double low = 1e30;
    for (int i = 0; i < SIDE * SIDE; i++) {
        cloudy += p->tau[i] > 0.1f;
        low = fmin(low, p->tau[i]);
    }
    *min_tau = low;
    return (double)cloudy / (SIDE * SIDE);
}

static bool probe_open(probe *p, uint32_t seed)
{
    overcast_desc d = {0};
    d.seed = seed;
    memset(p, 0, sizeof *p);
    CHECK_EQ_INT(overcast_create(&d, &p->sky), OVERCAST_OK);
    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, false, &msg);
    CHECK_EQ_INT(ovc_program_build(&env, "tests/column_probe.comp.glsl", NULL, &p->program),
                 OVERCAST_OK);
    CHECK_EQ_INT(ovc_program_build(&env, "tests/profile_probe.comp.glsl", NULL,
                                   &p->profile_program), OVERCAST_OK);
    if (!p->sky || !p->program || !p->profile_program) {
        printf("%s\n", msg.text);
        return false;
    }
    glGenBuffers(2, p->buffers);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, p->buffers[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, SIDE * SIDE * sizeof(float), NULL, GL_DYNAMIC_READ);
    p->tau = malloc(SIDE * SIDE * sizeof(float));
    return true;
}

static void probe_close(probe *p)
{
    free(p->tau);
    glDeleteBuffers(2, p->buffers);
    glDeleteProgram(p->program);
    glDeleteProgram(p->profile_program);
    overcast_destroy(p->sky);
}

/* Mean density by height fraction over the cloudy columns of a 64 x 64 grid, against the
 * table's profile averaged over the type's row range (the type map spreads rows evenly). */
static void check_profile(probe *p, size_t t)
{
    enum { COLS = 64, BINS = 32 };
    overcast_layer l = {types[t], 0.6, geometry[t][0], geometry[t][1], 0.0, 0.0, 0.0, 0.0, 0};
    prepare(p, l);
    glBufferData(GL_SHADER_STORAGE_BUFFER, COLS * COLS * BINS * sizeof(float), NULL, GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_OUT, p->buffers[1]);
    glUseProgram(p->profile_program);
    glUniform1i(glGetUniformLocation(p->profile_program, "u_size"), COLS);
    glUniform1f(glGetUniformLocation(p->profile_program, "u_spacing"), 1500.0f);
    glDispatchCompute(COLS / OVC_GROUP_SIDE, COLS / OVC_GROUP_SIDE, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const float *d = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, COLS * COLS * BINS * sizeof(float),
                                      GL_MAP_READ_BIT);
    double mean[BINS] = {0}, expect[BINS] = {0};
    int cloudy = 0;
    for (int c = 0; d && c < COLS * COLS; c++) {
        double top = 0.0;
        for (int k = 0; k < BINS; k++)
            top = fmax(top, d[c * BINS + k]);
        if (top <= 0.0)
            continue;
        cloudy++;
        for (int k = 0; k < BINS; k++)
            mean[k] += d[c * BINS + k];
    }
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glBufferData(GL_SHADER_STORAGE_BUFFER, SIDE * SIDE * sizeof(float), NULL, GL_DYNAMIC_READ);
    float lo, hi;
    ovc_cloud_type_rows(types[t], &lo, &hi);
    static float table[OVC_PROFILE_ROWS * OVC_PROFILE_SAMPLES];
    ovc_profile_table(table);
    for (int k = 0; k < BINS; k++) {
        float f = ((float)k + 0.5f) / BINS;
        for (int j = 0; j < 8; j++)
            expect[k] += ovc_profile_lookup(table, lo + (hi - lo) * ((float)j + 0.5f) / 8.0f, f) / 8.0;
        mean[k] /= cloudy > 0 ? cloudy : 1;
    }
    /* Shape: the correlation of the two curves, and the height of each one's centroid. */
    double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0, ca = 0, cb = 0, wa = 0, wb = 0;
    for (int k = 0; k < BINS; k++) {
        double f = (k + 0.5) / BINS;
        ma += mean[k] / BINS;
        mb += expect[k] / BINS;
        ca += f * mean[k];
        cb += f * expect[k];
        wa += mean[k];
        wb += expect[k];
    }
    ca /= wa > 0 ? wa : 1;
    cb /= wb > 0 ? wb : 1;
    for (int k = 0; k < BINS; k++) {
        sab += (mean[k] - ma) * (expect[k] - mb);
        saa += (mean[k] - ma) * (mean[k] - ma);
        sbb += (expect[k] - mb) * (expect[k] - mb);
    }
    double r = sab / sqrt(saa * sbb + 1e-30);
    printf("%-14s profile: correlation %.3f, centroid at f = %.3f (table %.3f), %d cloudy "
           "columns\n", overcast_cloud_type_name(types[t]), r, ca, cb, cloudy);
    /* The noise multiplies the profile by shape values that do not depend on height, except
     * through the domes (lower tops at cloud edges) and the erosion (wispier low down): the
     * shapes correlate above 0.8 and their centroids lie within a tenth of the layer. */
    CHECK(cloudy > COLS * COLS / 4);
    CHECK(r > 0.8);
    CHECK_NEAR(ca, cb, 0.1);
}

/* test_sky_fraction --calibrate: measures the sky fraction against the uncalibrated footprint
 * fraction g (the identity table: threshold 1 - g) on a fine grid (seeds 1 and 2) and prints
 * the table for model/model.c. */
static void calibrate(void)
{
    enum { G = 40 };
    double measured[2][G + 1];
    memset(measured, 0, sizeof measured);
    for (uint32_t seed = 1; seed <= 2; seed++) {
        probe p;
        if (!probe_open(&p, seed))
            return;
        p.sky->model.calibration = &ovc_coverage_identity;
        for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
            int cls = types[t] == OVERCAST_CLOUD_CIRRUS;
            double weight = cls ? 0.5 : 0.5 / 7.0;
            for (int k = 0; k <= G; k++) {
                overcast_layer l = {types[t], (double)k / G, geometry[t][0], geometry[t][1], 0, 0, 0.0, 0.0, 0};
                double low;
                measured[cls][k] += weight * sky_fraction(&p, l, &low);
            }
        }
        probe_close(&p);
    }
    printf("const ovc_calibration ovc_coverage_calibration = {\n");
    for (int cls = 0; cls < 2; cls++) {
        printf("    {");
        for (int k = 0; k <= OVC_CALIBRATION_STEPS; k++) {
            double c = (double)k / OVC_CALIBRATION_STEPS, g = 1.0;
            /* Invert the measured, increasing curve by linear interpolation. */
            for (int j = 0; j < G; j++)
                if (measured[cls][j + 1] >= c && measured[cls][j + 1] > measured[cls][j]) {
                    double t = (c - measured[cls][j]) / (measured[cls][j + 1] - measured[cls][j]);
                    g = ((double)j + fmax(0.0, t)) / G;
                    break;
                }
            if (k == 0)
                g = 0.0;
            printf("%.4ff%s", g, k < OVC_CALIBRATION_STEPS ? ", " : "");
        }
        printf("},\n");
    }
    printf("};\n");
}

int main(int argc, char **argv)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_sky_fraction");
    if (argc > 1 && strcmp(argv[1], "--calibrate") == 0) {
        calibrate();
        hgl_destroy(ctx);
        return check_summary("test_sky_fraction");
    }
    /* Seed 3: not one of the calibration's seeds. */
    probe p;
    if (!probe_open(&p, 3)) {
        hgl_destroy(ctx);
        return check_summary("test_sky_fraction");
    }
    printf("type           c:  0/8   1/8   2/8   3/8   4/8   5/8   6/8   7/8   8/8  min tau (c=1)\n");
    double worst = 0.0;
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
        char row[256];
        int n = snprintf(row, sizeof row, "%-14s    ", overcast_cloud_type_name(types[t]));
        double min_full = 0.0;
        for (int k = 0; k <= 8; k++) {
            overcast_layer l = {types[t], k / 8.0, geometry[t][0], geometry[t][1], 0.0, 0.0, 0.0, 0.0, 0};
            double low;
            double fraction = sky_fraction(&p, l, &low);
            n += snprintf(row + n, sizeof row - (size_t)n, " %.3f", fraction);
            worst = fmax(worst, fabs(fraction - k / 8.0));
            /* 0.05: the bound; the area holds ~1500 cells, whose count scatters by
             * sqrt(c (1 - c) / 1500) <= 0.013, and its clusters shift it by about as much. */
            CHECK_NEAR(fraction, k / 8.0, 0.05);
            if (k == 8)
                min_full = low;
        }
        printf("%s  %6.2f\n", row, min_full);
        /* Overcast water clouds are opaque; cirrus is optically thin by nature (its optical
         * depth is 0.03..3), so only its sky fraction is held to the bound. */
        if (types[t] != OVERCAST_CLOUD_CIRRUS)
            CHECK(min_full > 3.0);
    }
    printf("worst |fraction - c| = %.3f\n", worst);
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++)
        check_profile(&p, t);
    probe_close(&p);
    hgl_destroy(ctx);
    return check_summary("test_sky_fraction");
}
