/*
 * test_eccodes.h - ecCodes read directly, the side of the GRIB tests that shares no code with
 * the library's reader (module/src/weather/grib.c): find a message by its keys. Used by
 * tests/test_grib.c, tests/test_weather_files.c and the fuzz seed generator
 * tests/fuzz/seed_grib.c.
 */
#ifndef OVC_TEST_ECCODES_H
#define OVC_TEST_ECCODES_H

#include <eccodes.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* True when string key `key` of the message reads `want`. */
static inline bool test_codes_key_is(codes_handle *h, const char *key, const char *want)
{
    char v[128];
    size_t len = sizeof v;
    return codes_get_string(h, key, v, &len) == 0 && strcmp(v, want) == 0;
}

/* A fresh handle (the caller deletes it) on the first message of `path` with this shortName
 * and typeOfLevel (NULL: any); NULL when there is none or the file cannot be read. */
static inline codes_handle *test_codes_message(const char *path, const char *short_name,
                                               const char *level)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    int err = 0;
    codes_handle *h;
    while ((h = codes_handle_new_from_file(NULL, fp, PRODUCT_GRIB, &err)) != NULL) {
        if ((!short_name || test_codes_key_is(h, "shortName", short_name)) &&
            (!level || test_codes_key_is(h, "typeOfLevel", level)))
            break;
        codes_handle_delete(h);
    }
    fclose(fp);
    return h;
}

#endif
