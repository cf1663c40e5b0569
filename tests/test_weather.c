/*
 * test_weather.c - the composed weather through the public calls: a host grid sampled
 * anywhere equals the grid's bilinear value (computed here from the test's own arrays, by code
 * that shares nothing with the library) whatever the longitude convention and latitude order,
 * across the antimeridian and near the poles; regional grids fade outside their edge; regional
 * layer sets replace and blend; EXR weather tiles; a transition built over frames and blended
 * over view time; every bad input refused by name with the weather left as it was. Also the weather map's texels against the exact composition, from two map
 * frames far apart (the anchor), and the reduced tile scheme at the poles and the antimeridian.
 */
#include "check.h"
#include "model/weather_map.h"
#include "sky/sky.h"
#include "test_gl.h"
#include "view.h"
#include "test_hooks.h"
#include "test_paths.h"
#include "weather/grid.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* A 5 deg global grid, 72 x 37, rows south to north (lat -90..90), columns 0..355 E. */
#define NI 72
#define NJ 37
static float truth_cov[NJ][NI];     /* fraction */
static float truth_base[NJ][NI];    /* m */

static double field(double lat, double lon)
{
    double c = 0.5 + 0.45 * sin(3.0 * lon * OVC_PI / 180.0) * cos(2.0 * lat * OVC_PI / 180.0) +
               0.05 * cos(lon * OVC_PI / 90.0);
    return fmin(fmax(c, 0.0), 1.0);
}

static void make_truth(void)
{
    for (int j = 0; j < NJ; j++)
        for (int i = 0; i < NI; i++) {
            double lat = -90.0 + 5.0 * j, lon = 5.0 * i;
            /* The pole rows: one value per pole, as real global grids hold. */
            truth_cov[j][i] = (float)(fabs(lat) == 90.0 ? field(lat, 0.0) : field(lat, lon));
            truth_base[j][i] = (float)(1000.0 + 5.0 * j + 3.0 * i);
        }
}

/* The bilinear value of the test's grid at (lat, lon): plain textbook code. */
static double truth_bilinear(float a[NJ][NI], double lat, double lon)
{
    double x = fmod(fmod(lon, 360.0) + 360.0, 360.0) / 5.0, y = (lat + 90.0) / 5.0;
    int i0 = (int)floor(x), j0 = (int)floor(y);
    if (j0 > NJ - 2)
        j0 = NJ - 2;
    double fx = x - i0, fy = y - j0;
    int i1 = (i0 + 1) % NI;
    i0 %= NI;
    return (1 - fx) * (1 - fy) * a[j0][i0] + fx * (1 - fy) * a[j0][i1] +
           (1 - fx) * fy * a[j0 + 1][i0] + fx * fy * a[j0 + 1][i1];
}

/* The test grid as a host hands it over: `north_first` flips the rows, `west180` puts the
 * columns in -180..175. Arrays are filled into `cov`/`base`/`top` (NI * NJ each). */
static overcast_weather_grid host_grid(bool north_first, bool west180, bool percent, float *cov,
                                       float *base, float *top)
{
    for (int r = 0; r < NJ; r++)
        for (int c = 0; c < NI; c++) {
            int j = north_first ? NJ - 1 - r : r;
            int i = west180 ? (c + NI / 2) % NI : c; /* column c at -180 + 5c */
            cov[r * NI + c] = truth_cov[j][i] * (percent ? 100.0f : 1.0f);
            base[r * NI + c] = truth_base[j][i];
            top[r * NI + c] = truth_base[j][i] + 800.0f;
        }
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = NI;
    g.nj = NJ;
    g.lat_first_deg = north_first ? 90.0 : -90.0;
    g.lat_last_deg = north_first ? -90.0 : 90.0;
    g.lon_first_deg = west180 ? -180.0 : 0.0;
    g.lon_last_deg = west180 ? 175.0 : 355.0;
    g.coverage_unit = percent ? OVERCAST_COVERAGE_PERCENT : OVERCAST_COVERAGE_FRACTION;
    g.layer_count = 1;
    g.layers[0].coverage = cov;
    g.layers[0].base = base;
    g.layers[0].top = top;
    g.layers[0].role = OVERCAST_GRID_LOW;
    return g;
}

static double lcg_unit(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*s >> 11) / 9007199254740992.0;
}

static double sample_cov(overcast_sky *sky, double lat, double lon)
{
    overcast_weather_sample w;
    CHECK_EQ_INT(overcast_sample_weather(sky, lat, lon, &w), OVERCAST_OK);
    return w.layer[0].coverage;
}

/* ---- sampling a host grid -------------------------------------------------------------------- */

static void test_grid_bilinear(overcast_sky *sky)
{
    static float cov[NI * NJ], base[NI * NJ], top[NI * NJ];
    /* 600 points: random, plus the antimeridian, the poles' neighbourhoods and reduced-tile
     * boundaries (rows every 180/256 deg). */
    enum { POINTS = 600 };
    double lat[POINTS], lon[POINTS];
    uint64_t seed = 7;
    for (int k = 0; k < POINTS; k++) {
        lat[k] = -90.0 + 180.0 * lcg_unit(&seed);
        lon[k] = -180.0 + 360.0 * lcg_unit(&seed);
    }
    double special[][2] = {{10.0, 179.999999}, {10.0, -179.999999}, {10.0, 180.0},
                           {10.0, -180.0}, {89.9, 0.0}, {89.9, 123.4}, {-89.9, -77.0},
                           {90.0, 45.0}, {-90.0, 0.0}, {0.0, 0.0}, {45.0, 360.0},
                           {45.0, 719.0}, {-45.0, -540.0}, {47.8125, 12.0},
                           {-89.296875, 100.0}, {3.515625, -0.703125}};
    for (size_t k = 0; k < sizeof special / sizeof special[0]; k++) {
        lat[k] = special[k][0];
        lon[k] = special[k][1];
    }
    double worst[4] = {0, 0, 0, 0}, worst_base = 0.0;
    for (int form = 0; form < 4; form++) {
        overcast_weather_grid g = host_grid(form & 1, form & 2, form == 3, cov, base, top);
        CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
        for (int k = 0; k < POINTS; k++) {
            overcast_weather_sample w;
            overcast_sample_weather(sky, lat[k], lon[k], &w);
            double want = truth_bilinear(truth_cov, lat[k], lon[k]);
            worst[form] = fmax(worst[form], fabs(w.layer[0].coverage - want));
            /* Heights are weighted by coverage, so compare them where all four corners give the
             * same weight structure: at grid points. */
        }
        for (int j = 1; j < NJ - 1; j += 5)
            for (int i = 0; i < NI; i += 7) {
                overcast_weather_sample w;
                overcast_sample_weather(sky, -90.0 + 5.0 * j, 5.0 * i, &w);
                worst_base = fmax(worst_base, fabs(w.layer[0].base_m - truth_base[j][i]));
            }
    }
    printf("host grid, 600 points x 4 forms (N-S/S-N rows, 0..360/-180..180 columns, %%): "
           "worst |coverage - bilinear| %.2e %.2e %.2e %.2e; base at grid points %.2e m\n",
           worst[0], worst[1], worst[2], worst[3], worst_base);
    /* 0.01 is the bound; the value is float arithmetic (1e-6). */
    for (int f = 0; f < 4; f++)
        CHECK(worst[f] <= 0.01);
    CHECK(worst_base <= 0.01); /* float storage of 1000..1400 m */

    /* Continuous across the antimeridian and toward the pole. */
    double east = sample_cov(sky, 10.0, 179.99999), west = sample_cov(sky, 10.0, -179.99999);
    CHECK_NEAR(east, west, 1e-4);
    double p1 = sample_cov(sky, 89.9, 30.0), p2 = sample_cov(sky, 89.99, 30.0);
    CHECK_NEAR(p1, truth_bilinear(truth_cov, 89.9, 30.0), 1e-5);
    CHECK(fabs(p1 - p2) < 0.01);
}

/* A regional grid across the antimeridian (170 E .. 170 W, 10..30 N, 1 deg) over a global
 * layer of coverage 0.2: the grid inside, the layer beyond its 100 km edge band. */
static void test_regional_grid(overcast_sky *sky)
{
    enum { RI = 21, RJ = 21 };
    static float cov[RI * RJ];
    for (int j = 0; j < RJ; j++)
        for (int i = 0; i < RI; i++)
            cov[j * RI + i] = 0.9f - 0.02f * (float)i; /* 0.9 at 170 E .. 0.5 at 170 W */
    overcast_layer l = {OVERCAST_CLOUD_CUMULUS, 0.2, 1500.0, 1000.0, 0, 0, 0, 0, 0};
    CHECK_EQ_INT(overcast_set_layers(sky, &l, 1), OVERCAST_OK);
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = RI;
    g.nj = RJ;
    g.lat_first_deg = 30.0;
    g.lat_last_deg = 10.0;
    g.lon_first_deg = 170.0;
    g.lon_last_deg = -170.0;
    g.edge_m = 100000.0;
    g.layer_count = 1;
    g.layers[0].coverage = cov;
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    /* Inside: the bilinear value (linear in longitude here). */
    CHECK_NEAR(sample_cov(sky, 20.0, 175.0), 0.9 - 0.02 * 5, 1e-5);
    CHECK_NEAR(sample_cov(sky, 20.0, -175.0), 0.9 - 0.02 * 15, 1e-5);
    CHECK_NEAR(sample_cov(sky, 20.0, 180.0), 0.9 - 0.02 * 10, 1e-5);
    CHECK_NEAR(sample_cov(sky, 15.5, -179.5), 0.9 - 0.02 * 10.5, 1e-5);
    /* Outside: the global layer; in the band, between. */
    CHECK_NEAR(sample_cov(sky, 40.0, 175.0), 0.2, 1e-6);
    CHECK_NEAR(sample_cov(sky, 20.0, 160.0), 0.2, 1e-6);
    double band = sample_cov(sky, 30.45, 175.0); /* 50 km north of the edge */
    printf("regional grid: 0.8 inside, 0.2 beyond, %.3f 50 km outside the north edge\n", band);
    CHECK(band > 0.25 && band < 0.75);
    overcast_weather_sample w;
    overcast_sample_weather(sky, 20.0, 175.0, &w);
    CHECK_EQ_INT(w.layer[0].type, OVERCAST_CLOUD_STRATOCUMULUS); /* low, 0.8: the rule's Sc */
    CHECK_NEAR(w.layer[0].base_m, 800.0, 1e-3);                  /* the low role's default */
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
    CHECK_NEAR(sample_cov(sky, 20.0, 175.0), 0.2, 1e-6);
}

static void test_regions(overcast_sky *sky)
{
    overcast_layer global = {OVERCAST_CLOUD_CUMULUS, 0.3, 1500.0, 1000.0, 0, 0, 0, 0, 0};
    overcast_layer local = {OVERCAST_CLOUD_STRATUS, 0.9, 300.0, 400.0, 0, 0, 0, 0, 0};
    CHECK_EQ_INT(overcast_set_layers(sky, &global, 1), OVERCAST_OK);
    overcast_region r = {47.45, -122.31, 50000.0, 100000.0}; /* Seattle */
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 3, &r, &local, 1), OVERCAST_OK);
    overcast_weather_sample w;
    overcast_sample_weather(sky, 47.45, -122.31, &w);
    CHECK_EQ_INT(w.layer[0].type, OVERCAST_CLOUD_STRATUS);
    CHECK_NEAR(w.layer[0].coverage, 0.9, 1e-6);
    CHECK_NEAR(w.layer[0].base_m, 300.0, 1e-3);
    /* 1 deg of latitude is 111 km: inside the band (50..150 km), then beyond. */
    overcast_sample_weather(sky, 48.45, -122.31, &w);
    printf("region: 0.9 at the centre, %.3f 111 km away (band 50..150 km), ", w.layer[0].coverage);
    CHECK(w.layer[0].coverage > 0.3 && w.layer[0].coverage < 0.9);
    CHECK(w.layer[0].base_m > 300.0 && w.layer[0].base_m < 1500.0);
    overcast_sample_weather(sky, 49.0, -122.31, &w);
    printf("%.3f at 172 km\n", w.layer[0].coverage);
    CHECK_NEAR(w.layer[0].coverage, 0.3, 1e-6);
    CHECK_EQ_INT(w.layer[0].type, OVERCAST_CLOUD_CUMULUS);
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 3, NULL, NULL, 0), OVERCAST_OK);
    overcast_sample_weather(sky, 47.45, -122.31, &w);
    CHECK_NEAR(w.layer[0].coverage, 0.3, 1e-6);
}

/* Every bad input: refused, named, and the weather as it was. */
static void test_bad_input(overcast_sky *sky)
{
    static float cov[NI * NJ], base[NI * NJ], top[NI * NJ];
    overcast_weather_grid good = host_grid(false, false, false, cov, base, top);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &good), OVERCAST_OK);
    double before = sample_cov(sky, 12.3, 45.6);
    struct {
        const char *why;
        const char *expect;
    } cases[] = {
        {"ni", "grid.ni x nj = 1 x 37"},        {"lat", "grid.lat_first_deg = 91"},
        {"nan lon", "grid.lon_first_deg = nan"}, {"same lat", "the rows need a span"},
        {"span", "must be 0..360"},              {"unit", "grid.coverage_unit = 7"},
        {"coverage", "grid.layers[0].coverage[40] = 1.5: must be 0..1"},
        {"percent", "grid.layers[0].coverage[40] = 140: must be 0..100 (%)"},
        {"inf", "grid.layers[0].coverage[3] = inf"},
        {"null", "grid.layers[0].coverage is NULL"},
        {"role", "grid.layers[0].role = 9"},    {"type", "grid.layers[0].type = 99"},
        {"layers", "grid.layer_count = 0"},     {"base", "grid.layers[0].base[5] = 30000"},
        {"order", "point 6 has its top"},       {"pa", "grid.layers[0].base[0] = 500: must be 1000..110000 (Pa)"},
        {"convective", "grid.convective[2] = 2"}, {"edge", "grid.edge_m = -1"},
    };
    static float conv[NI * NJ];
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        overcast_weather_grid g = host_grid(false, false, false, cov, base, top);
        const char *w = cases[k].why;
        float saved_cov40 = cov[40], saved_cov3 = cov[3], saved_b5 = base[5], saved_t6 = top[6];
        float saved_b0 = base[0];
        if (!strcmp(w, "ni")) g.ni = 1;
        if (!strcmp(w, "lat")) g.lat_first_deg = 91.0;
        if (!strcmp(w, "nan lon")) g.lon_first_deg = NAN;
        if (!strcmp(w, "same lat")) g.lat_last_deg = g.lat_first_deg;
        if (!strcmp(w, "span")) { g.lon_first_deg = 0.0; g.lon_last_deg = 0.0 - 400.0; }
        if (!strcmp(w, "unit")) g.coverage_unit = (overcast_coverage_unit)7;
        if (!strcmp(w, "coverage")) cov[40] = 1.5f;
        if (!strcmp(w, "percent")) { g = host_grid(false, false, true, cov, base, top); cov[40] = 140.0f; }
        if (!strcmp(w, "inf")) cov[3] = INFINITY;
        if (!strcmp(w, "null")) g.layers[0].coverage = NULL;
        if (!strcmp(w, "role")) g.layers[0].role = (overcast_grid_role)9;
        if (!strcmp(w, "type")) g.layers[0].type = (overcast_cloud_type)99;
        if (!strcmp(w, "layers")) g.layer_count = 0;
        if (!strcmp(w, "base")) base[5] = 30000.0f;
        if (!strcmp(w, "order")) top[6] = base[6] - 1.0f;
        if (!strcmp(w, "pa")) { g.height_unit = OVERCAST_HEIGHT_PASCALS; base[0] = 500.0f; }
        if (!strcmp(w, "convective")) { memset(conv, 0, sizeof conv); conv[2] = 2.0f; g.convective = conv; }
        if (!strcmp(w, "edge")) g.edge_m = -1.0;
        CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_INVALID_ARGUMENT);
        CHECK_CONTAINS(overcast_last_error(sky), cases[k].expect);
        CHECK_NEAR(sample_cov(sky, 12.3, 45.6), before, 0.0);
        cov[40] = saved_cov40;
        cov[3] = saved_cov3;
        base[5] = saved_b5;
        top[6] = saved_t6;
        base[0] = saved_b0;
        host_grid(false, false, false, cov, base, top);
    }
    overcast_layer l = {OVERCAST_CLOUD_CUMULUS, 0.5, 1500.0, 1000.0, 0, 0, 0, 0, 0};
    overcast_region r = {0.0, 0.0, 1000.0, 0.0};
    r.radius_m = -5.0;
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 0, &r, &l, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "where.radius_m = -5");
    r.radius_m = 1000.0;
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 16, &r, &l, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "index = 16");
    l.coverage = 2.0;
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 0, &r, &l, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "layers[0].coverage = 2");
    l.coverage = 0.5;
    l.extinction_per_m = 0.01; /* a uniform slab: global only */
    CHECK_EQ_INT(overcast_set_regional_layers(sky, 0, &r, &l, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "uniform slab");
    CHECK_EQ_INT(overcast_set_layers(sky, &l, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "cannot be combined with a weather grid");
    CHECK_EQ_INT(overcast_set_weather_transition(sky, -1.0), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "seconds = -1");
    overcast_weather_sample w;
    CHECK_EQ_INT(overcast_sample_weather(sky, 91.0, 0.0, &w), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "latitude 91");
    CHECK_EQ_INT(overcast_sample_weather(sky, 0.0, NAN, &w), OVERCAST_INVALID_ARGUMENT);
    CHECK_EQ_INT(overcast_sample_weather(sky, 0.0, 0.0, NULL), OVERCAST_INVALID_ARGUMENT);
    CHECK_EQ_INT(overcast_load_weather(sky, NULL), OVERCAST_INVALID_ARGUMENT);
    CHECK_EQ_INT(overcast_load_weather(sky, "/nonexistent/file.grib2"), OVERCAST_IO_ERROR);
    CHECK_CONTAINS(overcast_last_error(sky), "cannot open");
    CHECK_NEAR(sample_cov(sky, 12.3, 45.6), before, 0.0);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
}

/* ---- EXR weather tiles ------------------------------------------------------------------------ */

/* A tile written with the public EXR writer (README "EXR weather"), read back as weather:
 * the same values as the same grid handed over directly. */
static void test_exr_tile(overcast_sky *sky)
{
    enum { W = 9, H = 5 };
    overcast_image img;
    memset(&img, 0, sizeof img);
    img.width = W;
    img.height = H;
    img.channels = 4;
    static const char *const names[4] = {"L0.coverage", "L0.base_m", "L0.top_m", "L2.coverage"};
    for (int c = 0; c < 4; c++)
        snprintf(img.names[c], sizeof img.names[c], "%s", names[c]);
    static float px[W * H * 4];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float *p = &px[(y * W + x) * 4];
            p[0] = 0.1f * (float)x;            /* row 0 is the north */
            p[1] = 500.0f + 100.0f * (float)y;
            p[2] = 2000.0f;
            p[3] = 0.5f;
        }
    img.pixels = px;
    static const char *const attrs[6] = {"overcast.north_deg", "overcast.south_deg",
                                         "overcast.west_deg", "overcast.east_deg",
                                         "overcast.L2.role", "overcast.L2.type"};
    double values[6] = {52.0, 48.0, 10.0, 18.0, 2.0, (double)OVERCAST_CLOUD_CIRRUS};
    img.attribute_count = 6;
    for (int a = 0; a < 6; a++) {
        snprintf(img.attribute_names[a], sizeof img.attribute_names[a], "%s", attrs[a]);
        img.attribute_values[a] = values[a];
    }
    char path[512];
    snprintf(path, sizeof path, "%s/weather_tile.exr", test_tmp_dir());
    overcast_message msg;
    CHECK_EQ_INT(overcast_exr_write(path, &img, OVERCAST_EXR_FLOAT, &msg), OVERCAST_OK);
    CHECK_EQ_INT(overcast_load_weather(sky, path), OVERCAST_OK);
    CHECK_CONTAINS(overcast_last_error(sky), ""); /* no error recorded is fine too */
    overcast_weather_sample w;
    /* Pixel (x, y) at lon 10 + x, lat 52 - y: the bilinear value in between. */
    overcast_sample_weather(sky, 50.5, 13.5, &w);
    CHECK_NEAR(w.layer[0].coverage, 0.35, 1e-6);
    CHECK_NEAR(w.layer[0].base_m, 500.0 + 150.0, 1e-3);
    CHECK_NEAR(w.layer[0].top_m, 2000.0, 1e-3);
    CHECK_NEAR(w.layer[2].coverage, 0.5, 1e-6);
    CHECK_EQ_INT(w.layer[2].type, OVERCAST_CLOUD_CIRRUS);
    CHECK_NEAR(w.layer[2].base_m, 8000.0, 1e-3); /* the high role's default heights */
    /* Slot 1 has no channel: missing, so the global layer shows (none here). */
    CHECK_NEAR(w.layer[1].coverage, 0.0, 0.0);
    printf("EXR weather tile: slot 0 %.3f %s %.0f..%.0f m, slot 2 %.3f %s at 50.5 N, 13.5 E\n",
           w.layer[0].coverage, overcast_cloud_type_name(w.layer[0].type), w.layer[0].base_m,
           w.layer[0].top_m, w.layer[2].coverage, overcast_cloud_type_name(w.layer[2].type));
    /* Without the bounds: refused by name. */
    img.attribute_count = 0;
    CHECK_EQ_INT(overcast_exr_write(path, &img, OVERCAST_EXR_FLOAT, &msg), OVERCAST_OK);
    CHECK_EQ_INT(overcast_load_weather(sky, path), OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(overcast_last_error(sky), "no \"overcast.north_deg\" attribute");
    overcast_sample_weather(sky, 50.5, 13.5, &w);
    CHECK_NEAR(w.layer[0].coverage, 0.35, 1e-6); /* the weather stays */
    /* A coverage out of range in the file: the grid's checks, naming the value. */
    img.attribute_count = 6;
    px[4 * 7] = 3.0f;
    CHECK_EQ_INT(overcast_exr_write(path, &img, OVERCAST_EXR_FLOAT, &msg), OVERCAST_OK);
    CHECK_EQ_INT(overcast_load_weather(sky, path), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "coverage[7] = 3");
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
}

/* ---- transitions ------------------------------------------------------------------------------- */

/* A new grid with a 20 s transition: the sky keeps drawing the old weather while the new one
 * is built (a budget per frame), then blends it in over 20 s of view time; the map's
 * generations and the query agree. overcast_prepare steps the map without rendering. */
static void test_transition(overcast_sky *sky)
{
    static float a[4] = {0.2f, 0.2f, 0.2f, 0.2f}, b[4] = {0.8f, 0.8f, 0.8f, 0.8f};
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = g.nj = 2;
    g.lat_first_deg = -80.0;
    g.lat_last_deg = 80.0;
    g.lon_first_deg = -180.0;
    g.lon_last_deg = 0.0;
    g.layer_count = 1;
    g.layers[0].coverage = a;
    CHECK_EQ_INT(overcast_set_weather_transition(sky, 20.0), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    /* A 16 x 16 view of 90 deg: only its position matters here. */
    overcast_view v = support_view_at(10.0, -60.0, 1000.0, 0.0, 0.0, 16, 16, 90.0);
    v.time_s = 0.0;
    CHECK_EQ_INT(overcast_prepare(sky, &v), OVERCAST_OK); /* the first map: built at once */
    CHECK_NEAR(sample_cov(sky, 10.0, -60.0), 0.2, 1e-6);
    g.layers[0].coverage = b;
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    uint64_t scene = sky->scene;
    int built_at = -1, blended_at = -1;
    double mid = -1.0;
    for (int k = 1; k <= 600; k++) {
        v.time_s = 0.1 * k; /* 10 frames a second */
        CHECK_EQ_INT(overcast_prepare(sky, &v), OVERCAST_OK);
        double c = sample_cov(sky, 10.0, -60.0);
        if (built_at < 0 && sky->model.wmap.fading >= 0)
            built_at = k;
        if (built_at > 0 && k == built_at + 100)
            mid = c; /* 10 s into the blend */
        if (blended_at < 0 && built_at > 0 && sky->model.wmap.fading < 0) {
            blended_at = k;
            break;
        }
        if (built_at < 0)
            CHECK_NEAR(c, 0.2, 1e-6); /* the old weather while the new is built */
    }
    printf("transition of 20 s: built in %d frames (%.1f s), blended after %d more frames; "
           "coverage 10 s into the blend %.3f (0.2 -> 0.8); scene bumps %llu\n", built_at,
           0.1 * built_at, blended_at - built_at, mid,
           (unsigned long long)(sky->scene - scene));
    CHECK(built_at > 1);  /* spread over frames, not at once */
    CHECK_NEAR(blended_at - built_at, 200, 2); /* 20 s at 10 frames a second */
    CHECK_NEAR(mid, 0.5, 0.02);
    CHECK_NEAR(sample_cov(sky, 10.0, -60.0), 0.8, 1e-6);
    CHECK(sky->scene - scene >= 150); /* the TAA is told as the blend moves */
    /* A host that sends its layers again with another wind: the same clouds, no rebuild
     * (one frame's budget of resampling, not the window's 65536 texels, which a change
     * without transition time builds at once). */
    CHECK_EQ_INT(overcast_set_weather_transition(sky, 0.0), OVERCAST_OK);
    overcast_layer l = {OVERCAST_CLOUD_CUMULUS, 0.35, 1500.0, 1000.0, 5.0, 270.0, 0, 0, 0};
    for (int k = 0; k < 3; k++) {
        l.wind_speed_mps = 5.0 + k;
        CHECK_EQ_INT(overcast_set_layers(sky, &l, 1), OVERCAST_OK);
        uint64_t before = sky->model.wmap.texels_sampled;
        v.time_s += 0.1;
        CHECK_EQ_INT(overcast_prepare(sky, &v), OVERCAST_OK);
        uint64_t spent = sky->model.wmap.texels_sampled - before;
        printf("wind %.0f m/s: %llu texels resampled\n", l.wind_speed_mps, (unsigned long long)spent);
        if (k == 0) /* the first set changes the global coverage: new clouds, a rebuild */
            CHECK(spent >= (uint64_t)OVC_WMAP_SIZE * OVC_WMAP_SIZE);
        else
            CHECK(spent <= OVC_WMAP_BUDGET);
    }
    CHECK_EQ_INT(overcast_set_weather_transition(sky, 0.0), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
}

/* ---- the weather map's debug view ------------------------------------------------------------- */

static void test_weather_view(overcast_sky *sky)
{
    static float cov[NI * NJ], base[NI * NJ], top[NI * NJ];
    overcast_weather_grid g = host_grid(false, false, false, cov, base, top);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    /* A 16 x 16 view of 90 deg: only its position matters here. */
    overcast_view v = support_view_at(33.0, 44.0, 2000.0, 0.0, 0.0, 16, 16, 90.0);
    v.time_s = 1000.0;
    overcast_image img;
    CHECK_EQ_INT(overcast_debug_image(sky, &v, OVERCAST_DEBUG_WEATHER, 0, 16, 16, NULL, &img),
                 OVERCAST_OK);
    CHECK_EQ_INT(img.width, OVC_WMAP_SIZE);
    CHECK_EQ_INT(overcast_image_channel(&img, "coverage"), 0);
    /* The camera sits in the window's middle texel (128, 127 from the top): its coverage is
     * the weather there, to the texel's 5 km (the field's slope: under 0.01 per 5 km). */
    double centre = img.pixels[4 * (127 * OVC_WMAP_SIZE + 128)];
    double here = sample_cov(sky, 33.0, 44.0);
    printf("weather view: centre texel coverage %.4f, the weather at the camera %.4f\n", centre,
           here);
    CHECK_NEAR(centre, here, 0.01);
    overcast_image_release(&img, NULL);
    /* A teleport to the other side of the globe, the same weather: the map is made again
     * there, in a frame of its own. */
    v.latitude_deg = -40.0;
    v.longitude_deg = -70.0;
    v.time_s += 1.0;
    CHECK_EQ_INT(overcast_debug_image(sky, &v, OVERCAST_DEBUG_WEATHER, 0, 16, 16, NULL, &img),
                 OVERCAST_OK);
    centre = img.pixels[4 * (127 * OVC_WMAP_SIZE + 128)];
    here = sample_cov(sky, -40.0, -70.0);
    printf("after a teleport to 40 S, 70 W: centre texel %.4f, the weather there %.4f\n", centre,
           here);
    CHECK_NEAR(centre, here, 0.01);
    overcast_image_release(&img, NULL);
    CHECK_EQ_INT(overcast_debug_image(sky, &v, OVERCAST_DEBUG_WEATHER, 4, 16, 16, NULL, &img),
                 OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "layer = 4: a weather slot is 0..3");
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
    CHECK_EQ_INT(overcast_debug_image(sky, &v, OVERCAST_DEBUG_WEATHER, 0, 16, 16, NULL, &img),
                 OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "needs a weather grid or regional layers");
}

/* ---- the weather map's texels ----------------------------------------------------------------- */

/* Texels of maps made around two anchors 330 km apart hold, at the same place, what the
 * exact composition gives there, to the tiles' and texels' interpolation (the field changes
 * by at most 0.08 per 100 km: the lattice of 9.8 km and texels of 5 km leave ~1e-3). */
static void test_map_texels(overcast_sky *sky)
{
    static float cov[NI * NJ], base[NI * NJ], top[NI * NJ];
    overcast_weather_grid g = host_grid(false, false, false, cov, base, top);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    const overcast_allocator *a = &sky->core.allocator;
    ovc_wmap maps[2];
    double anchors[2][2] = {{60.5, 179.5}, {60.5, -174.5}};
    for (int m = 0; m < 2; m++) {
        ovc_wmap_init(&maps[m], a);
        ovc_wmap_camera cam;
        cam.lat_deg = anchors[m][0];
        cam.lon_deg = anchors[m][1];
        cam.height_m = 10000.0;
        cam.time_s = 0.0;
        ovc_geo_geodetic_to_ecef(cam.lat_deg, cam.lon_deg, cam.height_m, cam.ecef, NULL);
        CHECK_EQ_INT(ovc_wmap_update(&maps[m], &sky->weather, &cam), OVERCAST_OK);
        CHECK(ovc_wmap_active(&maps[m]));
    }
    double worst = 0.0, worst_between = 0.0;
    int compared = 0;
    for (int k = 0; k < 400; k++) {
        double lat = 59.5 + 2.0 * (k % 20) / 19.0, lon = 178.0 + 6.0 * (k / 20) / 19.0;
        double ecef[3];
        ovc_geo_geodetic_to_ecef(lat, lon, 0.0, ecef, NULL);
        float v[2][5][4];
        for (int m = 0; m < 2; m++) {
            int g0 = maps[m].shown;
            double xy[2];
            ovc_wmap_project(&maps[m], g0, ecef, xy);
            /* Inside the window, well within the horizon radius. */
            CHECK(hypot(xy[0] - maps[m].gen[g0].camera_xy[0], xy[1] - maps[m].gen[g0].camera_xy[1]) <
                  0.5 * OVC_WMAP_SIZE * OVC_WMAP_TEXEL_M - 2.0 * OVC_WMAP_TEXEL_M);
            /* The texel centre nearest the point, and the exact weather there. */
            double cx = (floor(xy[0] / OVC_WMAP_TEXEL_M) + 0.5) * OVC_WMAP_TEXEL_M;
            double cy = (floor(xy[1] / OVC_WMAP_TEXEL_M) + 0.5) * OVC_WMAP_TEXEL_M;
            int ti = (int)(((int64_t)floor(cx / OVC_WMAP_TEXEL_M) % OVC_WMAP_SIZE + OVC_WMAP_SIZE) %
                           OVC_WMAP_SIZE);
            int tj = (int)(((int64_t)floor(cy / OVC_WMAP_TEXEL_M) % OVC_WMAP_SIZE + OVC_WMAP_SIZE) %
                           OVC_WMAP_SIZE);
            ovc_wmap_texel_at(&maps[m], g0, cx, cy, v[m]);
            float stored = ovc_wmap_texel(&maps[m], g0, 0, ti, tj, 0);
            CHECK_NEAR(stored, v[m][0][0], 1e-6); /* the staging holds what the twin gives */
            /* The texel centre's geodetic position. */
            double lat_c = lat, lon_c = lon;
            {
                const ovc_wmap_gen *gen = &maps[m].gen[g0];
                double r = gen->radius_m, sx = cx / r, sy = cy / r, s2 = sx * sx + sy * sy;
                double enu[3] = {cx, cy, -r * s2 / (1.0 + sqrt(1.0 - s2))}, e[3], h;
                ovc_geo_enu_to_ecef(&gen->frame, enu, e);
                ovc_geo_ecef_to_geodetic(e, &lat_c, &lon_c, &h);
            }
            double exact = sample_cov(sky, lat_c, lon_c);
            worst = fmax(worst, fabs(v[m][0][0] - exact));
        }
        worst_between = fmax(worst_between, fabs(v[0][0][0] - v[1][0][0]));
        compared++;
    }
    printf("weather map: %d points across the antimeridian at 59.5..61.5 N, two map frames 330 km "
           "apart: worst |texel - exact| %.2e, worst |frame A - frame B| %.2e; resident "
           "tiles %d and %d\n", compared, worst, worst_between, maps[0].tiles.resident,
           maps[1].tiles.resident);
    CHECK(worst <= 0.01);
    /* The two frames' texels are 5 km apart at most: the field's slope (<= 0.02 per 5 km). */
    CHECK(worst_between <= 0.03);
    for (int m = 0; m < 2; m++)
        ovc_wmap_destroy(&maps[m]);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
}

/* The reduced tiles: every point in exactly the tile whose bounds contain it, tiles about as
 * wide as tall at every latitude, and the pole rows few. */
static void test_tiles(void)
{
    CHECK_EQ_INT(ovc_geo_rtile_columns(8, 128), 512);
    CHECK_EQ_INT(ovc_geo_rtile_columns(8, 255), 7);
    CHECK_EQ_INT(ovc_geo_rtile_columns(8, 0), 7);
    uint64_t seed = 3;
    int bad = 0;
    double widest_km = 0.0;
    for (int k = 0; k < 20000; k++) {
        double lat = -90.0 + 180.0 * lcg_unit(&seed), lon = -180.0 + 360.0 * lcg_unit(&seed);
        if (k == 0) lat = 90.0;
        if (k == 1) lon = 180.0;
        uint64_t id;
        double u, v;
        CHECK(ovc_geo_rtile_from_geodetic(8, lat, lon, &id, &u, &v) == OVC_GEO_OK);
        ovc_geo_tile_bounds b;
        ovc_geo_rtile_get_bounds(id, &b);
        double l2 = lon >= 180.0 ? lon - 360.0 : lon;
        if (!(lat >= b.south_deg && lat <= b.north_deg && l2 >= b.west_deg && l2 <= b.east_deg))
            bad++;
        double la, lo;
        ovc_geo_rtile_to_geodetic(id, u, v, &la, &lo);
        if (fabs(la - lat) > 1e-9 || fabs(remainder(lo - lon, 360.0)) > 1e-9)
            bad++;
        double mid = 0.5 * (b.south_deg + b.north_deg);
        widest_km = fmax(widest_km, (b.east_deg - b.west_deg) * 111.195 *
                                        cos(fmin(fabs(b.south_deg), fabs(b.north_deg)) *
                                            OVC_PI / 180.0) * (fabs(mid) < 89.0 ? 1.0 : 0.0));
    }
    printf("reduced tiles (level 8): 20000 points, %d outside their tile; widest tile edge "
           "%.1f km (rows 78.2 km)\n", bad, widest_km);
    CHECK_EQ_INT(bad, 0);
    CHECK(widest_km <= 78.3);
}

int main(void)
{
    make_truth();
    test_tiles();
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_weather");
    counting_allocator c = {0, 0, 0};
    overcast_sky *sky = test_counted_sky(&c);
    CHECK(sky != NULL);
    if (sky) {
        test_grid_bilinear(sky);
        test_regional_grid(sky);
        test_regions(sky);
        test_bad_input(sky);
        test_exr_tile(sky);
        test_transition(sky);
        test_weather_view(sky);
        test_map_texels(sky);
    }
    overcast_destroy(sky);
    CHECK_EQ_INT(c.live_blocks, 0);
    hgl_destroy(ctx);
    return check_summary("test_weather");
}
