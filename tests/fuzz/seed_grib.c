/*
 * seed_grib.c - writes the seed inputs of fuzz_grib (scripts/fuzz-loaders runs it), one GRIB
 * message a file, made at run time with ecCodes from Debian's files (nothing is kept in the
 * repository): the cloud messages of the GFS example (complex packing, bitmaps), and cloud
 * cover made from other real messages and from ecCodes' own samples, so that each grid kind
 * (regular, reduced Gaussian, Lambert, polar stereographic), each edition and the packings
 * ecCodes offers (simple, complex, IEEE, JPEG 2000, PNG, CCSDS) is there, and a multi-field
 * message (two GFS fields in one).
 * Usage: seed_grib OUT_DIR EXAMPLES_DIR SAMPLES_DIR
 */
#include "test_eccodes.h" /* tests/support */

#include <eccodes.h>

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int written;

static void write_message(const char *dir, const char *name, codes_handle *h)
{
    const void *m = NULL;
    size_t len = 0;
    if (codes_get_message(h, &m, &len) != 0)
        return;
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.grib", dir, name);
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return;
    if (fwrite(m, 1, len, fp) == len)
        written++;
    fclose(fp);
    printf("seed_grib: %-34s %7zu bytes\n", name, len);
}

/* Values 0..full in a pattern, so every bit width and group appears. */
static void set_pattern(codes_handle *h, double full)
{
    size_t n = 0;
    if (codes_get_size(h, "values", &n) != 0 || n == 0)
        return;
    double *v = malloc(n * sizeof(double));
    for (size_t k = 0; k < n; k++)
        v[k] = full * (double)((k * 37 + k / 97) % 101) / 100.0;
    codes_set_double_array(h, "values", v, n);
    free(v);
}

static void set_string(codes_handle *h, const char *key, const char *value)
{
    size_t len = strlen(value);
    codes_set_string(h, key, value, &len);
}

/* Total cloud cover (% in GRIB2, ECMWF's 0..1 in GRIB1) in the given packing. */
static void as_cover(codes_handle *h, const char *packing)
{
    long edition = 0;
    codes_get_long(h, "edition", &edition);
    if (packing)
        set_string(h, "packingType", packing);
    if (edition == 2) {
        codes_set_long(h, "discipline", 0);
        codes_set_long(h, "parameterCategory", 6);
        codes_set_long(h, "parameterNumber", 1);
        set_string(h, "typeOfLevel", "entireAtmosphere");
        set_pattern(h, 100.0);
    } else {
        codes_set_long(h, "table2Version", 128);
        codes_set_long(h, "indicatorOfParameter", 164);
        set_string(h, "typeOfLevel", "surface");
        set_pattern(h, 1.0);
    }
}

/* The bytes of a handle's message, appended. */
static void append_handle(codes_handle *h, unsigned char *out, size_t *n, size_t cap)
{
    const void *m = NULL;
    size_t len = 0;
    if (codes_get_message(h, &m, &len) == 0 && *n + len <= cap) {
        memcpy(out + *n, m, len);
        *n += len;
    }
}

/* GFS's low cloud cover and low cloud base pressure as two fields of one GRIB2 message: the
 * first message whole but its '7777', the second's sections 4 to 7, '7777'. */
static void multi_field(const char *dir, const char *gfs)
{
    static unsigned char one[65536], two[65536], m[131072];
    size_t n1 = 0, n2 = 0, n = 0;
    codes_handle *h = test_codes_message(gfs, "tcc", "lowCloudLayer");
    if (h) {
        append_handle(h, one, &n1, sizeof one);
        codes_handle_delete(h);
    }
    h = test_codes_message(gfs, "pres", "lowCloudBottom");
    if (h) {
        append_handle(h, two, &n2, sizeof two);
        codes_handle_delete(h);
    }
    if (n1 < 20 || n2 < 20)
        return;
    memcpy(m, one, n1 - 4);
    n = n1 - 4;
    for (size_t off = 16; off + 5 <= n2 - 4;) {
        size_t l = (size_t)two[off] << 24 | (size_t)two[off + 1] << 16 |
                   (size_t)two[off + 2] << 8 | two[off + 3];
        if (l < 5)
            return;
        if (two[off + 4] >= 4) {
            memcpy(m + n, two + off, l);
            n += l;
        }
        off += l;
    }
    memcpy(m + n, "7777", 4);
    n += 4;
    for (int i = 0; i < 8; i++)
        m[8 + i] = (unsigned char)((unsigned long long)n >> (56 - 8 * i));
    char path[1024];
    snprintf(path, sizeof path, "%s/gfs_multi_field.grib", dir);
    FILE *fp = fopen(path, "wb");
    if (fp && fwrite(m, 1, n, fp) == n)
        written++;
    if (fp)
        fclose(fp);
    printf("seed_grib: %-34s %7zu bytes\n", "gfs_multi_field", n);
}

static void derived(const char *dir, const char *name, const char *path, const char *short_name,
                    const char *level, const char *packing)
{
    codes_handle *h = test_codes_message(path, short_name, level);
    if (!h) {
        printf("seed_grib: %s: no message %s/%s in %s\n", name, short_name ? short_name : "*",
               level ? level : "*", path);
        return;
    }
    as_cover(h, packing);
    write_message(dir, name, h);
    codes_handle_delete(h);
}

/* ecCodes reports its own conversions' hiccups (packing changes); seeds need no log. */
static void quiet(const codes_context *c, int level, const char *text)
{
    (void)c;
    (void)level;
    (void)text;
}

int main(int argc, char **argv)
{
    codes_context_set_logging_proc(codes_context_get_default(), quiet);
    if (argc != 4) {
        fprintf(stderr, "usage: seed_grib OUT_DIR EXAMPLES_DIR SAMPLES_DIR\n");
        return 2;
    }
    const char *out = argv[1], *ex = argv[2], *samples = argv[3];
    char gfs[1024], path[1024];
    snprintf(gfs, sizeof gfs, "%s/gfs.t12z.pgrbf120.2p5deg.grib2", ex);

    /* The GFS cloud messages as they are. */
    FILE *fp = fopen(gfs, "rb");
    int err = 0, index = 0;
    codes_handle *h;
    while (fp && (h = codes_handle_new_from_file(NULL, fp, PRODUCT_GRIB, &err)) != NULL) {
        char level[64] = "", name[64] = "";
        size_t len = sizeof level;
        codes_get_string(h, "typeOfLevel", level, &len);
        len = sizeof name;
        codes_get_string(h, "shortName", name, &len);
        if (strstr(level, "Cloud") || strcmp(name, "tcc") == 0 ||
            (strcmp(name, "cape") == 0 && strcmp(level, "surface") == 0)) {
            char seed[160];
            snprintf(seed, sizeof seed, "gfs_%02d_%s_%s", index++, name, level);
            write_message(out, seed, h);
        }
        codes_handle_delete(h);
    }
    if (fp)
        fclose(fp);

    multi_field(out, gfs);
    derived(out, "gfs_tcc_low_ieee", gfs, "tcc", "lowCloudLayer", "grid_ieee");
    derived(out, "gfs_tcc_low_simple", gfs, "tcc", "lowCloudLayer", "grid_simple");
    derived(out, "gfs_tcc_low_jpeg", gfs, "tcc", "lowCloudLayer", "grid_jpeg");
    derived(out, "gfs_tcc_low_png", gfs, "tcc", "lowCloudLayer", "grid_png");
    derived(out, "gfs_tcc_low_ccsds", gfs, "tcc", "lowCloudLayer", "grid_ccsds");
    snprintf(path, sizeof path, "%s/eta.grb", ex);
    derived(out, "eta_lambert_tcc", path, "cape", "surface", NULL);
    snprintf(path, sizeof path, "%s/safrica.grib2", ex);
    derived(out, "safrica_polar_tcc", path, "prate", "surface", NULL);
    snprintf(path, sizeof path, "%s/regular_latlon_surface.grib1", ex);
    derived(out, "ecmwf_grib1_tcc", path, NULL, NULL, NULL);
    snprintf(path, sizeof path, "%s/regular_latlon_surface.grib2", ex);
    derived(out, "ecmwf_grib2_tcc", path, NULL, NULL, NULL);
    snprintf(path, sizeof path, "%s/reduced_gg_pl_32_grib2.tmpl", samples);
    derived(out, "sample_reduced_gg_grib2_tcc", path, NULL, NULL, NULL);
    snprintf(path, sizeof path, "%s/reduced_gg_pl_32_grib1.tmpl", samples);
    derived(out, "sample_reduced_gg_grib1_tcc", path, NULL, NULL, NULL);
    snprintf(path, sizeof path, "%s/polar_stereographic_sfc_grib1.tmpl", samples);
    derived(out, "sample_polar_grib1_tcc", path, NULL, NULL, NULL);
    snprintf(path, sizeof path, "%s/lambert_bf_grib2.tmpl", samples);
    derived(out, "sample_lambert_grib2_tcc", path, NULL, NULL, NULL);
    printf("seed_grib: %d seeds in %s\n", written, out);
    return written > 0 ? 0 : 1;
}
