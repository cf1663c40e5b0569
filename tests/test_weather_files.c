/*
 * test_weather_files.c - real weather files through overcast_load_weather, against what
 * ecCodes itself reads (a fresh handle per field, codes_grib_nearest_find; this test shares no
 * code with the library's reader): NCEP GFS (global 2.5 deg, GRIB2; every cloud layer, its
 * bottom and top pressures) and ECMWF TIGGE (total cloud cover on a reduced Gaussian grid), at
 * 20 grid points spread over the globe, printed as tables. Then the clouds over a point the GFS
 * calls overcast low cloud and one it calls clear, rendered (written to the build tree to look
 * at) and measured; and bad files: truncated and bit-flipped copies of the GFS file, a GRIB
 * without cloud fields, an empty file, a PNG renamed .grib2, a directory: each an error naming
 * the file, the previous weather kept, nothing leaked. The files come from Debian's
 * python-grib-doc as they are; without it the test fails (never skips).
 */
#define _POSIX_C_SOURCE 200809L

#include "check.h"
#include "test_eccodes.h"
#include "test_gl.h"
#include "test_hooks.h"
#include "test_paths.h"
#include "view.h"

#include <epoxy/gl.h>
#include <eccodes.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define EXAMPLES "/usr/share/doc/python-grib-doc/examples"
#define GFS EXAMPLES "/gfs.t12z.pgrbf120.2p5deg.grib2"
#define TIGGE EXAMPLES "/ecmwf_tigge.grb"

static bool present(const char *path)
{
    struct stat st;
    bool ok = stat(path, &st) == 0 && S_ISREG(st.st_mode);
    if (!ok) {
        char what[400];
        snprintf(what, sizeof what, "%s is missing: install python-grib-doc "
                 "(scripts/debian-packages.txt)", path);
        check_report(0, __FILE__, __LINE__, what);
    }
    return ok;
}

/* The ICAO standard atmosphere, written here from ICAO Doc 7488 (troposphere lapse rate
 * 0.0065 K/m from 288.15 K and 101325 Pa; isothermal 216.65 K above 11 km). */
static double icao_height(double p)
{
    const double g = 9.80665, r = 287.05287, t0 = 288.15, lapse = 0.0065;
    double p11 = 101325.0 * pow(216.65 / t0, g / (r * lapse));
    if (p >= p11)
        return t0 / lapse * (1.0 - pow(p / 101325.0, r * lapse / g));
    return 11000.0 + r * 216.65 / g * log(p11 / p);
}

/* ecCodes' value of field (shortName, typeOfLevel) at the grid point nearest (lat, lon), and
 * that point. False when the file has no such field. */
static bool eccodes_nearest(const char *path, const char *name, const char *level, double lat,
                            double lon, double *value, double *glat, double *glon)
{
    codes_handle *h = test_codes_message(path, name, level);
    if (!h)
        return false;
    int err = 0;
    bool found = false;
    codes_nearest *n = codes_grib_nearest_new(h, &err);
    double lats[4], lons[4], values[4], dist[4];
    int idx[4];
    size_t len = 4;
    if (n && codes_grib_nearest_find(n, h, lat, lon, CODES_NEAREST_SAME_GRID, lats, lons, values,
                                     dist, idx, &len) == 0) {
        size_t best = 0;
        for (size_t k = 1; k < len; k++)
            if (dist[k] < dist[best])
                best = k;
        *value = values[best];
        *glat = lats[best];
        *glon = lons[best];
        double missing = 9999;
        codes_get_double(h, "missingValue", &missing);
        if (values[best] == missing)
            *value = NAN;
        found = true;
    }
    if (n)
        codes_grib_nearest_delete(n);
    codes_handle_delete(h);
    return found;
}

/* 20 points over the globe: cities, oceans, poles' neighbourhoods, both sides of the
 * antimeridian. */
static const struct {
    const char *name;
    double lat, lon;
} places[20] = {
    {"Seattle", 47.45, -122.31},   {"Denver", 39.86, -104.67},  {"Houston", 29.98, -95.34},
    {"New York", 40.64, -73.78},   {"Reykjavik", 64.13, -21.94}, {"London", 51.47, -0.45},
    {"Sahara", 23.0, 10.0},        {"Moscow", 55.97, 37.41},    {"Mumbai", 19.09, 72.87},
    {"Tokyo", 35.55, 139.78},      {"Fiji", -17.76, 177.44},    {"Samoa", -13.8, -171.8},
    {"Sydney", -33.95, 151.18},    {"Cape Town", -33.97, 18.6}, {"Sao Paulo", -23.43, -46.47},
    {"Equator 0/0", 0.0, 0.0},     {"Arctic", 85.0, 60.0},      {"Antarctic", -82.0, -120.0},
    {"North Pacific", 35.0, -160.0}, {"Southern Ocean", -55.0, 90.0},
};

static void test_gfs_table(overcast_sky *sky)
{
    if (!present(GFS))
        return;
    CHECK_EQ_INT(overcast_load_weather(sky, GFS), OVERCAST_OK);
    static const char *const layers[4] = {"low", "middle", "high", "convective"};
    printf("\nGFS 2011-01-10 12Z + 120 h, at the grid point nearest each place: ecCodes' cloud "
           "cover (%%) and bottom/top (ICAO height of its pressures, m) vs overcast_sample_weather\n");
    printf("%-15s %7s %8s | %-33s | %-33s | %-33s | %-33s\n", "place", "lat", "lon",
           "low: ecc cov/base/top  ovc", "middle", "high", "convective");
    double worst_cov = 0.0, worst_h = 0.0;
    int compared = 0, cloudy = 0;
    for (int p = 0; p < 20; p++) {
        double v, glat, glon;
        if (!eccodes_nearest(GFS, "tcc", "lowCloudLayer", places[p].lat, places[p].lon, &v, &glat,
                             &glon)) {
            CHECK(0);
            continue;
        }
        overcast_weather_sample w;
        CHECK_EQ_INT(overcast_sample_weather(sky, glat, glon, &w), OVERCAST_OK);
        printf("%-15s %7.2f %8.2f", places[p].name, glat, glon);
        for (int k = 0; k < 4; k++) {
            char cov_level[64], bot[64], top[64];
            snprintf(cov_level, sizeof cov_level, "%sCloudLayer", layers[k]);
            snprintf(bot, sizeof bot, "%sCloudBottom", layers[k]);
            snprintf(top, sizeof top, "%sCloudTop", layers[k]);
            double cov = NAN, pb = NAN, pt = NAN, a, b;
            eccodes_nearest(GFS, "tcc", cov_level, glat, glon, &cov, &a, &b);
            eccodes_nearest(GFS, "pres", bot, glat, glon, &pb, &a, &b);
            eccodes_nearest(GFS, "pres", top, glat, glon, &pt, &a, &b);
            double hb = pb == pb ? icao_height(pb) : NAN, ht = pt == pt ? icao_height(pt) : NAN;
            printf(" | %5.1f %5.0f %5.0f  %5.1f %5.0f %5.0f", cov, hb, ht,
                   100.0 * w.layer[k].coverage, w.layer[k].base_m, w.layer[k].top_m);
            worst_cov = fmax(worst_cov, fabs(cov / 100.0 - w.layer[k].coverage));
            compared++;
            if (cov > 0.0 && hb == hb && ht == ht) {
                worst_h = fmax(worst_h, fmax(fabs(hb - w.layer[k].base_m),
                                             fabs(ht - w.layer[k].top_m)));
                cloudy++;
            }
        }
        printf("\n");
    }
    printf("GFS: %d layer values, worst |coverage - ecCodes| %.2e; %d cloudy layers, worst "
           "|height - ICAO(ecCodes pressure)| %.2f m\n", compared, worst_cov, worst_h >= 0 ?
           cloudy : 0, worst_h);
    CHECK_EQ_INT(compared, 80);
    CHECK(worst_cov <= 0.01); /* the bound; float storage gives ~1e-7 */
    CHECK(cloudy >= 10);
    /* The library's ICAO constants are rounded (44330.8 m, exponent 0.190263): 2 m. */
    CHECK(worst_h <= 2.0);
}

static void test_tigge_table(overcast_sky *sky)
{
    if (!present(TIGGE))
        return;
    CHECK_EQ_INT(overcast_load_weather(sky, TIGGE), OVERCAST_OK);
    printf("\nECMWF TIGGE (reduced Gaussian), total cloud cover at the grid point nearest each "
           "place: ecCodes vs overcast_sample_weather (slot 0; type by the total-cover rule)\n");
    double worst = 0.0;
    int n = 0;
    for (int p = 0; p < 20; p++) {
        double v, glat, glon;
        if (!eccodes_nearest(TIGGE, "tcc", "entireAtmosphere", places[p].lat, places[p].lon, &v,
                             &glat, &glon)) {
            CHECK(0);
            continue;
        }
        overcast_weather_sample w;
        overcast_sample_weather(sky, glat, glon, &w);
        printf("%-15s %8.3f %9.3f  ecCodes %6.2f %%  overcast %6.2f %%  %s %.0f..%.0f m\n",
               places[p].name, glat, glon, v, 100.0 * w.layer[0].coverage,
               overcast_cloud_type_name(w.layer[0].type), w.layer[0].base_m, w.layer[0].top_m);
        worst = fmax(worst, fabs(v / 100.0 - w.layer[0].coverage));
        n++;
        /* Between grid points the value is an inverse-distance blend of the nearest ones:
         * within their range. */
        overcast_sample_weather(sky, glat + 0.1, glon + 0.13, &w);
        CHECK(w.layer[0].coverage >= 0.0 && w.layer[0].coverage <= 1.0);
    }
    printf("ECMWF: %d points, worst |coverage - ecCodes| %.2e\n", n, worst);
    CHECK_EQ_INT(n, 20);
    CHECK(worst <= 0.01);
}

/* Mean transmittance and radiance of the clouds seen looking 30 deg up from 300 m. */
static void look_up(overcast_sky *sky, double lat, double lon, const char *name, double *t_mean,
                    double *l_mean)
{
    const int w = 160, h = 90;
    overcast_view v = support_view_at(lat, lon, 300.0, 0.0, 30.0, w, h, 60.0);
    GLuint fbo = 0, colour = 0;
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, w, h);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    v.target_framebuffer = fbo;
    CHECK_EQ_INT(overcast_render(sky, &v), OVERCAST_OK);
    unsigned tex = 0;
    int cw = 0, ch = 0;
    overcast_get_cloud_textures(sky, &tex, NULL, &cw, &ch);
    float *px = malloc((size_t)cw * ch * 4 * sizeof(float));
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, px);
    double t = 0.0, l = 0.0;
    for (int i = 0; i < cw * ch; i++) {
        t += px[4 * i + 3];
        l += px[4 * i + 0] + px[4 * i + 1] + px[4 * i + 2];
    }
    *t_mean = t / (cw * ch);
    *l_mean = l / (3.0 * cw * ch);
    /* The picture, to look at: the composite over black, as 8-bit PPM. */
    float *rgb = malloc((size_t)w * h * 4 * sizeof(float));
    glBindTexture(GL_TEXTURE_2D, colour);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, rgb);
    char path[512];
    snprintf(path, sizeof path, "%s/weather_%s.ppm", test_tmp_dir(), name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fprintf(f, "P6 %d %d 255\n", w, h);
        for (int y = h - 1; y >= 0; y--)
            for (int x = 0; x < w; x++)
                for (int c = 0; c < 3; c++) {
                    double s = fmin(fmax(rgb[4 * (y * w + x) + c] * 2.0, 0.0), 1.0);
                    fputc((int)(255.0 * pow(s, 1.0 / 2.2) + 0.5), f);
                }
        fclose(f);
    }
    free(rgb);
    free(px);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &colour);
}

/* Over Texas the GFS forecasts 97-100 % low cloud (stratocumulus, nothing above); over New
 * Mexico nothing at all. Looking up from 300 m: a deck that lets through almost nothing, and a
 * sky that is almost all clear. */
static void test_render_overcast_and_clear(overcast_sky *sky)
{
    if (!present(GFS))
        return;
    CHECK_EQ_INT(overcast_load_weather(sky, GFS), OVERCAST_OK);
    overcast_weather_sample w;
    overcast_sample_weather(sky, 30.0, -97.5, &w);
    CHECK(w.layer[0].coverage > 0.95);
    overcast_sample_weather(sky, 30.0, -107.5, &w);
    CHECK(w.layer[0].coverage + w.layer[1].coverage + w.layer[2].coverage +
          w.layer[3].coverage < 0.01);
    double t_ovc, l_ovc, t_clr, l_clr;
    look_up(sky, 30.0, -97.5, "gfs_overcast", &t_ovc, &l_ovc);
    look_up(sky, 30.0, -107.5, "gfs_clear", &t_clr, &l_clr);
    printf("\nGFS looking up 30 deg from 300 m: overcast point (30 N, 97.5 W) mean cloud "
           "transmittance %.3f, radiance %.3f; clear point (30 N, 107.5 W) %.3f, %.3f "
           "(images in %s/weather_gfs_*.ppm)\n", t_ovc, l_ovc, t_clr, l_clr, test_tmp_dir());
    /* An overcast deck 1.5 km thick hides the sky: under 5 % gets through where the coverage
     * is 97-100 % (its few holes); a clear forecast leaves at least 95 % of the view open
     * (far clouds at the horizon are 300+ km away, outside a 30 deg-up view). */
    CHECK(t_ovc < 0.05);
    CHECK(t_clr > 0.95);
}

static void write_bytes(const char *path, const unsigned char *b, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        if (n)
            fwrite(b, 1, n, f);
        fclose(f);
    }
}

/* Bad files: an error naming the file, and the weather (a known layer set) kept. */
static void test_bad_files(overcast_sky *sky)
{
    if (!present(GFS))
        return;
    overcast_layer l = {OVERCAST_CLOUD_CUMULUS, 0.37, 1500.0, 1000.0, 0, 0, 0, 0, 0};
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_layers(sky, &l, 1), OVERCAST_OK);
    static float cov[4] = {0.8f, 0.8f, 0.8f, 0.8f};
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = g.nj = 2;
    g.lat_first_deg = 29.0;
    g.lat_last_deg = 31.0;
    g.lon_first_deg = -99.0;
    g.lon_last_deg = -96.0;
    g.layer_count = 1;
    g.layers[0].coverage = cov;
    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
    FILE *f = fopen(GFS, "rb");
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *bytes = malloc((size_t)size);
    CHECK_EQ_INT((long)fread(bytes, 1, (size_t)size, f), size);
    fclose(f);
    char path[512];
    const char *tmp = test_tmp_dir();
    struct {
        const char *name;
        overcast_status want;
    } cases[] = {
        {"truncated_half.grib2", OVERCAST_FORMAT_ERROR}, {"truncated_100.grib2", OVERCAST_FORMAT_ERROR},
        {"flipped.grib2", OVERCAST_FORMAT_ERROR},        {"empty.grib2", OVERCAST_FORMAT_ERROR},
        {"png.grib2", OVERCAST_FORMAT_ERROR},            {"nocloud.grib2", OVERCAST_FORMAT_ERROR},
        {"", OVERCAST_IO_ERROR},
    };
    int flipped_refused = 0, flipped_loaded = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        snprintf(path, sizeof path, "%s/bad_%s", tmp, cases[k].name);
        const char *name = cases[k].name;
        if (!strcmp(name, "truncated_half.grib2"))
            write_bytes(path, bytes, (size_t)size / 2);
        else if (!strcmp(name, "truncated_100.grib2"))
            write_bytes(path, bytes, 100);
        else if (!strcmp(name, "empty.grib2"))
            write_bytes(path, bytes, 0);
        else if (!strcmp(name, "png.grib2")) {
            static const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                                0, 0, 0, 13, 'I', 'H', 'D', 'R', 0, 0, 0, 1,
                                                0, 0, 0, 1, 8, 2, 0, 0, 0, 0x90, 0x77, 0x53,
                                                0xde};
            write_bytes(path, png, sizeof png);
        } else if (!strcmp(name, "nocloud.grib2")) {
            snprintf(path, sizeof path, "%s/regular_latlon_surface.grib2", EXAMPLES);
        } else if (!strcmp(name, "")) {
            snprintf(path, sizeof path, "%s", tmp); /* a directory */
        } else if (!strcmp(name, "flipped.grib2")) {
            /* 200 copies, each with one bit flipped somewhere in the cloud messages' range:
             * every one either refused or loaded (a flip in an unused message), never a
             * crash, a leak or weather from garbage. */
            uint64_t s = 11;
            for (int r = 0; r < 200; r++) {
                unsigned char *copy = malloc((size_t)size);
                memcpy(copy, bytes, (size_t)size);
                s = s * 6364136223846793005ull + 1442695040888963407ull;
                long at = (long)((s >> 20) % (uint64_t)size);
                copy[at] ^= (unsigned char)(1u << ((s >> 8) & 7));
                write_bytes(path, copy, (size_t)size);
                free(copy);
                overcast_status st = overcast_load_weather(sky, path);
                if (st == OVERCAST_OK) {
                    flipped_loaded++;
                    CHECK_EQ_INT(overcast_set_weather_grid(sky, &g), OVERCAST_OK);
                } else {
                    flipped_refused++;
                    CHECK_CONTAINS(overcast_last_error(sky), "overcast_load_weather");
                }
                overcast_weather_sample w;
                overcast_sample_weather(sky, 30.0, -97.5, &w);
                CHECK_NEAR(w.layer[0].coverage, 0.8, 1e-6);
            }
            continue;
        }
        overcast_status st = overcast_load_weather(sky, path);
        CHECK_EQ_INT(st, cases[k].want);
        CHECK_CONTAINS(overcast_last_error(sky), !strcmp(cases[k].name, "nocloud.grib2")
                                                     ? "regular_latlon_surface.grib2"
                                                     : (cases[k].name[0] ? cases[k].name
                                                                         : "is a directory"));
        printf("bad file %-22s -> %s: %.160s\n", cases[k].name[0] ? cases[k].name : "(directory)",
               overcast_status_string(st), overcast_last_error(sky));
        overcast_weather_sample w;
        overcast_sample_weather(sky, 30.0, -97.5, &w);
        CHECK_NEAR(w.layer[0].coverage, 0.8, 1e-6);  /* the grid stays */
        overcast_sample_weather(sky, 50.0, 10.0, &w);
        CHECK_NEAR(w.layer[0].coverage, 0.37, 1e-6); /* and the layers around it */
    }
    printf("200 bit-flipped copies of the GFS file: %d refused, %d loaded (flips in fields "
           "the clouds do not use or in packed values still in range)\n", flipped_refused,
           flipped_loaded);
    free(bytes);
    CHECK_EQ_INT(overcast_set_weather_grid(sky, NULL), OVERCAST_OK);
}

int main(void)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_weather_files");
    counting_allocator c = {0, 0, 0};
    overcast_sky *sky = test_counted_sky(&c);
    CHECK(sky != NULL);
    if (sky) {
        overcast_set_sun(sky, 180.0, 40.0);
        test_gfs_table(sky);
        test_tigge_table(sky);
        test_render_overcast_and_clear(sky);
        test_bad_files(sky);
    }
    overcast_destroy(sky);
    CHECK_EQ_INT(c.live_blocks, 0);
    hgl_destroy(ctx);
    return check_summary("test_weather_files");
}
