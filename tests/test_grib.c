/*
 * test_grib.c - the GRIB reader (module/src/weather/grib.c) on the real files of Debian's
 * python-grib-doc, compared point by point with what ecCodes itself decodes there
 * (codes_grib_nearest_find on a fresh handle): NCEP GFS (regular lat/lon, GRIB2), ECMWF TIGGE
 * (reduced Gaussian), and Lambert conformal and polar stereographic grids (NCEP Eta and
 * southern Africa messages made into cloud cover here); GRIB1 (ECMWF and NCEP tables);
 * physical range checks, duplicates, files without cloud cover; and robustness: truncated,
 * bit-flipped, empty, non-GRIB, missing files and a directory, each input that broke ecCodes
 * in the fuzz runs, a deterministic mutation run of cloud messages (what scripts/fuzz-loaders
 * does at length, by hand), every allocation failing in turn, all with a counting allocator
 * (nothing left allocated) and nothing written to stderr; multi-field messages. The files
 * are required: without python-grib-doc the test fails.
 */
#define _POSIX_C_SOURCE 200809L

#include "check.h"
#include "test_eccodes.h"
#include "test_hooks.h"
#include "test_paths.h"
#include "weather/grib.h"

#include <eccodes.h>

#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Debian package python-grib-doc (scripts/debian-packages.txt). */
#define GRIB_EXAMPLES "/usr/share/doc/python-grib-doc/examples"

/* ---- files ------------------------------------------------------------------------------ */

/* The path of a real file; a failed check (never a skip) when it is missing. */
static bool example(const char *name, char *path, size_t size)
{
    snprintf(path, size, "%s/%s", GRIB_EXAMPLES, name);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
        return true;
    char what[600];
    snprintf(what, sizeof what, "the real GRIB file %s is missing: install the Debian package "
             "python-grib-doc (scripts/debian-packages.txt)", path);
    check_report(0, __FILE__, __LINE__, what);
    return false;
}

static void temp_path(char *out, size_t size, const char *tag)
{
    snprintf(out, size, "%s/test_grib_%ld_%s", test_tmp_dir(), (long)getpid(), tag);
}

static unsigned char *read_bytes(const char *path, size_t *size)
{
    *size = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    unsigned char *b = malloc(n > 0 ? (size_t)n : 1);
    if (b && n > 0 && fread(b, 1, (size_t)n, fp) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(fp);
    if (b)
        *size = (size_t)n;
    return b;
}

static bool write_bytes(const char *path, const void *bytes, size_t size)
{
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return false;
    bool ok = fwrite(bytes, 1, size, fp) == size;
    return fclose(fp) == 0 && ok;
}

/* ---- ecCodes, directly ----------------------------------------------------------------- */

/* The coded bytes of a handle, appended to a growing buffer. */
static void append_message(codes_handle *h, unsigned char **buf, size_t *size)
{
    const void *m = NULL;
    size_t len = 0;
    if (codes_get_message(h, &m, &len) != 0)
        return;
    unsigned char *b = realloc(*buf, *size + len);
    if (!b)
        return;
    memcpy(b + *size, m, len);
    *buf = b;
    *size += len;
}

typedef struct near_point {
    double lat, lon, value, distance_km;
    int index;
} near_point;

/* The grid point ecCodes finds nearest to (lat, lon), of the four it returns; `n` is made
 * once per handle (it keeps the grid's geometry between calls). */
static int eccodes_nearest(codes_nearest *n, codes_handle *h, double lat, double lon,
                           near_point *out)
{
    double lats[4], lons[4], values[4], dist[4];
    int index[4];
    size_t len = 4;
    int err = codes_grib_nearest_find(n, h, lat, lon, CODES_NEAREST_SAME_GRID, lats, lons,
                                      values, dist, index, &len);
    if (err || len == 0)
        return err ? err : -1;
    size_t best = 0;
    for (size_t i = 1; i < len; i++)
        if (dist[i] < dist[best])
            best = i;
    out->lat = lats[best];
    out->lon = lons[best];
    out->value = values[best];
    out->distance_km = dist[best];
    out->index = index[best];
    return 0;
}

/* ---- what a read gives ------------------------------------------------------------------ */

static const ovc_grib_field *field(const ovc_grib_file *f, ovc_grib_quantity q,
                                   ovc_grib_level level)
{
    for (int i = 0; i < f->field_count; i++)
        if (f->fields[i].quantity == q && f->fields[i].level == level)
            return &f->fields[i];
    return NULL;
}

/* The physical ranges grib.h promises, restated: a read that succeeds must keep to them. */
static bool value_allowed(ovc_grib_quantity q, float v)
{
    static const double lo[OVC_GRIB_QUANTITY_COUNT] = {0, 100, 150, -1000, 0};
    static const double hi[OVC_GRIB_QUANTITY_COUNT] = {1, 110000, 350, 100000, 20000};
    return isnan(v) || (v >= lo[q] && v <= hi[q]);
}

/* Problems of a successful read's result (0 for none). */
static int result_problems(const ovc_grib_file *f)
{
    int bad = 0, cover = 0;
    bad += f->field_count < 1 || f->field_count > OVC_GRIB_MAX_FIELDS;
    bad += f->geometry_count < 1 || f->geometry_count > OVC_GRIB_MAX_GEOMETRIES;
    for (int g = 0; g < f->geometry_count && g < OVC_GRIB_MAX_GEOMETRIES; g++) {
        const ovc_grib_geometry *geo = &f->geometries[g];
        bad += geo->count < 1 || geo->count > OVC_GRIB_MAX_POINTS;
        if (geo->grid == OVC_GRIB_REGULAR_LL)
            bad += geo->ni * geo->nj != geo->count || !(geo->dlon_deg > 0) || geo->lat_deg != NULL;
        else
            bad += !geo->lat_deg || !geo->lon_deg;
    }
    for (int i = 0; i < f->field_count && i < OVC_GRIB_MAX_FIELDS; i++) {
        const ovc_grib_field *x = &f->fields[i];
        if (x->geometry < 0 || x->geometry >= f->geometry_count || !x->values) {
            bad++;
            continue;
        }
        cover += x->quantity == OVC_GRIB_COVER;
        const ovc_grib_geometry *geo = &f->geometries[x->geometry];
        for (long k = 0; k < geo->count; k++)
            if (!value_allowed(x->quantity, x->values[k])) {
                bad++;
                break;
            }
    }
    return bad + (cover == 0);
}

static long nan_count(const ovc_grib_field *x, long count)
{
    long n = 0;
    for (long k = 0; k < count; k++)
        n += isnan(x->values[k]);
    return n;
}

/* ---- stderr ---------------------------------------------------------------------------- */

/* Sends file descriptor 2 into a scratch file, to prove the reader (ecCodes included) writes
 * nothing there. */
typedef struct stderr_capture {
    int saved;
    char path[300];
} stderr_capture;

static void stderr_capture_begin(stderr_capture *c, const char *tag)
{
    temp_path(c->path, sizeof c->path, tag);
    fflush(stderr);
    c->saved = dup(2);
    int fd = open(c->path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        dup2(fd, 2);
        close(fd);
    }
}

/* The bytes written to stderr meanwhile. */
static long stderr_capture_end(stderr_capture *c)
{
    fflush(stderr);
    if (c->saved >= 0) {
        dup2(c->saved, 2);
        close(c->saved);
    }
    struct stat st;
    long n = stat(c->path, &st) == 0 ? (long)st.st_size : -1;
    if (n > 0) {
        size_t size = 0;
        unsigned char *b = read_bytes(c->path, &size);
        printf("stderr received %ld bytes: %.300s\n", n, b ? (const char *)b : "");
        free(b);
    }
    remove(c->path);
    return n;
}

/* ---- places ---------------------------------------------------------------------------- */

typedef struct place {
    const char *name;
    double lat, lon;
} place;

/* On the 2.5 degree GFS grid, so each is a grid point; high latitudes, both sides of the
 * antimeridian and the line itself. */
static const place places[20] = {
    {"North Pole", 90.0, 0.0},
    {"Svalbard", 77.5, 15.0},
    {"Greenland summit", 72.5, -37.5},
    {"Reykjavik", 65.0, -22.5},
    {"London", 52.5, 0.0},
    {"Moscow", 55.0, 37.5},
    {"Chukotka (W of 180)", 65.0, 177.5},
    {"Bering Str. (E of 180)", 65.0, -167.5},
    {"Anchorage", 60.0, -150.0},
    {"Tokyo", 35.0, 140.0},
    {"Honolulu", 20.0, -157.5},
    {"Fiji (W of 180)", -17.5, 177.5},
    {"Samoa (E of 180)", -15.0, -172.5},
    {"Equator at 180", 0.0, 180.0},
    {"Nairobi", -2.5, 37.5},
    {"Rio de Janeiro", -22.5, -42.5},
    {"Cape Town", -35.0, 17.5},
    {"Tierra del Fuego", -55.0, -67.5},
    {"McMurdo", -77.5, 167.5},
    {"South Pole", -90.0, 0.0},
};

/* Degrees apart on the circle. */
static double lon_apart(double a, double b)
{
    return fabs(remainder(a - b, 360.0));
}

/* The normalised index of a regular geometry's point at (lat, lon); -1 off the grid. */
static long regular_index(const ovc_grib_geometry *g, double lat, double lon)
{
    double r = (lat - g->lat_first_deg) / g->dlat_deg;
    double c = fmod(fmod(lon - g->lon_first_deg, 360.0) + 360.0, 360.0) / g->dlon_deg;
    long ri = lround(r), ci = lround(c) % g->ni;
    if (ri < 0 || ri >= g->nj || fabs(r - (double)ri) > 1e-6)
        return -1;
    return ri * g->ni + ci;
}

/* ---- GFS: regular lat/lon, GRIB2 --------------------------------------------------------- */

static void test_gfs_fields_and_geometry(void)
{
    char path[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", path, sizeof path))
        return;
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(path, &a, &f, &msg), OVERCAST_OK);
    printf("gfs: %s\n", msg.text);
    CHECK_EQ_INT(f.messages, 307);

    static const struct {
        ovc_grib_quantity q;
        ovc_grib_level level;
        const char *short_name;
    } want[] = {
        {OVC_GRIB_COVER, OVC_GRIB_LOW_LAYER, "tcc"},
        {OVC_GRIB_COVER, OVC_GRIB_MIDDLE_LAYER, "tcc"},
        {OVC_GRIB_COVER, OVC_GRIB_HIGH_LAYER, "tcc"},
        {OVC_GRIB_COVER, OVC_GRIB_CONVECTIVE_LAYER, "tcc"},
        {OVC_GRIB_COVER, OVC_GRIB_BOUNDARY_LAYER, "tcc"},
        {OVC_GRIB_COVER, OVC_GRIB_TOTAL, "tcc"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_LOW_BOTTOM, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_LOW_TOP, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_MIDDLE_BOTTOM, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_MIDDLE_TOP, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_HIGH_BOTTOM, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_HIGH_TOP, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_CONVECTIVE_BOTTOM, "pres"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_CONVECTIVE_TOP, "pres"},
        {OVC_GRIB_TEMPERATURE, OVC_GRIB_LOW_TOP, "t"},
        {OVC_GRIB_TEMPERATURE, OVC_GRIB_MIDDLE_TOP, "t"},
        {OVC_GRIB_TEMPERATURE, OVC_GRIB_HIGH_TOP, "t"},
        {OVC_GRIB_CAPE, OVC_GRIB_SURFACE, "cape"},
        {OVC_GRIB_PRESSURE, OVC_GRIB_SURFACE, "sp"},
        {OVC_GRIB_TEMPERATURE, OVC_GRIB_SURFACE, "t"},
        {OVC_GRIB_HEIGHT, OVC_GRIB_SURFACE, "orog"},
    };
    CHECK_EQ_INT(f.field_count, (int)(sizeof want / sizeof want[0]));
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        const ovc_grib_field *x = field(&f, want[i].q, want[i].level);
        char what[160];
        snprintf(what, sizeof what, "GFS has %s on %s", want[i].short_name,
                 ovc_grib_level_name(want[i].level));
        check_report(x != NULL, __FILE__, __LINE__, what);
        if (!x)
            continue;
        CHECK(strcmp(x->short_name, want[i].short_name) == 0);
        CHECK_EQ_INT(x->edition, 2);
        CHECK_EQ_INT(x->geometry, 0);
        CHECK_EQ_INT(x->data_date, 20110110);
        CHECK_EQ_INT(x->data_time, 1200);
        CHECK_EQ_INT(x->forecast_hours, 120);
    }
    CHECK_EQ_INT(result_problems(&f), 0);

    CHECK_EQ_INT(f.geometry_count, 1);
    const ovc_grib_geometry *g = &f.geometries[0];
    CHECK_EQ_INT(g->grid, OVC_GRIB_REGULAR_LL);
    CHECK(strcmp(g->grid_type, "regular_ll") == 0);
    CHECK_EQ_INT(g->ni, 144);
    CHECK_EQ_INT(g->nj, 73);
    CHECK_EQ_INT(g->count, 144 * 73);
    CHECK_NEAR(g->lat_first_deg, 90.0, 1e-9);
    CHECK_NEAR(g->dlat_deg, -2.5, 1e-9);
    CHECK_NEAR(g->lon_first_deg, 0.0, 1e-9);
    CHECK_NEAR(g->dlon_deg, 2.5, 1e-9);
    CHECK(g->global);
    CHECK(g->lat_deg == NULL && g->lon_deg == NULL);

    /* The bitmap: as many NAN as ecCodes counts missing points. */
    codes_handle *h = test_codes_message(path, "pres", "lowCloudBottom");
    const ovc_grib_field *low = field(&f, OVC_GRIB_PRESSURE, OVC_GRIB_LOW_BOTTOM);
    long missing = -1;
    CHECK(h && codes_get_long(h, "numberOfMissing", &missing) == 0);
    if (low)
        CHECK_EQ_INT(nan_count(low, g->count), missing);
    CHECK(missing > 1000);
    if (h)
        codes_handle_delete(h);

    ovc_grib_free(&f, &a);
    CHECK_EQ_INT(c.live_blocks, 0);
    CHECK_EQ_INT(f.field_count, 0);
}

static void test_gfs_points_match_eccodes(void)
{
    char path[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", path, sizeof path))
        return;
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(path, NULL, &f, &msg), OVERCAST_OK);
    const ovc_grib_field *tcc = field(&f, OVC_GRIB_COVER, OVC_GRIB_TOTAL);
    const ovc_grib_field *pres = field(&f, OVC_GRIB_PRESSURE, OVC_GRIB_LOW_BOTTOM);
    codes_handle *htcc = test_codes_message(path, "tcc", "atmosphereSingleLayer");
    codes_handle *hpres = test_codes_message(path, "pres", "lowCloudBottom");
    CHECK(tcc && pres && htcc && hpres);
    if (!tcc || !pres || !htcc || !hpres) {
        if (htcc)
            codes_handle_delete(htcc);
        if (hpres)
            codes_handle_delete(hpres);
        ovc_grib_free(&f, NULL);
        return;
    }
    const ovc_grib_geometry *g = &f.geometries[0];
    int err = 0;
    codes_nearest *ntcc = codes_grib_nearest_new(htcc, &err);
    codes_nearest *npres = codes_grib_nearest_new(hpres, &err);
    CHECK(ntcc && npres);

    /* Same decode: cover to 1e-6 as a fraction, pressure to 1e-6 relative; the values are
     * kept as float (6e-8 relative), ecCodes gives doubles. */
    printf("\nGFS 2.5 deg (regular_ll 144 x 73), at the grid point itself:\n"
           "%-23s %6s %7s %5s | %11s %11s | %11s %11s\n", "place", "lat", "lon", "index",
           "tcc ecCodes", "tcc ours", "pres ecCodes", "pres ours");
    printf("%-23s %6s %7s %5s | %11s %11s | %11s %11s\n", "", "", "", "", "(%, total)",
           "(%)", "(Pa, low base)", "(Pa)");
    int mismatches = 0, compared_points = 0;
    for (int i = 0; i < 20; i++) {
        const place *p = &places[i];
        near_point nt, np;
        bool found = ntcc && npres && eccodes_nearest(ntcc, htcc, p->lat, p->lon, &nt) == 0 &&
                     eccodes_nearest(npres, hpres, p->lat, p->lon, &np) == 0;
        CHECK(found);
        if (!found)
            continue;
        long k = regular_index(g, nt.lat, nt.lon);
        CHECK(k >= 0);
        if (k < 0)
            continue;
        compared_points++;
        /* The point itself (0 km), the same index (the file's order is the normalised one:
         * rows from the north, eastward), the same point for both fields. */
        bool same_place = nt.distance_km < 1e-3 && k == nt.index && np.index == nt.index;
        float ours_tcc = tcc->values[k], ours_pres = pres->values[k];
        bool pres_missing = np.value == 9999.0;   /* ecCodes' missingValue */
        bool ok = same_place && fabs((double)ours_tcc - nt.value / 100.0) <= 1e-6 &&
                  (pres_missing ? isnan(ours_pres)
                                : fabs((double)ours_pres - np.value) <= 1e-6 * np.value);
        mismatches += !ok;
        char pe[16], po[16];
        snprintf(pe, sizeof pe, pres_missing ? "missing" : "%.1f", np.value);
        snprintf(po, sizeof po, isnan(ours_pres) ? "NAN" : "%.1f", (double)ours_pres);
        printf("%-23s %6.1f %7.1f %5d | %11.4f %11.4f | %11s %11s%s\n", p->name, nt.lat, nt.lon,
               nt.index, nt.value, 100.0 * (double)ours_tcc, pe, po, ok ? "" : "  <-- differs");
    }
    CHECK_EQ_INT(compared_points, 20);
    CHECK_EQ_INT(mismatches, 0);
    if (ntcc)
        codes_grib_nearest_delete(ntcc);
    if (npres)
        codes_grib_nearest_delete(npres);
    codes_handle_delete(htcc);
    codes_handle_delete(hpres);
    ovc_grib_free(&f, NULL);
}

/* ---- ECMWF TIGGE: reduced Gaussian ------------------------------------------------------- */

static void test_tigge_points_match_eccodes(void)
{
    char path[300];
    if (!example("ecmwf_tigge.grb", path, sizeof path))
        return;
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(path, &a, &f, &msg), OVERCAST_OK);
    printf("\ntigge: %s\n", msg.text);
    CHECK_EQ_INT(f.messages, 25);
    const ovc_grib_field *tcc = field(&f, OVC_GRIB_COVER, OVC_GRIB_TOTAL);
    CHECK(tcc != NULL);
    CHECK(field(&f, OVC_GRIB_CAPE, OVC_GRIB_TOTAL) != NULL);
    CHECK_EQ_INT(result_problems(&f), 0);
    codes_handle *h = test_codes_message(path, "tcc", "entireAtmosphere");
    CHECK(h != NULL);
    if (!tcc || !h) {
        if (h)
            codes_handle_delete(h);
        ovc_grib_free(&f, &a);
        return;
    }
    const ovc_grib_geometry *g = &f.geometries[tcc->geometry];
    CHECK_EQ_INT(g->grid, OVC_GRIB_POINTS);
    CHECK(strcmp(g->grid_type, "reduced_gg") == 0);
    CHECK_EQ_INT(g->count, 213988);
    CHECK(g->lat_deg && g->lon_deg);
    CHECK_EQ_INT(tcc->data_date, 20070505);
    CHECK_EQ_INT(tcc->forecast_hours, 120);

    /* Compared at the point ecCodes names (index k, its own latitude and longitude).
     * ecCodes finds nothing poleward of the outermost Gaussian row (89.66 degrees for N200:
     * "out of the grid area"), so the poles are asked at 89.6. */
    int err = 0;
    codes_nearest *nh = codes_grib_nearest_new(h, &err);
    CHECK(nh != NULL);
    printf("\nECMWF TIGGE (reduced_gg N200, 213988 points), tcc entireAtmosphere, at the point "
           "ecCodes finds nearest:\n%-23s %6s %7s | %8s %8s %6s %6s | %9s %9s %9s\n", "place",
           "lat", "lon", "pt lat", "pt lon", "index", "km", "ecCodes %", "ours %", "diff");
    int mismatches = 0, compared_points = 0;
    for (int i = 0; i < 20; i++) {
        const place *p = &places[i];
        double lat = fmax(-89.6, fmin(89.6, p->lat));
        near_point n;
        bool found = nh && eccodes_nearest(nh, h, lat, p->lon, &n) == 0;
        CHECK(found);
        if (!found || n.index < 0 || n.index >= g->count)
            continue;
        compared_points++;
        long k = n.index;
        double ours = (double)tcc->values[k];
        double diff = ours - n.value / 100.0;
        bool ok = fabs(diff) <= 1e-6 && fabs(g->lat_deg[k] - n.lat) <= 1e-6 &&
                  lon_apart(g->lon_deg[k], n.lon) <= 1e-6;
        mismatches += !ok;
        printf("%-23s %6.1f %7.1f | %8.3f %8.3f %6ld %6.1f | %9.4f %9.4f %9.1e%s\n", p->name,
               lat, p->lon, n.lat, n.lon, k, n.distance_km, n.value, 100.0 * ours, diff,
               ok ? "" : "  <-- differs");
    }
    CHECK_EQ_INT(compared_points, 20);
    CHECK_EQ_INT(mismatches, 0);
    if (nh)
        codes_grib_nearest_delete(nh);
    codes_handle_delete(h);
    ovc_grib_free(&f, &a);
    CHECK_EQ_INT(c.live_blocks, 0);
}

/* ---- Lambert conformal, polar stereographic ---------------------------------------------- */

/* A message of a real file on its own grid, turned into total cloud cover (0/6/1) with a
 * known pattern of values (0..100 %), written to `out`. */
static bool make_cover_message(const char *src, const char *short_name, const char *level,
                               const char *out, long *count)
{
    codes_handle *h = test_codes_message(src, short_name, level);
    if (!h)
        return false;
    size_t n = 0;
    bool ok = codes_get_size(h, "values", &n) == 0 && n > 0;
    double *v = malloc((n ? n : 1) * sizeof(double));
    for (size_t k = 0; ok && k < n; k++)
        v[k] = (double)((k * 37) % 101);
    ok = ok && codes_set_long(h, "parameterCategory", 6) == 0 &&
         codes_set_long(h, "parameterNumber", 1) == 0 &&
         codes_set_double_array(h, "values", v, n) == 0;
    free(v);
    unsigned char *bytes = NULL;
    size_t size = 0;
    if (ok)
        append_message(h, &bytes, &size);
    ok = ok && size > 0 && write_bytes(out, bytes, size);
    free(bytes);
    codes_handle_delete(h);
    *count = (long)n;
    return ok;
}

/* Geolocation of a derived file as POINTS, against codes_grib_nearest_find at 12 of its own
 * points spread through the grid. */
static void check_points_file(const char *label, const char *path, const char *grid_type,
                              long count)
{
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(path, &a, &f, &msg), OVERCAST_OK);
    printf("%s: %s\n", label, msg.text);
    const ovc_grib_field *tcc = field(&f, OVC_GRIB_COVER, OVC_GRIB_TOTAL);
    CHECK(tcc != NULL);
    codes_handle *h = NULL;
    FILE *fp = fopen(path, "rb");
    int err = 0;
    if (fp) {
        h = codes_handle_new_from_file(NULL, fp, PRODUCT_GRIB, &err);
        fclose(fp);
    }
    CHECK(h != NULL);
    if (tcc && h) {
        const ovc_grib_geometry *g = &f.geometries[tcc->geometry];
        CHECK_EQ_INT(g->grid, OVC_GRIB_POINTS);
        CHECK(strcmp(g->grid_type, grid_type) == 0);
        CHECK_EQ_INT(g->count, count);
        printf("%-8s %6s | %9s %9s | %9s %9s %7s | %7s %7s\n", "", "index", "our lat",
               "our lon", "ecc lat", "ecc lon", "ecc km", "ecc %", "ours %");
        int bad = 0;
        codes_nearest *nh = codes_grib_nearest_new(h, &err);
        for (int i = 0; i < 12 && g->count > 0 && nh; i++) {
            long k = (long)(((double)i + 0.37) / 12.0 * (double)(g->count - 1));
            near_point n;
            if (eccodes_nearest(nh, h, g->lat_deg[k], g->lon_deg[k], &n) != 0) {
                bad++;
                continue;
            }
            bool ok = n.index == k && n.distance_km < 1e-3 &&
                      fabs(g->lat_deg[k] - n.lat) <= 1e-6 &&
                      lon_apart(g->lon_deg[k], n.lon) <= 1e-6 &&
                      fabs((double)tcc->values[k] - n.value / 100.0) <= 1e-6;
            bad += !ok;
            printf("%-8s %6ld | %9.4f %9.4f | %9.4f %9.4f %7.3f | %7.2f %7.2f%s\n", label, k,
                   g->lat_deg[k], g->lon_deg[k], n.lat, n.lon, n.distance_km, n.value,
                   100.0 * (double)tcc->values[k], ok ? "" : "  <-- differs");
        }
        CHECK(nh != NULL);
        if (nh)
            codes_grib_nearest_delete(nh);
        CHECK_EQ_INT(bad, 0);
    }
    if (h)
        codes_handle_delete(h);
    ovc_grib_free(&f, &a);
    CHECK_EQ_INT(c.live_blocks, 0);
}

static void test_lambert_and_polar_stereographic_as_points(void)
{
    char eta[300], safrica[300], out[300];
    if (!example("eta.grb", eta, sizeof eta) || !example("safrica.grib2", safrica, sizeof safrica))
        return;

    /* The real files: Eta's cloud base and top fields hold impossible values (pressures of
     * -68000 Pa, temperatures of -597 K: no bitmap, fill values as data), southern Africa's
     * no cloud field at all. */
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(eta, NULL, &f, &msg), OVERCAST_FORMAT_ERROR);
    printf("\neta.grb: %s\n", msg.text);
    CHECK_CONTAINS(msg.text, "cloudBase");
    CHECK_CONTAINS(msg.text, "outside 100..110000 Pa");
    CHECK_EQ_INT(f.field_count, 0);
    CHECK_EQ_INT(ovc_grib_read(safrica, NULL, &f, &msg), OVERCAST_FORMAT_ERROR);
    printf("safrica.grib2: %s\n", msg.text);
    CHECK_CONTAINS(msg.text, "no cloud cover field");

    long count = 0;
    temp_path(out, sizeof out, "lambert.grib2");
    CHECK(make_cover_message(eta, "cape", "surface", out, &count));
    check_points_file("lambert", out, "lambert", count);
    remove(out);
    temp_path(out, sizeof out, "polar.grib2");
    CHECK(make_cover_message(safrica, "prate", "surface", out, &count));
    check_points_file("polar", out, "polar_stereographic", count);
    remove(out);
}

static void test_files_without_cloud_cover(void)
{
    const char *names[] = {"regular_latlon_surface.grib2", "rotated_ll.grib1"};
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    for (int i = 0; i < 2; i++) {
        char path[300];
        if (!example(names[i], path, sizeof path))
            continue;
        ovc_grib_file f;
        overcast_message msg = {{0}};
        CHECK_EQ_INT(ovc_grib_read(path, &a, &f, &msg), OVERCAST_FORMAT_ERROR);
        printf("%s: %s\n", names[i], msg.text);
        CHECK_CONTAINS(msg.text, "a GRIB file with no cloud cover field");
        CHECK_EQ_INT(f.field_count, 0);
        CHECK_EQ_INT(c.live_blocks, 0);
    }
}

/* ---- GRIB1 ------------------------------------------------------------------------------ */

/* regular_latlon_surface.grib1 (ECMWF, table 128, 2 m temperature) re-coded as cloud cover:
 * ECMWF's table-128 tcc on the surface in (0 - 1), and NCEP's WMO-table tcc on its low cloud
 * layer (level type 214, which ecCodes leaves unnamed in GRIB1) in %. */
static void test_grib1_cover(void)
{
    char src[300], out[300];
    if (!example("regular_latlon_surface.grib1", src, sizeof src))
        return;
    for (int variant = 0; variant < 2; variant++) {
        codes_handle *h = test_codes_message(src, "2t", "surface");
        CHECK(h != NULL);
        if (!h)
            return;
        size_t n = 0;
        CHECK(codes_get_size(h, "values", &n) == 0 && n > 10);
        double *v = malloc((n ? n : 1) * sizeof(double));
        double full = variant == 0 ? 1.0 : 100.0;
        for (size_t k = 0; k < n; k++)
            v[k] = full * (double)((k * 13) % 21) / 20.0;
        bool ok;
        if (variant == 0)
            ok = codes_set_long(h, "indicatorOfParameter", 164) == 0;
        else
            ok = codes_set_long(h, "centre", 7) == 0 &&
                 codes_set_long(h, "table2Version", 2) == 0 &&
                 codes_set_long(h, "indicatorOfParameter", 71) == 0 &&
                 codes_set_long(h, "indicatorOfTypeOfLevel", 214) == 0;
        ok = ok && codes_set_double_array(h, "values", v, n) == 0;
        CHECK(ok);
        char level[64] = "";
        size_t len = sizeof level;
        codes_get_string(h, "typeOfLevel", level, &len);
        unsigned char *bytes = NULL;
        size_t size = 0;
        append_message(h, &bytes, &size);
        codes_handle_delete(h);
        temp_path(out, sizeof out, variant ? "ncep.grib1" : "ecmwf.grib1");
        CHECK(size > 0 && write_bytes(out, bytes, size));

        counting_allocator c = {0, 0, 0};
        overcast_allocator a = counting_hooks(&c);
        ovc_grib_file f;
        overcast_message msg = {{0}};
        CHECK_EQ_INT(ovc_grib_read(out, &a, &f, &msg), OVERCAST_OK);
        printf("grib1 %s (ecCodes typeOfLevel '%s'): %s\n", variant ? "NCEP" : "ECMWF", level,
               msg.text);
        const ovc_grib_field *x =
            field(&f, OVC_GRIB_COVER, variant ? OVC_GRIB_LOW_LAYER : OVC_GRIB_TOTAL);
        CHECK(x != NULL);
        if (x) {
            CHECK_EQ_INT(x->edition, 1);
            const ovc_grib_geometry *g = &f.geometries[x->geometry];
            CHECK_EQ_INT(g->grid, OVC_GRIB_REGULAR_LL);
            CHECK_EQ_INT(g->count, (long)n);
            /* GRIB1 packs to the precision ecCodes chose when setting the values. */
            double worst = 0.0;
            for (size_t k = 0; k < n && g->count == (long)n; k++)
                worst = fmax(worst, fabs((double)x->values[k] - v[k] / full));
            CHECK_NEAR(worst, 0.0, 1e-3);
        }
        ovc_grib_free(&f, &a);
        CHECK_EQ_INT(c.live_blocks, 0);
        free(v);
        free(bytes);
        remove(out);
    }
}

/* ---- ranges and duplicates --------------------------------------------------------------- */

/* GFS's low cloud cover with one value (of point 5000) replaced, as bytes. */
static unsigned char *gfs_cover_with(double value, size_t *size)
{
    char path[300];
    *size = 0;
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", path, sizeof path))
        return NULL;
    codes_handle *h = test_codes_message(path, "tcc", "lowCloudLayer");
    if (!h)
        return NULL;
    size_t n = 0;
    codes_get_size(h, "values", &n);
    double *v = malloc((n ? n : 1) * sizeof(double));
    codes_get_double_array(h, "values", v, &n);
    if (n > 5000)
        v[5000] = value;
    /* Simple packing at 16 bits, so the value survives packing to within 0.01 %. */
    size_t len = strlen("grid_simple");
    codes_set_string(h, "packingType", "grid_simple", &len);
    codes_set_long(h, "bitsPerValue", 16);
    codes_set_double_array(h, "values", v, n);
    free(v);
    unsigned char *bytes = NULL;
    append_message(h, &bytes, size);
    codes_handle_delete(h);
    return bytes;
}

static void test_out_of_range_values_fail_the_file(void)
{
    /* 150 % is no cover; 100.4 % is packing noise (within 0.5 %) and becomes 1. */
    size_t size = 0;
    unsigned char *bad = gfs_cover_with(150.0, &size);
    CHECK(bad != NULL);
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read_memory(bad, size, &a, &f, &msg), OVERCAST_FORMAT_ERROR);
    printf("cover 150 %%: %s\n", msg.text);
    CHECK_CONTAINS(msg.text, "message 1");
    CHECK_CONTAINS(msg.text, "outside 0..1");
    CHECK_EQ_INT(c.live_blocks, 0);
    free(bad);

    unsigned char *edge = gfs_cover_with(100.4, &size);
    CHECK(edge != NULL);
    CHECK_EQ_INT(ovc_grib_read_memory(edge, size, &a, &f, &msg), OVERCAST_OK);
    const ovc_grib_field *x = field(&f, OVC_GRIB_COVER, OVC_GRIB_LOW_LAYER);
    CHECK(x != NULL);
    if (x)
        CHECK_NEAR(x->values[5000], 1.0, 0.0);
    ovc_grib_free(&f, &a);
    CHECK_EQ_INT(c.live_blocks, 0);
    free(edge);

    /* A pressure below 100 Pa in a cloud base field. */
    char path[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", path, sizeof path))
        return;
    codes_handle *h = test_codes_message(path, "pres", "lowCloudBottom");
    unsigned char *bytes = gfs_cover_with(50.0, &size);
    if (h) {
        size_t n = 0;
        codes_get_size(h, "values", &n);
        double *v = malloc((n ? n : 1) * sizeof(double));
        codes_set_double(h, "missingValue", 9999.0);
        codes_get_double_array(h, "values", v, &n);
        for (size_t k = 0; k < n; k++)
            if (v[k] != 9999.0) {
                v[k] = 50.0;
                break;
            }
        codes_set_double_array(h, "values", v, n);
        free(v);
        append_message(h, &bytes, &size);
        codes_handle_delete(h);
    }
    CHECK_EQ_INT(ovc_grib_read_memory(bytes, size, &a, &f, &msg), OVERCAST_FORMAT_ERROR);
    printf("pressure 50 Pa: %s\n", msg.text);
    CHECK_CONTAINS(msg.text, "message 2");
    CHECK_CONTAINS(msg.text, "lowCloudBottom");
    CHECK_CONTAINS(msg.text, "outside 100..110000 Pa");
    CHECK_EQ_INT(c.live_blocks, 0);
    free(bytes);
}

static void test_duplicates_keep_the_first(void)
{
    size_t n1 = 0, n2 = 0;
    unsigned char *first = gfs_cover_with(10.0, &n1);
    unsigned char *second = gfs_cover_with(90.0, &n2);
    CHECK(first && second);
    if (!first || !second) {
        free(first);
        free(second);
        return;
    }
    unsigned char *both = malloc(n1 + n2);
    memcpy(both, first, n1);
    memcpy(both + n1, second, n2);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read_memory(both, n1 + n2, NULL, &f, &msg), OVERCAST_OK);
    printf("duplicates: %s\n", msg.text);
    CHECK_EQ_INT(f.messages, 2);
    CHECK_EQ_INT(f.field_count, 1);
    CHECK_CONTAINS(msg.text, "message 2: tcc on lowCloudLayer again (message 1's kept)");
    if (f.field_count == 1)
        CHECK_NEAR(f.fields[0].values[5000], 0.10, 1e-6);
    ovc_grib_free(&f, NULL);
    free(both);
    free(first);
    free(second);
}

/* ---- multi-field messages --------------------------------------------------------------- */

/* The sections of a single-field GRIB2 message: where each starts, and its length. */
static void grib2_sections(const unsigned char *b, size_t n, size_t at[8], size_t len[8])
{
    memset(at, 0, 8 * sizeof at[0]);
    memset(len, 0, 8 * sizeof len[0]);
    for (size_t off = 16; off + 5 <= n - 4;) {
        size_t l = (size_t)b[off] << 24 | (size_t)b[off + 1] << 16 | (size_t)b[off + 2] << 8 |
                   b[off + 3];
        int num = b[off + 4];
        if (l < 5 || num < 1 || num > 7)
            break;
        at[num] = off;
        len[num] = l;
        off += l;
    }
}

static void append(unsigned char *out, size_t *n, const unsigned char *from, size_t len)
{
    memcpy(out + *n, from, len);
    *n += len;
}

/* GFS's low cloud cover and low cloud base pressure as the first two fields of one message
 * (sharing its grid section), and the pressure again as a third whose bitmap is "the one
 * before" (indicator 254): three fields, the third a duplicate of the second. */
static void test_multi_field_message(void)
{
    char gfs[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", gfs, sizeof gfs))
        return;
    unsigned char *tcc = NULL, *pres = NULL;
    size_t ntcc = 0, npres = 0;
    codes_handle *h = test_codes_message(gfs, "tcc", "lowCloudLayer");
    if (h) {
        append_message(h, &tcc, &ntcc);
        codes_handle_delete(h);
    }
    h = test_codes_message(gfs, "pres", "lowCloudBottom");
    if (h) {
        append_message(h, &pres, &npres);
        codes_handle_delete(h);
    }
    CHECK(tcc && pres);
    if (!tcc || !pres) {
        free(tcc);
        free(pres);
        return;
    }
    size_t ta[8], tl[8], pa[8], pl[8];
    grib2_sections(tcc, ntcc, ta, tl);
    grib2_sections(pres, npres, pa, pl);
    unsigned char *m = malloc(ntcc + 2 * npres);
    size_t n = 0;
    append(m, &n, tcc, 16);
    for (int i = 1; i <= 7; i++)
        append(m, &n, tcc + ta[i], tl[i]);
    for (int i = 4; i <= 7; i++)
        append(m, &n, pres + pa[i], pl[i]);
    static const unsigned char previous_bitmap[6] = {0, 0, 0, 6, 6, 254};
    append(m, &n, pres + pa[4], pl[4]);
    append(m, &n, pres + pa[5], pl[5]);
    append(m, &n, previous_bitmap, 6);
    append(m, &n, pres + pa[7], pl[7]);
    append(m, &n, (const unsigned char *)"7777", 4);
    for (int i = 0; i < 8; i++)
        m[8 + i] = (unsigned char)((uint64_t)n >> (56 - 8 * i));

    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f, one;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read_memory(m, n, &a, &f, &msg), OVERCAST_OK);
    printf("multi-field: %s\n", msg.text);
    CHECK_EQ_INT(f.messages, 1);
    CHECK_EQ_INT(f.field_count, 2);
    CHECK_CONTAINS(msg.text, "message 1 field 3: pres on lowCloudBottom again");
    CHECK_EQ_INT(ovc_grib_read_memory(pres, npres, NULL, &one, &msg), OVERCAST_FORMAT_ERROR);
    const ovc_grib_field *x = field(&f, OVC_GRIB_PRESSURE, OVC_GRIB_LOW_BOTTOM);
    CHECK(x != NULL);
    if (x) {
        /* The same values as the message read alone (with a cover field to make it a file). */
        unsigned char *both = malloc(ntcc + npres);
        memcpy(both, tcc, ntcc);
        memcpy(both + ntcc, pres, npres);
        CHECK_EQ_INT(ovc_grib_read_memory(both, ntcc + npres, NULL, &one, &msg), OVERCAST_OK);
        const ovc_grib_field *y = field(&one, OVC_GRIB_PRESSURE, OVC_GRIB_LOW_BOTTOM);
        long differ = 0;
        for (long k = 0; y && k < f.geometries[0].count; k++)
            differ += !(x->values[k] == y->values[k] ||
                        (isnan(x->values[k]) && isnan(y->values[k])));
        CHECK(y != NULL);
        CHECK_EQ_INT(differ, 0);
        ovc_grib_free(&one, NULL);
        free(both);
    }
    ovc_grib_free(&f, &a);
    CHECK_EQ_INT(c.live_blocks, 0);

    /* A bitmap of "the one before" with none before is corrupt. */
    size_t n2 = 0;
    append(m, &n2, tcc, 16);
    for (int i = 1; i <= 5; i++)
        append(m, &n2, tcc + ta[i], tl[i]);
    append(m, &n2, previous_bitmap, 6);
    append(m, &n2, tcc + ta[7], tl[7]);
    for (int i = 4; i <= 7; i++)
        append(m, &n2, pres + pa[i], pl[i]);
    append(m, &n2, (const unsigned char *)"7777", 4);
    for (int i = 0; i < 8; i++)
        m[8 + i] = (unsigned char)((uint64_t)n2 >> (56 - 8 * i));
    CHECK_EQ_INT(ovc_grib_read_memory(m, n2, &a, &f, &msg), OVERCAST_FORMAT_ERROR);
    printf("multi-field, no earlier bitmap: %s\n", msg.text);
    CHECK_CONTAINS(msg.text, "message 1 field 1");
    CHECK_EQ_INT(c.live_blocks, 0);
    free(m);
    free(tcc);
    free(pres);
}

/* ---- what ecCodes does not survive -------------------------------------------------------- */

/* The bytes of a message of `path` (shortName, typeOfLevel; NULL: the first), re-coded as
 * cover in `packing` (NULL: as it is) when `recode`. */
static unsigned char *message_bytes(const char *path, const char *short_name, const char *level,
                                    bool recode, const char *packing, size_t *size)
{
    *size = 0;
    codes_handle *h = test_codes_message(path, short_name, level);
    if (!h)
        return NULL;
    if (recode) {
        long edition = 0;
        codes_get_long(h, "edition", &edition);
        if (packing) {
            size_t len = strlen(packing);
            codes_set_string(h, "packingType", packing, &len);
        }
        size_t n = 0;
        codes_get_size(h, "values", &n);
        double *v = malloc((n ? n : 1) * sizeof(double));
        for (size_t k = 0; k < n; k++)
            v[k] = (double)((k * 37) % 101) * (edition == 2 ? 1.0 : 0.01);
        if (edition == 2) {
            size_t len = strlen("entireAtmosphere");
            codes_set_long(h, "discipline", 0);
            codes_set_long(h, "parameterCategory", 6);
            codes_set_long(h, "parameterNumber", 1);
            codes_set_string(h, "typeOfLevel", "entireAtmosphere", &len);
        } else {
            codes_set_long(h, "indicatorOfParameter", 164);
        }
        codes_set_double_array(h, "values", v, n);
        free(v);
    }
    unsigned char *bytes = NULL;
    append_message(h, &bytes, size);
    codes_handle_delete(h);
    return bytes;
}

/* Where section `num` of a single-field GRIB2 message starts (0 if absent). */
static size_t grib2_section(const unsigned char *b, size_t n, int num)
{
    size_t at[8], len[8];
    grib2_sections(b, n, at, len);
    return at[num];
}

static void put32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (24 - 8 * i));
}

static uint32_t get32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* PNG's chunk CRC (CRC-32, reflected 0xEDB88320), to build a PNG that is corrupt only in what
 * it says, as a crafted file would be. */
static uint32_t crc32_png(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++)
            c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    return ~c;
}

/* Each input here crashed, aborted, overflowed or leaked inside ecCodes 2.28 when the
 * fuzzer (scripts/fuzz-loaders) found it (grib.c's header comment tells what happened);
 * rebuilt from the real files, each must now fail as a FORMAT_ERROR naming its cause, with
 * nothing left allocated and nothing on stderr, or (a local section, a unit of time) read
 * as if it were not there. */
static void test_inputs_eccodes_does_not_survive(void)
{
    char gfs[300], g1[300], eta[300], sample[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", gfs, sizeof gfs) ||
        !example("regular_latlon_surface.grib1", g1, sizeof g1) ||
        !example("eta.grb", eta, sizeof eta))
        return;
    snprintf(sample, sizeof sample, "/usr/share/eccodes/samples/reduced_gg_pl_32_grib2.tmpl");
    typedef struct bad_input {
        const char *what, *expect;  /* expect NULL: read */
        unsigned char *b;
        size_t n;
    } bad_input;
    bad_input cases[10];
    memset(cases, 0, sizeof cases);
    size_t n = 0, at;
    unsigned char *b;

    /* Complex packing: 596 groups made 131156 (one byte): reads past the message. */
    b = message_bytes(gfs, "tcc", "convectiveCloudLayer", false, NULL, &n);
    if (b && (at = grib2_section(b, n, 5)) > 0)
        put32(b + at + 31, get32(b + at + 31) | 0x20000);
    cases[0] = (bad_input){"complex packing, groups", "10512 values in 131668 groups", b, n};
    /* Complex packing: the last group 5 -> 2097157 values long (one bit): Assert, overflow. */
    b = message_bytes(gfs, "pres", "lowCloudBottom", false, NULL, &n);
    if (b && (at = grib2_section(b, n, 5)) > 0)
        put32(b + at + 42, get32(b + at + 42) | 0x200000);
    cases[1] = (bad_input){"complex packing, last group", "groups hold", b, n};
    /* JPEG 2000: an image 40 columns wider than the values: ecCodes writes past them. */
    b = message_bytes(gfs, "tcc", "lowCloudLayer", true, "grid_jpeg", &n);
    if (b && (at = grib2_section(b, n, 7)) > 0)
        put32(b + at + 5 + 8, get32(b + at + 5 + 8) + 40);
    cases[2] = (bad_input){"JPEG 2000 image size", "JPEG 2000 image has", b, n};
    /* PNG: an image one column wider (IHDR width, its CRC made right): ecCodes writes past
     * the values. */
    b = message_bytes(gfs, "tcc", "lowCloudLayer", true, "grid_png", &n);
    if (b && (at = grib2_section(b, n, 7)) > 0) {
        unsigned char *ihdr = b + at + 5 + 12;  /* "IHDR", 13 bytes of header, CRC */
        put32(ihdr + 4, get32(ihdr + 4) + 1);
        put32(ihdr + 17, crc32_png(ihdr, 17));
    }
    cases[3] = (bad_input){"PNG image size", "PNG image is", b, n};
    /* A reduced Gaussian row of no points: Assert(bottom != 0), abort. (A row of one point
     * trips Assert(Ni_globe > 1) the same way.) */
    b = message_bytes(sample, NULL, NULL, true, NULL, &n);
    if (b && (at = grib2_section(b, n, 4)) > 0) {
        b[at - 1] = 0;                      /* the last row length, at the end of section 3 */
        b[at - 2] = 0;
    }
    cases[4] = (bad_input){"reduced Gaussian row of 0 points", "row of fewer than 2 points", b,
                           n};
    /* GRIB1: the vertical coordinates' location 255 -> 254: "Invalid size", a leak. */
    b = message_bytes(g1, NULL, NULL, true, NULL, &n);
    if (b && n > 64)
        b[8 + 52 + 4] = 254;                /* GDS octet 5, after the 52-byte PDS */
    cases[5] = (bad_input){"GRIB1 list location", "vertical coordinates", b, n};
    /* GRIB1: ECMWF local definition 1 -> 2 (PDS octet 41): "Invalid size", a leak. Read. */
    b = message_bytes(g1, NULL, NULL, true, NULL, &n);
    if (b && n > 64)
        b[8 + 40] = 2;
    cases[6] = (bad_input){"GRIB1 local definition", NULL, b, n};
    /* The forecast time's unit 1 -> 243 (section 4 octet 18): ecCodes' endStep divides by
     * the unit's length, 0: SIGFPE. Read, its hours unknown (-1). */
    b = message_bytes(gfs, "tcc", "lowCloudLayer", false, NULL, &n);
    if (b && (at = grib2_section(b, n, 4)) > 0)
        b[at + 17] = 243;
    cases[7] = (bad_input){"unknown unit of time", NULL, b, n};
    /* A reduced Gaussian grid's basic angle 0 -> 100663296 (section 3 octets 39-42): its
     * last longitude becomes 3.6e10 degrees, of which ecCodes makes a fraction of
     * denominator 0: Assert(bottom != 0), abort. */
    b = message_bytes(sample, NULL, NULL, true, NULL, &n);
    if (b && (at = grib2_section(b, n, 3)) > 0)
        b[at + 38] = 6;
    cases[8] = (bad_input){"Gaussian grid's basic angle", "basic angle 100663296", b, n};
    /* Eta's Lambert grid on an oblate earth of axes 0 (shape of the earth 6 -> 7, one bit):
     * ecCodes' inverse projection fails, and its iterator frees its arrays twice. */
    b = message_bytes(eta, "cape", "surface", true, NULL, &n);
    if (b && (at = grib2_section(b, n, 3)) > 0)
        b[at + 14] = 7;
    cases[9] = (bad_input){"Lambert on an earth of axes 0", "earth (shape 7", b, n};

    stderr_capture cap;
    stderr_capture_begin(&cap, "eccodes_stderr.txt");
    for (int i = 0; i < 10; i++) {
        CHECK(cases[i].b != NULL);
        if (!cases[i].b)
            continue;
        counting_allocator c = {0, 0, 0};
        overcast_allocator a = counting_hooks(&c);
        ovc_grib_file f;
        overcast_message msg = {{0}};
        overcast_status st = ovc_grib_read_memory(cases[i].b, cases[i].n, &a, &f, &msg);
        printf("%-34s -> %d %s\n", cases[i].what, (int)st, msg.text);
        if (cases[i].expect) {
            CHECK_EQ_INT(st, OVERCAST_FORMAT_ERROR);
            CHECK_CONTAINS(msg.text, cases[i].expect);
        } else {
            CHECK_EQ_INT(st, OVERCAST_OK);
            CHECK_EQ_INT(f.field_count, 1);
            if (i == 7)
                CHECK_EQ_INT(f.fields[0].forecast_hours, -1);
            ovc_grib_free(&f, &a);
        }
        CHECK_EQ_INT(c.live_blocks, 0);
        free(cases[i].b);
    }
    CHECK_EQ_INT(stderr_capture_end(&cap), 0);
}

/* ---- bad files --------------------------------------------------------------------------- */

typedef struct outcome {
    int tried, ok, format_errors, other_status, empty_messages, dirty, leaks, bad_results;
} outcome;

/* Reads a bad file (path) or bad bytes (path NULL) and files the outcome: a status with a
 * message, nothing left in *out or allocated on failure, a result within the physical
 * ranges on success. */
static overcast_status try_bad(outcome *o, const char *path, const unsigned char *bytes,
                               size_t size, const char *label, bool show)
{
    counting_allocator c = {0, 0, 0};
    overcast_allocator a = counting_hooks(&c);
    ovc_grib_file f;
    overcast_message msg = {{0}};
    overcast_status st = path ? ovc_grib_read(path, &a, &f, &msg)
                              : ovc_grib_read_memory(bytes, size, &a, &f, &msg);
    o->tried++;
    if (st == OVERCAST_OK) {
        o->ok++;
        int problems = result_problems(&f);
        o->bad_results += problems > 0;
        if (problems)
            printf("%s: read, with %d problems: %s\n", label, problems, msg.text);
        ovc_grib_free(&f, &a);
    } else {
        o->format_errors += st == OVERCAST_FORMAT_ERROR;
        o->other_status += st != OVERCAST_FORMAT_ERROR;
        o->dirty += f.field_count != 0 || f.geometry_count != 0;
    }
    o->empty_messages += !msg.text[0];
    o->leaks += c.live_blocks != 0;
    if (show)
        printf("  %-28s -> %-2d %s\n", label, (int)st, msg.text);
    return st;
}

static void check_outcome(const outcome *o, const char *what)
{
    printf("%s: %d tried, %d read, %d format errors, %d other statuses, %d empty messages, "
           "%d leaks, %d bad results\n", what, o->tried, o->ok, o->format_errors,
           o->other_status, o->empty_messages, o->leaks, o->bad_results);
    CHECK(o->tried > 0);
    CHECK_EQ_INT(o->empty_messages, 0);
    CHECK_EQ_INT(o->dirty, 0);
    CHECK_EQ_INT(o->leaks, 0);
    CHECK_EQ_INT(o->bad_results, 0);
}

/* xorshift64*: the same mutations on every run. */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static size_t rng_below(uint64_t *s, size_t n)
{
    return n ? (size_t)(rng_next(s) % n) : 0;
}

/* The byte ranges of the messages of the GFS file the reader keeps (by ecCodes' names). */
static int kept_messages(const char *path, size_t *at, size_t *len, int max)
{
    FILE *fp = fopen(path, "rb");
    int n = 0, err = 0;
    codes_handle *h;
    while (fp && n < max && (h = codes_handle_new_from_file(NULL, fp, PRODUCT_GRIB, &err))) {
        char name[32] = "", level[64] = "";
        size_t l1 = sizeof name, l2 = sizeof level;
        codes_get_string(h, "shortName", name, &l1);
        codes_get_string(h, "typeOfLevel", level, &l2);
        bool cloud = strstr(level, "Cloud") && (!strcmp(name, "tcc") || !strcmp(name, "pres") ||
                                                !strcmp(name, "t"));
        bool total = !strcmp(name, "tcc") && !strcmp(level, "atmosphereSingleLayer");
        bool surface = !strcmp(level, "surface") && (!strcmp(name, "cape") || !strcmp(name, "sp") ||
                                                     !strcmp(name, "t") || !strcmp(name, "orog"));
        long offset = 0, total_length = 0;
        if ((cloud || total || surface) && codes_get_long(h, "offset", &offset) == 0 &&
            codes_get_long(h, "totalLength", &total_length) == 0) {
            at[n] = (size_t)offset;
            len[n] = (size_t)total_length;
            n++;
        }
        codes_handle_delete(h);
    }
    if (fp)
        fclose(fp);
    return n;
}

static void test_bad_files(void)
{
    char gfs[300], bad[300], png[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", gfs, sizeof gfs))
        return;
    size_t size = 0;
    unsigned char *bytes = read_bytes(gfs, &size);
    CHECK(bytes && size > 100000);
    if (!bytes)
        return;
    temp_path(bad, sizeof bad, "bad.grib2");
    stderr_capture cap;
    stderr_capture_begin(&cap, "stderr.txt");
    outcome named = {0};

    printf("\nbad files (status %d is OVERCAST_FORMAT_ERROR, %d OVERCAST_IO_ERROR):\n",
           (int)OVERCAST_FORMAT_ERROR, (int)OVERCAST_IO_ERROR);
    const size_t cuts[] = {10, 1000, size / 2, size - 1};
    for (int i = 0; i < 4; i++) {
        char label[64];
        snprintf(label, sizeof label, "truncated at %zu", cuts[i]);
        write_bytes(bad, bytes, cuts[i]);
        CHECK_EQ_INT(try_bad(&named, bad, NULL, 0, label, true), OVERCAST_FORMAT_ERROR);
    }
    write_bytes(bad, bytes, 0);
    CHECK_EQ_INT(try_bad(&named, bad, NULL, 0, "empty file", true), OVERCAST_FORMAT_ERROR);
    snprintf(png, sizeof png, "%s/docs/demo.png", test_source_dir());
    size_t png_size = 0;
    unsigned char *png_bytes = read_bytes(png, &png_size);
    CHECK(png_bytes != NULL);
    temp_path(png, sizeof png, "demo_png.grib2");
    write_bytes(png, png_bytes ? png_bytes : (const unsigned char *)"", png_size);
    CHECK_EQ_INT(try_bad(&named, png, NULL, 0, "PNG renamed .grib2", true), OVERCAST_FORMAT_ERROR);
    remove(png);
    free(png_bytes);
    char missing[320];
    temp_path(missing, sizeof missing, "does_not_exist.grib2");
    CHECK_EQ_INT(try_bad(&named, missing, NULL, 0, "missing file", true), OVERCAST_IO_ERROR);
    CHECK_EQ_INT(try_bad(&named, test_tmp_dir(), NULL, 0, "a directory", true),
                 OVERCAST_IO_ERROR);
    check_outcome(&named, "truncated, empty, PNG, missing, directory");
    CHECK_EQ_INT(named.ok, 0);

    /* One flipped bit per copy, at 200 positions: 100 anywhere in the file, 100 in the 21
     * messages the reader keeps. A flip in a message that is not read (winds, humidity...)
     * or in a value that stays physical cannot be seen: GRIB has no checksum. The rest must
     * fail with a message. (In memory: the file path differs only in how bytes arrive, and
     * the truncations above took it.) */
    size_t kept_at[32], kept_len[32];
    int kept = kept_messages(gfs, kept_at, kept_len, 32);
    CHECK_EQ_INT(kept, 21);
    size_t kept_bytes = 0;
    for (int i = 0; i < kept; i++)
        kept_bytes += kept_len[i];
    outcome anywhere = {0}, in_kept = {0};
    uint64_t seed = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 200 && kept_bytes > 0; i++) {
        size_t pos = rng_below(&seed, i < 100 ? size : kept_bytes);
        for (int k = 0; i >= 100 && k < kept; k++) {
            if (pos < kept_len[k]) {
                pos += kept_at[k];
                break;
            }
            pos -= kept_len[k];
        }
        unsigned char bit = (unsigned char)(1u << rng_below(&seed, 8));
        bytes[pos] ^= bit;
        char label[64];
        snprintf(label, sizeof label, "bit %u of byte %zu", (unsigned)bit, pos);
        try_bad(i < 100 ? &anywhere : &in_kept, NULL, bytes, size, label, false);
        bytes[pos] ^= bit;
    }
    check_outcome(&anywhere, "GFS, one bit flipped anywhere (100 copies)");
    check_outcome(&in_kept, "GFS, one bit flipped in a kept message (100 copies)");
    CHECK_EQ_INT(anywhere.other_status + in_kept.other_status, 0);
    CHECK(in_kept.format_errors > 0);
    long noise = stderr_capture_end(&cap);
    CHECK_EQ_INT(noise, 0);
    remove(bad);
    free(bytes);
}

/* ---- mutations (the quick, deterministic twin of scripts/fuzz-loaders) ------------------ */

/* Where the length fields of a file's messages are: total lengths and section lengths. */
typedef struct length_field {
    size_t offset;
    int width;
} length_field;

static int length_fields(const unsigned char *b, size_t n, length_field *out, int max)
{
    int count = 0;
    size_t off = 0;
    while (off + 16 <= n && memcmp(b + off, "GRIB", 4) == 0 && count < max) {
        int edition = b[off + 7];
        size_t total = 0, s;
        if (edition == 2) {
            for (int i = 0; i < 8; i++)
                total = total << 8 | b[off + 8 + (size_t)i];
            out[count++] = (length_field){off + 8, 8};
            for (s = off + 16; s + 5 <= off + total - 4 && count < max;) {
                size_t len = (size_t)b[s] << 24 | (size_t)b[s + 1] << 16 | (size_t)b[s + 2] << 8 |
                             b[s + 3];
                out[count++] = (length_field){s, 4};
                if (len < 5)
                    break;
                s += len;
            }
        } else {
            total = (size_t)b[off + 4] << 16 | (size_t)b[off + 5] << 8 | b[off + 6];
            out[count++] = (length_field){off + 4, 3};
            for (s = off + 8; s + 3 <= off + total - 4 && count < max;) {
                size_t len = (size_t)b[s] << 16 | (size_t)b[s + 1] << 8 | b[s + 2];
                out[count++] = (length_field){s, 3};
                if (len < 3)
                    break;
                s += len;
            }
        }
        if (total < 16)
            break;
        off += total;
    }
    return count;
}

/* A small file of cloud messages: GFS low cloud cover and low cloud base pressure (with its
 * bitmap), and a GRIB1 cover message (regular_latlon_surface.grib1 as ECMWF tcc). */
static unsigned char *cloud_messages(size_t *size)
{
    char gfs[300], g1[300];
    *size = 0;
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", gfs, sizeof gfs) ||
        !example("regular_latlon_surface.grib1", g1, sizeof g1))
        return NULL;
    unsigned char *bytes = NULL;
    const char *want[2][2] = {{"tcc", "lowCloudLayer"}, {"pres", "lowCloudBottom"}};
    for (int i = 0; i < 2; i++) {
        codes_handle *h = test_codes_message(gfs, want[i][0], want[i][1]);
        if (h) {
            append_message(h, &bytes, size);
            codes_handle_delete(h);
        }
    }
    codes_handle *h = test_codes_message(g1, "2t", "surface");
    if (h) {
        size_t n = 0;
        codes_get_size(h, "values", &n);
        double *v = malloc((n ? n : 1) * sizeof(double));
        for (size_t k = 0; k < n; k++)
            v[k] = (double)(k % 11) / 10.0;
        codes_set_long(h, "indicatorOfParameter", 164);
        codes_set_double_array(h, "values", v, n);
        free(v);
        append_message(h, &bytes, size);
        codes_handle_delete(h);
    }
    return bytes;
}

static void test_mutated_cloud_messages(void)
{
    size_t size = 0;
    unsigned char *clean = cloud_messages(&size);
    CHECK(clean && size > 1000);
    if (!clean)
        return;
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read_memory(clean, size, NULL, &f, &msg), OVERCAST_OK);
    CHECK_EQ_INT(f.field_count, 3);
    ovc_grib_free(&f, NULL);

    length_field lengths[64];
    int nl = length_fields(clean, size, lengths, 64);
    CHECK(nl >= 10);
    unsigned char *m = malloc(size + 64);
    uint64_t seed = 20110110ull;
    outcome o = {0};
    int kinds[6] = {0};
    stderr_capture cap;
    stderr_capture_begin(&cap, "mutation_stderr.txt");
    for (int i = 0; i < 300; i++) {
        memcpy(m, clean, size);
        size_t n = size;
        int kind = i % 6;
        kinds[kind]++;
        switch (kind) {
        case 0: /* flipped bits anywhere */
            for (size_t b = 1 + rng_below(&seed, 4); b > 0; b--)
                m[rng_below(&seed, n)] ^= (unsigned char)(1u << rng_below(&seed, 8));
            break;
        case 1: { /* a flipped bit near a length field: headers, sections, grid numbers */
            length_field l = lengths[rng_below(&seed, (size_t)nl)];
            size_t pos = l.offset + rng_below(&seed, 64);
            if (pos < n)
                m[pos] ^= (unsigned char)(1u << rng_below(&seed, 8));
            break;
        }
        case 2: /* truncated */
            n = rng_below(&seed, size);
            break;
        case 3: { /* bytes inserted */
            size_t at = rng_below(&seed, n), k = 1 + rng_below(&seed, 16);
            memmove(m + at + k, m + at, n - at);
            for (size_t j = 0; j < k; j++)
                m[at + j] = (unsigned char)rng_next(&seed);
            n += k;
            break;
        }
        case 4: { /* a length field rewritten */
            length_field l = lengths[rng_below(&seed, (size_t)nl)];
            uint64_t v = 0;
            for (int j = 0; j < l.width; j++)
                v = v << 8 | m[l.offset + (size_t)j];
            switch (rng_below(&seed, 5)) {
            case 0: v += 1; break;
            case 1: v -= 1; break;
            case 2: v = 0; break;
            case 3: v = ~(uint64_t)0; break;
            default: v = rng_next(&seed); break;
            }
            for (int j = l.width - 1; j >= 0; j--, v >>= 8)
                m[l.offset + (size_t)j] = (unsigned char)v;
            break;
        }
        default: { /* a 4-byte word of a header set to a random value (sizes, counts) */
            length_field l = lengths[rng_below(&seed, (size_t)nl)];
            size_t pos = l.offset + rng_below(&seed, 60);
            uint64_t v = rng_next(&seed);
            for (size_t j = 0; j < 4 && pos + j < n; j++)
                m[pos + j] = (unsigned char)(v >> (8 * j));
            break;
        }
        }
        char label[48];
        snprintf(label, sizeof label, "mutation %d (kind %d)", i, kind);
        try_bad(&o, NULL, m, n, label, false);
    }
    long noise = stderr_capture_end(&cap);
    CHECK_EQ_INT(noise, 0);
    printf("mutations: %d bit flips, %d header flips, %d truncations, %d insertions, %d length "
           "fields, %d header words\n", kinds[0], kinds[1], kinds[2], kinds[3], kinds[4],
           kinds[5]);
    check_outcome(&o, "mutated cloud messages (300)");
    CHECK_EQ_INT(o.other_status, 0);
    CHECK(o.format_errors > 100);
    free(m);
    free(clean);
}

/* ---- memory ---------------------------------------------------------------------------- */

static void test_every_allocation_failure_is_clean(void)
{
    size_t size = 0;
    unsigned char *bytes = cloud_messages(&size);
    CHECK(bytes != NULL);
    if (!bytes)
        return;
    char path[300];
    temp_path(path, sizeof path, "alloc.grib");
    CHECK(write_bytes(path, bytes, size));
    for (int from_file = 0; from_file < 2; from_file++) {
        counting_allocator c = {0, 0, 0};
        overcast_allocator a = counting_hooks(&c);
        ovc_grib_file f;
        overcast_message msg = {{0}};
        overcast_status st = from_file ? ovc_grib_read(path, &a, &f, &msg)
                                       : ovc_grib_read_memory(bytes, size, &a, &f, &msg);
        CHECK_EQ_INT(st, OVERCAST_OK);
        ovc_grib_free(&f, &a);
        long total = c.total_allocs;
        CHECK(total >= 6);
        int wrong = 0, leaks = 0;
        for (long fail_at = 1; fail_at <= total; fail_at++) {
            counting_allocator cf = {0, 0, fail_at};
            overcast_allocator af = counting_hooks(&cf);
            st = from_file ? ovc_grib_read(path, &af, &f, &msg)
                           : ovc_grib_read_memory(bytes, size, &af, &f, &msg);
            wrong += st != OVERCAST_OUT_OF_MEMORY || f.field_count != 0;
            leaks += cf.live_blocks != 0;
            if (st == OVERCAST_OK)
                ovc_grib_free(&f, &af);
        }
        printf("allocation failures (%s): %ld allocations, each failed in turn: %d wrong, "
               "%d leaks; last: %s\n", from_file ? "file" : "memory", total, wrong, leaks,
               msg.text);
        CHECK_EQ_INT(wrong, 0);
        CHECK_EQ_INT(leaks, 0);
    }
    remove(path);
    free(bytes);
}

static void test_file_and_memory_agree(void)
{
    char path[300];
    if (!example("gfs.t12z.pgrbf120.2p5deg.grib2", path, sizeof path))
        return;
    size_t size = 0;
    unsigned char *bytes = read_bytes(path, &size);
    ovc_grib_file a, b;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(path, NULL, &a, &msg), OVERCAST_OK);
    CHECK_EQ_INT(ovc_grib_read_memory(bytes, size, NULL, &b, &msg), OVERCAST_OK);
    CHECK_EQ_INT(a.field_count, b.field_count);
    int differ = 0;
    for (int i = 0; i < a.field_count && i < b.field_count; i++)
        differ += a.fields[i].quantity != b.fields[i].quantity ||
                  a.fields[i].level != b.fields[i].level ||
                  memcmp(a.fields[i].values, b.fields[i].values,
                         (size_t)a.geometries[0].count * sizeof(float)) != 0;
    CHECK_EQ_INT(differ, 0);
    ovc_grib_free(&a, NULL);
    ovc_grib_free(&b, NULL);
    free(bytes);
}

static void test_invalid_arguments(void)
{
    ovc_grib_file f;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_grib_read(NULL, NULL, &f, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "path is NULL");
    CHECK_EQ_INT(ovc_grib_read("x.grib2", NULL, NULL, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "out is NULL");
    CHECK_EQ_INT(ovc_grib_read_memory(NULL, 10, NULL, &f, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "bytes is NULL");
    CHECK_EQ_INT(ovc_grib_read_memory(NULL, 0, NULL, &f, &msg), OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(msg.text, "empty");
    ovc_grib_free(NULL, NULL);
    CHECK_EQ_INT(ovc_grib_read_memory("GRIB", 4, NULL, &f, NULL), OVERCAST_FORMAT_ERROR);
}

/* ---- standard atmosphere ------------------------------------------------------------------ */

static void test_pressure_height(void)
{
    /* The closed forms, and the ICAO table's 500 hPa = 5574 m, 100 hPa = 16180 m. */
    CHECK_NEAR(ovc_pressure_height_m(101325.0), 0.0, 1e-9);
    CHECK_NEAR(ovc_pressure_height_m(50000.0), 44330.8 * (1.0 - pow(50000.0 / 101325.0, 0.190263)),
               1e-9);
    CHECK_NEAR(ovc_pressure_height_m(50000.0), 5574.0, 2.0);
    CHECK_NEAR(ovc_pressure_height_m(22632.0), 44330.8 * (1.0 - pow(22632.0 / 101325.0, 0.190263)),
               1e-9);
    CHECK_NEAR(ovc_pressure_height_m(22632.0), 11000.0, 3.0);
    CHECK_NEAR(ovc_pressure_height_m(10000.0), 11000.0 - 6341.6 * log(10000.0 / 22632.0), 1e-9);
    CHECK_NEAR(ovc_pressure_height_m(10000.0), 16180.0, 2.0);
    CHECK(isnan(ovc_pressure_height_m(0.0)));
    CHECK(isnan(ovc_pressure_height_m(-5.0)));
    CHECK(isnan(ovc_pressure_height_m(NAN)));
    CHECK(isnan(ovc_pressure_height_m(INFINITY)));
}

int main(void)
{
    test_gfs_fields_and_geometry();
    test_gfs_points_match_eccodes();
    test_tigge_points_match_eccodes();
    test_lambert_and_polar_stereographic_as_points();
    test_files_without_cloud_cover();
    test_grib1_cover();
    test_out_of_range_values_fail_the_file();
    test_duplicates_keep_the_first();
    test_multi_field_message();
    test_inputs_eccodes_does_not_survive();
    test_bad_files();
    test_mutated_cloud_messages();
    test_every_allocation_failure_is_clean();
    test_file_and_memory_agree();
    test_invalid_arguments();
    test_pressure_height();
    return check_summary("grib");
}
