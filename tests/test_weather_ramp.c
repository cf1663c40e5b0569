/*
 * test_weather_ramp.c - the sky fraction follows the grid: a host grid whose cumulus coverage
 * rises linearly from 0 to 1 over 1280 km of the equator, and in each of 8 squares of 154 km
 * along it the fraction of vertical columns with optical depth above 0.1 (measured on the GPU
 * through the weather map, the density the renderer marches) against the square's mean
 * coverage. Also the weather map's texture against its CPU staging (read back), and the
 * grid cells invisible: the fraction changes smoothly across a 1 deg grid line.
 */
#include "check.h"
#include "model/weather_map.h"
#include "render/render.h"
#include "test_env.h"
#include "test_gl.h"
#include "view.h"
#include "test_sky.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { SIDE = 192 };
#define SPACING_M 800.0f /* 192 x 800 m: a 154 km square, as tests/test_sky_fraction.c */

typedef struct probe {
    overcast_sky *sky;
    GLuint program, buffers[2];
    float *tau;
    double time_s;
} probe;

/* Coverage of the test grid: linear in longitude, 0 at 14.5 E, 1 at 26 E. */
static double ramp(double lon)
{
    return fmin(fmax((lon - 14.5) / 11.5, 0.0), 1.0);
}

/* The fraction of columns thicker than 0.1 in the 154 km square centred at (0, lon). */
static double fraction_at(probe *p, double lon)
{
    /* A 16 x 16 view of 90 deg: only its position matters here. */
    overcast_view v = support_view_at(0.0, lon, 0.0, 0.0, 0.0, 16, 16, 90.0);
    v.time_s = (p->time_s += 1.0); /* a new view time: the weather map follows the camera */
    CHECK_EQ_INT(test_probe_view(p->sky, &v, p->buffers[0], p->buffers[1]), OVERCAST_OK);
    CHECK_EQ_INT(p->sky->model.block.weather_mapped, 1);
    test_column_depths(p->program, p->buffers[1], 0, SIDE, SPACING_M, p->tau);
    int cloudy = 0;
    for (int i = 0; i < SIDE * SIDE; i++)
        cloudy += p->tau[i] > 0.1f;
    return (double)cloudy / (SIDE * SIDE);
}

/* The GPU texture holds what the staging holds (half floats: 11 bits, so 1e-3 relative). */
static void check_texture(const overcast_sky *sky)
{
    const ovc_model *m = &sky->model;
    int g = m->wmap.shown;
    CHECK(g >= 0 && m->weather_map != 0);
    if (g < 0 || !m->weather_map)
        return;
    size_t layer = (size_t)OVC_WMAP_SIZE * OVC_WMAP_SIZE * 4;
    float *all = malloc(layer * 2 * OVC_WMAP_LAYERS * sizeof(float));
    glBindTexture(GL_TEXTURE_2D_ARRAY, m->weather_map);
    glGetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, all);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    double worst = 0.0;
    for (int l = 0; l < OVC_WMAP_LAYERS; l++)
        for (int tj = 0; tj < OVC_WMAP_SIZE; tj += 3)
            for (int ti = 0; ti < OVC_WMAP_SIZE; ti += 3)
                for (int c = 0; c < 4; c++) {
                    float cpu = ovc_wmap_texel(&m->wmap, g, l, ti, tj, c);
                    float gpu = all[(size_t)(g * OVC_WMAP_LAYERS + l) * layer +
                                    ((size_t)tj * OVC_WMAP_SIZE + (size_t)ti) * 4 + (size_t)c];
                    worst = fmax(worst, fabs(gpu - cpu) / fmax(fabs(cpu), 1.0));
                }
    printf("weather map texture vs staging: worst relative difference %.2e (half floats)\n",
           worst);
    CHECK(worst <= 1e-3);
    free(all);
}

int main(void)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_weather_ramp");
    probe p;
    memset(&p, 0, sizeof p);
    overcast_desc d = {0};
    d.seed = 3; /* not a seed the calibration was measured with */
    CHECK_EQ_INT(overcast_create(&d, &p.sky), OVERCAST_OK);
    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, false, &msg);
    env.defines = OVC_WEATHER_MAPPED_DEFINE; /* the probe reads the weather map's slots */
    CHECK_EQ_INT(ovc_program_build(&env, "tests/column_probe.comp.glsl", NULL, &p.program),
                 OVERCAST_OK);
    if (!p.sky || !p.program) {
        printf("%s\n", msg.text);
        return check_summary("test_weather_ramp");
    }
    glGenBuffers(2, p.buffers);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, p.buffers[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, SIDE * SIDE * sizeof(float), NULL, GL_DYNAMIC_READ);
    p.tau = malloc(SIDE * SIDE * sizeof(float));

    /* The grid: 1 deg cells, 3 S..3 N, 14..26 E; cumulus 1200..3000 m. */
    enum { NI = 13, NJ = 7 };
    static float cov[NI * NJ], base[NI * NJ], top[NI * NJ];
    for (int j = 0; j < NJ; j++)
        for (int i = 0; i < NI; i++) {
            cov[j * NI + i] = (float)ramp(14.0 + i);
            base[j * NI + i] = 1200.0f;
            top[j * NI + i] = 3000.0f;
        }
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = NI;
    g.nj = NJ;
    g.lat_first_deg = -3.0;
    g.lat_last_deg = 3.0;
    g.lon_first_deg = 14.0;
    g.lon_last_deg = 26.0;
    g.layer_count = 1;
    g.layers[0].coverage = cov;
    g.layers[0].base = base;
    g.layers[0].top = top;
    g.layers[0].type = OVERCAST_CLOUD_CUMULUS;
    CHECK_EQ_INT(overcast_set_weather_grid(p.sky, &g), OVERCAST_OK);

    /* 8 squares of 154 km (1.386 deg at the equator) side by side. */
    const double side_deg = SIDE * SPACING_M / 111320.0;
    double worst = 0.0;
    printf("square centre   mean coverage   cloudy columns (tau > 0.1)\n");
    for (int k = 0; k < 8; k++) {
        double lon = 15.2 + side_deg * k;
        /* The coverage is linear across the square: its mean is the centre's. */
        double c = ramp(lon), got = fraction_at(&p, lon);
        printf("%8.3f E       %6.3f          %6.3f\n", lon, c, got);
        worst = fmax(worst, fabs(got - c));
        if (k == 3)
            check_texture(p.sky);
    }
    printf("coverage ramp: worst |cloudy fraction - coverage| %.3f over 8 squares of 154 km\n",
           worst);
    /* 0.08 is the bound: the calibration's own error (0.05 on uniform layers, this
     * seed included) plus the sampling noise of 154 km squares holding a few of the 32 km
     * clusters. */
    CHECK(worst <= 0.08);

    /* No grid squares: columns in thin strips just west and east of the 20 E grid line. */
    double west = fraction_at(&p, 20.0 - 0.7), east = fraction_at(&p, 20.0 + 0.7);
    printf("across the 20 E grid line: %.3f west, %.3f east (coverage %.3f, %.3f)\n", west, east,
           ramp(19.3), ramp(20.7));
    CHECK(east > west); /* the ramp continues through the line */

    /* Slots without cloud are left out of the layers block: a grid whose only cloud is in its
     * second slot (an overcast middle deck, 3000..4500 m) draws that slot's weather through
     * block layer 0. */
    static float none[NI * NJ], full[NI * NJ], mb[NI * NJ], mt[NI * NJ];
    for (int i = 0; i < NI * NJ; i++) {
        none[i] = 0.0f;
        full[i] = 1.0f;
        mb[i] = 3000.0f;
        mt[i] = 4500.0f;
    }
    overcast_weather_grid g2 = g;
    g2.layer_count = 2;
    g2.layers[0].coverage = none;
    g2.layers[1].coverage = full;
    g2.layers[1].base = mb;
    g2.layers[1].top = mt;
    g2.layers[1].type = OVERCAST_CLOUD_ALTOSTRATUS;
    CHECK_EQ_INT(overcast_set_weather_grid(p.sky, &g2), OVERCAST_OK);
    double deck = fraction_at(&p, 20.0);
    const ovc_layers_block *b = &p.sky->model.block;
    printf("a grid with cloud in slot 1 only: block layers %d (slot %d, %.0f..%.0f m), cloudy "
           "columns %.3f\n", b->count, b->layer[0].map_layer, b->layer[0].base_m,
           b->layer[0].top_m, deck);
    CHECK_EQ_INT(b->count, 1);
    CHECK_EQ_INT(b->layer[0].map_layer, 1);
    CHECK(deck > 0.97); /* overcast: every column thick */

    free(p.tau);
    glDeleteBuffers(2, p.buffers);
    glDeleteProgram(p.program);
    overcast_destroy(p.sky);
    hgl_destroy(ctx);
    return check_summary("test_weather_ramp");
}
