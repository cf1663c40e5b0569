/*
 * main.c - overcast-demo: Overcast inside a minimal host. In a GLFW window when a display
 * exists, else (or with --headless) on an EGL context without a display, writing frames to
 * EXR (linear HDR) or PNG (tone-mapped) files.
 *
 * The demo plays the host simulator: it owns the context, draws its own scene (sky gradient,
 * ground to the horizon as seen from --alt, and the sun's disk where Overcast says the sun is
 * for --time at --lat/--lon), and hands the frame to Overcast. Every knob of the library is a
 * flag here.
 */
#define _POSIX_C_SOURCE 200809L
#include "headless_gl.h"
#include "write_png.h"

#include <overcast.h>

#include <cglm/cglm.h>

#include <epoxy/gl.h>
/* After epoxy: GLFW must not pull in the system GL header. */
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DEG (3.14159265358979323846 / 180.0)

typedef struct options {
    bool headless;
    bool window;            /* forced with --window */
    int width, height;
    int frames;             /* 0: until the window closes (windowed), 1 headless */
    const char *out;
    uint32_t seed;
    double lat_deg, lon_deg, alt_m;
    double heading_deg, pitch_deg, roll_deg;
    double fov_deg;         /* vertical */
    overcast_utc time;
    bool verbose;
    overcast_debug_view view;   /* 0: the scene */
    int layer;                  /* the layer a map view shows */
    overcast_layer layers[OVERCAST_MAX_LAYERS];
    int layer_count;
    overcast_lighting lighting;
    overcast_temporal temporal;
    overcast_quality quality;
    bool sun_set;
    double sun_az_deg, sun_el_deg;
    const char *weather;        /* --weather: a GRIB or EXR file */
    double transition_s;        /* --transition */
    bool fly;                   /* --fly-to: along the great circle to (fly_lat, fly_lon) */
    double fly_lat_deg, fly_lon_deg;
    double speed_mps;           /* --speed */
    double frame_time_s;        /* --frame-time: view time per frame */
} options;

static void usage(FILE *f)
{
    fputs("usage: overcast-demo [options]\n"
          "  --headless          render without a window through EGL (automatic without a display)\n"
          "  --window            insist on a window (fail without a display)\n"
          "  --size WxH          image size in pixels (default 320x180 headless, 1280x720 window)\n"
          "  --frames N          frames to render (default headless: the TAA's window, 8 x B^2\n"
          "                      with --interleave B, so a still view has converged; window:\n"
          "                      until closed)\n"
          "  --out PATH          output image: .exr (linear HDR) or .png (tone-mapped);\n"
          "                      a %d in the name writes every frame (default overcast-demo.png\n"
          "                      headless; none in a window)\n"
          "  --seed N            seed of the procedural fields (default 1)\n"
          "  --lat DEG           observer latitude, -90..90 (default 47.45)\n"
          "  --lon DEG           observer longitude, -180..180 (default -122.31)\n"
          "  --alt M             height above the WGS84 ellipsoid, -500..100000 (default 600)\n"
          "  --heading DEG       true heading, clockwise from north (default 115)\n"
          "  --pitch DEG         nose up positive, -90..90 (default 15)\n"
          "  --roll DEG          right wing down positive, -180..180 (default 0)\n"
          "  --fov DEG           vertical field of view, 1..170 (default 60)\n"
          "  --time ISO8601      UTC (default 2024-06-21T16:30:00Z: 09:30 local at the default\n"
          "                      place, Seattle, a mid-morning sun 40 deg up in the east)\n"
          "  --layers SPEC       cloud layers, comma-separated TYPE:COVERAGE:BASE_M:THICKNESS_M\n"
          "                      [:WIND_MPS[:WIND_FROM_DEG[:EXTINCTION_PER_M[:ALBEDO]]]], or none,\n"
          "                      e.g. cumulus:0.45:1500:1800:8:250 (the default); TYPE is a\n"
          "                      CIGI type name (stratus, cumulus, cumulonimbus, altostratus,\n"
          "                      cirrus, ...); EXTINCTION > 0 makes a uniform layer (constant\n"
          "                      extinction, no noise), e.g. stratus:1:800:400:0:0:0.02:0.999\n"
          "  --view NAME         write a debug view instead of the scene: coverage, type,\n"
          "                      profile, density (a vertical slice along the heading) or\n"
          "                      weather (the weather map around the camera, with --weather)\n"
          "  --layer N           the layer a coverage, type or weather view shows (default 0)\n"
          "  --sun-az DEG        place the sun by hand (azimuth), overriding --time\n"
          "  --sun-el DEG        ... and its elevation (-90..90)\n"
          , f);
    fputs("  --phase NAME        isotropic, hg, two-lobe, jd (Jendersie-d'Eon, the default) or\n"
          "                      hg-draine (HG --g blended with Draine --g2, --draine-alpha at\n"
          "                      weight --lobe-weight)\n"
          "  --preset NAME       quality preset: low, balanced (default), high, seed (the\n"
          "                      seed's own settings); flags given override its knobs\n"
          "  --diameter UM       droplet diameter for jd, 5..50 (default 20)\n"
          "  --ms NAME           multiple scattering: two-stream-series (the presets'),\n"
          "                      two-stream, or octaves (the seed's; --octaves and --octave-*\n"
          "                      act only under it)\n"
          "  --octaves N         Wrenninge octaves, 1..16 (default 8)\n"
          "  --steps N           primary samples across a layer near the camera (default 96)\n"
          "  --light-steps N     samples toward the sun (default 12)\n"
          "  --render-scale S    cloud resolution relative to the image, 0.1..1 (default 1;\n"
          "                      low: 0.5)\n"
          "  --interleave B      reduced-rate marching: each frame marches one cloud texel of\n"
          "                      every B x B block, 1, 2 or 4 (default 4; low 2; high, seed 1)\n"
          "  --g G, --g2 G, --lobe-weight W   HG and two-lobe HG asymmetries and weight\n"
          "                      (defaults 0.8, -0.3, 0.25)\n"
          "  --octave-a A, --octave-b B, --octave-c C   octave extinction, contribution,\n"
          "                      eccentricity, each 0..1 (defaults 0.5, 0.65, 0.5)\n"
          "  --sun-irradiance R,G,B   sun colour and intensity (default 1,1,1)\n"
          "  --ambient R,G,B     sky radiance lighting the clouds (default 0.05,0.07,0.11;\n"
          "                      0,0,0 none)\n"
          "  --ground-albedo A   0..1 (default 0.15; 0 a black ground)\n"
          "  --light-step M      first light step (default 30 m)\n"
          "  --light-growth G    light step growth factor, 1..4 (default 1.4)\n"
          "  --step-growth M     distance at which the primary step doubles (default 8000 m)\n"
          "  --max-distance M    march no farther (default 300000 m)\n"
          "  --taa MODE          temporal anti-aliasing: unified (sliding window when still,\n"
          "                      reprojection when moving; the default), sliding or off\n"
          "  --taa-window N      visits of each cloud texel the TAA averages, 1..32 (default\n"
          "                      8; marching every texel, the last N frames)\n"
          "  --weather FILE      weather grid: GRIB 1/2 (e.g. GFS, ECMWF) or an EXR weather tile;\n"
          "                      it replaces --layers inside its extent\n"
          "  --transition S      seconds of view time a new weather blends in over (default 0)\n"
          "  --fly-to LAT,LON    fly the great circle from --lat/--lon toward this point at\n"
          "                      --speed (m/s, default 250), heading along it; the view time\n"
          "                      advances --frame-time seconds per frame (default 1/60)\n"
          "  --verbose           print Overcast's log\n"
          "  -h, --help          this text\n",
          f);
}

static int fail_usage(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("overcast-demo: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputs(" (see --help)\n", stderr);
    va_end(ap);
    return 2;
}

static bool parse_double(const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || *end || !isfinite(v) || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

static bool parse_int(const char *s, long lo, long hi, long *out)
{
    char *end = NULL;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

/* R,G,B: three numbers; the library checks their ranges. */
static bool parse_rgb(const char *s, double rgb[3])
{
    char tail = 0;
    return sscanf(s, "%lf,%lf,%lf%c", &rgb[0], &rgb[1], &rgb[2], &tail) == 3;
}

/* YYYY-MM-DDTHH:MM[:SS[.fff]][Z]: the calendar ranges are checked by overcast_set_time_utc. */
static bool parse_time(const char *s, overcast_utc *t)
{
    int n = 0;
    memset(t, 0, sizeof *t);
    if (sscanf(s, "%4d-%2d-%2dT%2d:%2d%n", &t->year, &t->month, &t->day, &t->hour, &t->minute,
               &n) != 5)
        return false;
    const char *p = s + n;
    if (*p == ':') {
        char *end = NULL;
        t->second = strtod(p + 1, &end);
        if (end == p + 1)
            return false;
        p = end;
    }
    if (*p == 'Z')
        p++;
    return *p == '\0';
}

/* TYPE:COVERAGE:BASE:THICKNESS[:WIND[:FROM[:EXTINCTION[:ALBEDO]]]], comma-separated. The
 * library checks the ranges and names the field that is wrong. */
static int parse_layers(const char *spec, options *o)
{
    o->layer_count = 0;
    if (strcmp(spec, "none") == 0) /* a clear sky (or only what --weather brings) */
        return 0;
    const char *p = spec;
    while (*p) {
        if (o->layer_count == OVERCAST_MAX_LAYERS)
            return fail_usage("--layers \"%s\": at most %d layers", spec, OVERCAST_MAX_LAYERS);
        char item[256];
        size_t n = strcspn(p, ",");
        if (n == 0 || n >= sizeof item)
            return fail_usage("--layers \"%s\": empty or overlong layer", spec);
        memcpy(item, p, n);
        item[n] = '\0';
        p += n + (p[n] == ',');
        overcast_layer *l = &o->layers[o->layer_count];
        memset(l, 0, sizeof *l);
        char *name = strtok(item, ":");
        l->type = OVERCAST_CLOUD_NONE;
        for (int t = 1; name && t <= 10; t++)
            if (strcmp(name, overcast_cloud_type_name((overcast_cloud_type)t)) == 0)
                l->type = (overcast_cloud_type)t;
        if (l->type == OVERCAST_CLOUD_NONE)
            return fail_usage("--layers \"%s\": unknown cloud type \"%s\"", spec,
                              name ? name : "");
        double *fields[7] = {&l->coverage,       &l->base_m,        &l->thickness_m,
                             &l->wind_speed_mps, &l->wind_from_deg, &l->extinction_per_m,
                             &l->albedo};
        int k = 0;
        for (char *f = strtok(NULL, ":"); f; f = strtok(NULL, ":"), k++)
            if (k >= 7 || !parse_double(f, -1e6, 1e6, fields[k]))
                return fail_usage("--layers \"%s\": field %d of layer %d (\"%s\") is not a "
                                  "number or one too many", spec, k + 2, o->layer_count, f);
        if (k < 3)
            return fail_usage("--layers \"%s\": layer %d needs TYPE:COVERAGE:BASE:THICKNESS",
                              spec, o->layer_count);
        if (k == 7) /* an albedo written out is meant, 0 (a black medium) too */
            l->given |= OVERCAST_LAYER_GIVEN_ALBEDO;
        o->layer_count++;
    }
    return 0;
}

/* The flags, for getopt_long. Every flag but -h is long only; the ids above 255 cannot be
 * mistaken for a short option's character. */
enum flag_id {
    FLAG_HELP = 'h',
    FLAG_HEADLESS = 256,
    FLAG_WINDOW,
    FLAG_VERBOSE,
    FLAG_SIZE,
    FLAG_FRAMES,
    FLAG_OUT,
    FLAG_SEED,
    FLAG_LAT,
    FLAG_LON,
    FLAG_ALT,
    FLAG_HEADING,
    FLAG_PITCH,
    FLAG_ROLL,
    FLAG_FOV,
    FLAG_TIME,
    FLAG_LAYERS,
    FLAG_VIEW,
    FLAG_LAYER,
    FLAG_SUN_AZ,
    FLAG_SUN_EL,
    FLAG_PHASE,
    FLAG_MS,
    FLAG_PRESET,
    FLAG_DIAMETER,
    FLAG_OCTAVES,
    FLAG_STEPS,
    FLAG_LIGHT_STEPS,
    FLAG_RENDER_SCALE,
    FLAG_INTERLEAVE,
    FLAG_G,
    FLAG_G2,
    FLAG_DRAINE_ALPHA,
    FLAG_LOBE_WEIGHT,
    FLAG_OCTAVE_A,
    FLAG_OCTAVE_B,
    FLAG_OCTAVE_C,
    FLAG_SUN_IRRADIANCE,
    FLAG_AMBIENT,
    FLAG_GROUND_ALBEDO,
    FLAG_LIGHT_STEP,
    FLAG_LIGHT_GROWTH,
    FLAG_STEP_GROWTH,
    FLAG_MAX_DISTANCE,
    FLAG_TAA,
    FLAG_TAA_WINDOW,
    FLAG_WEATHER,
    FLAG_TRANSITION,
    FLAG_FLY_TO,
    FLAG_SPEED,
    FLAG_FRAME_TIME,
};

static const struct option flags[] = {
    {"help", no_argument, NULL, FLAG_HELP},
    {"headless", no_argument, NULL, FLAG_HEADLESS},
    {"window", no_argument, NULL, FLAG_WINDOW},
    {"verbose", no_argument, NULL, FLAG_VERBOSE},
    {"size", required_argument, NULL, FLAG_SIZE},
    {"frames", required_argument, NULL, FLAG_FRAMES},
    {"out", required_argument, NULL, FLAG_OUT},
    {"seed", required_argument, NULL, FLAG_SEED},
    {"lat", required_argument, NULL, FLAG_LAT},
    {"lon", required_argument, NULL, FLAG_LON},
    {"alt", required_argument, NULL, FLAG_ALT},
    {"heading", required_argument, NULL, FLAG_HEADING},
    {"pitch", required_argument, NULL, FLAG_PITCH},
    {"roll", required_argument, NULL, FLAG_ROLL},
    {"fov", required_argument, NULL, FLAG_FOV},
    {"time", required_argument, NULL, FLAG_TIME},
    {"layers", required_argument, NULL, FLAG_LAYERS},
    {"view", required_argument, NULL, FLAG_VIEW},
    {"layer", required_argument, NULL, FLAG_LAYER},
    {"sun-az", required_argument, NULL, FLAG_SUN_AZ},
    {"sun-el", required_argument, NULL, FLAG_SUN_EL},
    {"phase", required_argument, NULL, FLAG_PHASE},
    {"ms", required_argument, NULL, FLAG_MS},
    {"preset", required_argument, NULL, FLAG_PRESET},
    {"diameter", required_argument, NULL, FLAG_DIAMETER},
    {"octaves", required_argument, NULL, FLAG_OCTAVES},
    {"steps", required_argument, NULL, FLAG_STEPS},
    {"light-steps", required_argument, NULL, FLAG_LIGHT_STEPS},
    {"render-scale", required_argument, NULL, FLAG_RENDER_SCALE},
    {"interleave", required_argument, NULL, FLAG_INTERLEAVE},
    {"g", required_argument, NULL, FLAG_G},
    {"g2", required_argument, NULL, FLAG_G2},
    {"draine-alpha", required_argument, NULL, FLAG_DRAINE_ALPHA},
    {"lobe-weight", required_argument, NULL, FLAG_LOBE_WEIGHT},
    {"octave-a", required_argument, NULL, FLAG_OCTAVE_A},
    {"octave-b", required_argument, NULL, FLAG_OCTAVE_B},
    {"octave-c", required_argument, NULL, FLAG_OCTAVE_C},
    {"sun-irradiance", required_argument, NULL, FLAG_SUN_IRRADIANCE},
    {"ambient", required_argument, NULL, FLAG_AMBIENT},
    {"ground-albedo", required_argument, NULL, FLAG_GROUND_ALBEDO},
    {"light-step", required_argument, NULL, FLAG_LIGHT_STEP},
    {"light-growth", required_argument, NULL, FLAG_LIGHT_GROWTH},
    {"step-growth", required_argument, NULL, FLAG_STEP_GROWTH},
    {"max-distance", required_argument, NULL, FLAG_MAX_DISTANCE},
    {"taa", required_argument, NULL, FLAG_TAA},
    {"taa-window", required_argument, NULL, FLAG_TAA_WINDOW},
    {"weather", required_argument, NULL, FLAG_WEATHER},
    {"transition", required_argument, NULL, FLAG_TRANSITION},
    {"fly-to", required_argument, NULL, FLAG_FLY_TO},
    {"speed", required_argument, NULL, FLAG_SPEED},
    {"frame-time", required_argument, NULL, FLAG_FRAME_TIME},
    {NULL, 0, NULL, 0},
};

static const char *flag_name(int id)
{
    for (const struct option *f = flags; f->name; f++)
        if (f->val == id)
            return f->name;
    return "?";
}

/* The message for what getopt_long refused (it says nothing itself: opterr is 0). `c` is what
 * it returned (':' a missing value, '?' the rest), `id` its optopt (the flag's id for a missing
 * value or a value given to a flag that takes none, the character of an unknown short option,
 * 0 for an unknown or ambiguous long one), `arg` the argument it refused. getopt_long takes
 * any unambiguous prefix of a long flag, so a prefix of several is named as ambiguous. */
static int fail_option(int c, int id, const char *arg)
{
    if (c == ':')
        return fail_usage("--%s needs a value", flag_name(id));
    if (id > 255)
        return fail_usage("--%s takes no value", flag_name(id));
    if (id != 0)
        return fail_usage("unknown option \"-%c\"", id);
    int len = (int)strcspn(arg, "=");
    char candidates[256] = "";
    int matches = 0;
    for (const struct option *f = flags; f->name; f++)
        if (len > 2 && strncmp(f->name, arg + 2, (size_t)len - 2) == 0) {
            size_t used = strlen(candidates);
            snprintf(candidates + used, sizeof candidates - used, "%s--%s", matches ? ", " : "",
                     f->name);
            matches++;
        }
    if (matches > 1)
        return fail_usage("option \"%.*s\" is ambiguous: %s", len, arg, candidates);
    return fail_usage("unknown option \"%.*s\"", len, arg);
}

static int parse_options(int argc, char **argv, options *o)
{
    *o = (options){0};
    o->lat_deg = 47.45;
    o->lon_deg = -122.31;
    o->alt_m = 600.0;
    o->heading_deg = 115.0;
    o->pitch_deg = 15.0;
    o->fov_deg = 60.0;
    o->seed = 1;
    parse_time("2024-06-21T16:30:00Z", &o->time);
    parse_layers("cumulus:0.45:1500:1800:8:250", o);
    o->speed_mps = 250.0;
    o->frame_time_s = 1.0 / 60.0;
    /* "+": stop at the first argument that is not a flag (it is refused below) instead of
     * moving it to the end; ":": tell a missing value from an unknown flag. */
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, "+:h", flags, NULL)) != -1) {
        const char *v = optarg;
        long n = 0;
        double *knob = NULL; /* a lighting knob that is a plain number */
        unsigned given = 0;  /* its OVERCAST_LIGHTING_GIVEN_* flag, where 0 is a value */
        switch (c) {
        case ':':
        case '?':
            return fail_option(c, optopt, argv[optind - 1]);
        case FLAG_HELP:
            usage(stdout);
            exit(0);
        case FLAG_HEADLESS:
            o->headless = true;
            break;
        case FLAG_WINDOW:
            o->window = true;
            break;
        case FLAG_VERBOSE:
            o->verbose = true;
            break;
        case FLAG_SIZE: {
            char x = 0, tail = 0;
            if (sscanf(v, "%d%c%d%c", &o->width, &x, &o->height, &tail) != 3 || x != 'x' ||
                o->width < 1 || o->height < 1 || o->width > 16384 || o->height > 16384)
                return fail_usage("--size \"%s\": expected WxH, each 1..16384", v);
            break;
        }
        case FLAG_FRAMES:
            if (!parse_int(v, 1, 1000000, &n))
                return fail_usage("--frames \"%s\": expected a whole number 1..1000000", v);
            o->frames = (int)n;
            break;
        case FLAG_OUT: {
            size_t len = strlen(v);
            if (len < 5 || (strcmp(v + len - 4, ".exr") != 0 && strcmp(v + len - 4, ".png") != 0))
                return fail_usage("--out \"%s\": the name must end in .exr or .png", v);
            const char *pct = strchr(v, '%');
            if (pct && (strncmp(pct, "%d", 2) != 0 || strchr(pct + 1, '%')))
                return fail_usage("--out \"%s\": only one %%d may stand in the name", v);
            o->out = v;
            break;
        }
        case FLAG_SEED:
            if (!parse_int(v, 0, 4294967295L, &n))
                return fail_usage("--seed \"%s\": expected a whole number 0..4294967295", v);
            o->seed = (uint32_t)n;
            break;
        case FLAG_LAT:
            if (!parse_double(v, -90, 90, &o->lat_deg))
                return fail_usage("--lat \"%s\": expected degrees -90..90", v);
            break;
        case FLAG_LON:
            if (!parse_double(v, -180, 180, &o->lon_deg))
                return fail_usage("--lon \"%s\": expected degrees -180..180", v);
            break;
        case FLAG_ALT:
            if (!parse_double(v, -500, 100000, &o->alt_m))
                return fail_usage("--alt \"%s\": expected metres -500..100000", v);
            break;
        case FLAG_HEADING:
            if (!parse_double(v, -360, 360, &o->heading_deg))
                return fail_usage("--heading \"%s\": expected degrees -360..360", v);
            break;
        case FLAG_PITCH:
            if (!parse_double(v, -90, 90, &o->pitch_deg))
                return fail_usage("--pitch \"%s\": expected degrees -90..90", v);
            break;
        case FLAG_ROLL:
            if (!parse_double(v, -180, 180, &o->roll_deg))
                return fail_usage("--roll \"%s\": expected degrees -180..180", v);
            break;
        case FLAG_FOV:
            if (!parse_double(v, 1, 170, &o->fov_deg))
                return fail_usage("--fov \"%s\": expected degrees 1..170", v);
            break;
        case FLAG_TIME:
            if (!parse_time(v, &o->time))
                return fail_usage("--time \"%s\": expected ISO 8601 UTC like "
                                  "2024-06-21T18:30:00Z", v);
            break;
        case FLAG_LAYERS: {
            int rc = parse_layers(v, o);
            if (rc)
                return rc;
            break;
        }
        case FLAG_VIEW: {
            static const char *const views[] = {"coverage", "type", "profile", "density",
                                                "weather"};
            o->view = 0;
            for (int k = 0; k < 5; k++)
                if (strcmp(v, views[k]) == 0)
                    o->view = (overcast_debug_view)(OVERCAST_DEBUG_COVERAGE + k);
            if (!o->view)
                return fail_usage("--view \"%s\": expected coverage, type, profile, density or "
                                  "weather", v);
            break;
        }
        case FLAG_LAYER:
            if (!parse_int(v, 0, OVERCAST_MAX_LAYERS - 1, &n))
                return fail_usage("--layer \"%s\": expected 0..%d", v, OVERCAST_MAX_LAYERS - 1);
            o->layer = (int)n;
            break;
        case FLAG_SUN_AZ:
            if (!parse_double(v, -360, 360, &o->sun_az_deg))
                return fail_usage("--sun-az \"%s\": expected degrees", v);
            o->sun_set = true;
            break;
        case FLAG_SUN_EL:
            if (!parse_double(v, -90, 90, &o->sun_el_deg))
                return fail_usage("--sun-el \"%s\": expected degrees", v);
            o->sun_set = true;
            break;
        case FLAG_PHASE: {
            static const char *const names[] = {"isotropic", "hg", "two-lobe", "jd",
                                                "hg-draine"};
            static const overcast_phase kinds[] = {OVERCAST_PHASE_ISOTROPIC, OVERCAST_PHASE_HG,
                                                   OVERCAST_PHASE_TWO_LOBE_HG,
                                                   OVERCAST_PHASE_JENDERSIE_DEON,
                                                   OVERCAST_PHASE_HG_DRAINE};
            o->lighting.phase = OVERCAST_PHASE_DEFAULT;
            for (int k = 0; k < 5; k++)
                if (strcmp(v, names[k]) == 0)
                    o->lighting.phase = kinds[k];
            if (o->lighting.phase == OVERCAST_PHASE_DEFAULT)
                return fail_usage("--phase \"%s\": expected isotropic, hg, two-lobe, jd or "
                                  "hg-draine", v);
            break;
        }
        case FLAG_MS: {
            static const char *const names[] = {"octaves", "two-stream", "two-stream-series"};
            o->lighting.multiple_scattering = OVERCAST_MS_DEFAULT;
            for (int k = 0; k < 3; k++)
                if (strcmp(v, names[k]) == 0)
                    o->lighting.multiple_scattering =
                        (overcast_multiple_scattering)(OVERCAST_MS_OCTAVES + k);
            if (o->lighting.multiple_scattering == OVERCAST_MS_DEFAULT)
                return fail_usage("--ms \"%s\": expected octaves, two-stream or "
                                  "two-stream-series", v);
            break;
        }
        case FLAG_PRESET: {
            static const char *const names[] = {"low", "balanced", "high", "seed"};
            o->quality = OVERCAST_QUALITY_DEFAULT;
            for (int k = 0; k < 4; k++)
                if (strcmp(v, names[k]) == 0)
                    o->quality = (overcast_quality)(OVERCAST_QUALITY_LOW + k);
            if (o->quality == OVERCAST_QUALITY_DEFAULT)
                return fail_usage("--preset \"%s\": expected low, balanced, high or seed", v);
            break;
        }
        case FLAG_DIAMETER:
            if (!parse_double(v, 5, 50, &o->lighting.droplet_diameter_um))
                return fail_usage("--diameter \"%s\": expected micrometres 5..50", v);
            break;
        case FLAG_OCTAVES:
            if (!parse_int(v, 1, 16, &n))
                return fail_usage("--octaves \"%s\": expected a whole number 1..16", v);
            o->lighting.octaves = (int)n;
            break;
        case FLAG_STEPS:
            if (!parse_int(v, 1, 2048, &n))
                return fail_usage("--steps \"%s\": expected a whole number 1..2048", v);
            o->lighting.steps = (int)n;
            break;
        case FLAG_LIGHT_STEPS:
            if (!parse_int(v, 1, 64, &n))
                return fail_usage("--light-steps \"%s\": expected a whole number 1..64", v);
            o->lighting.light_steps = (int)n;
            break;
        case FLAG_RENDER_SCALE:
            if (!parse_double(v, 0.1, 1.0, &o->lighting.render_scale))
                return fail_usage("--render-scale \"%s\": expected 0.1..1", v);
            break;
        case FLAG_INTERLEAVE:
            if (!parse_int(v, 1, 4, &n) || n == 3)
                return fail_usage("--interleave \"%s\": expected 1, 2 or 4", v);
            o->lighting.march_interleave = (int)n;
            break;
        case FLAG_SUN_IRRADIANCE:
            if (!parse_rgb(v, o->lighting.sun_irradiance))
                return fail_usage("--sun-irradiance \"%s\": expected R,G,B", v);
            o->lighting.given |= OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE; /* 0,0,0 too */
            break;
        case FLAG_AMBIENT:
            if (!parse_rgb(v, o->lighting.ambient_sky))
                return fail_usage("--ambient \"%s\": expected R,G,B", v);
            o->lighting.given |= OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY; /* 0,0,0 is no sky light */
            break;
        case FLAG_TAA: {
            static const char *const names[] = {"unified", "sliding", "off"};
            o->temporal.mode = OVERCAST_TAA_DEFAULT;
            for (int k = 0; k < 3; k++)
                if (strcmp(v, names[k]) == 0)
                    o->temporal.mode = (overcast_taa_mode)(OVERCAST_TAA_UNIFIED + k);
            if (o->temporal.mode == OVERCAST_TAA_DEFAULT)
                return fail_usage("--taa \"%s\": expected unified, sliding or off", v);
            break;
        }
        case FLAG_TAA_WINDOW:
            if (!parse_int(v, 1, 32, &n))
                return fail_usage("--taa-window \"%s\": expected 1..32 visits", v);
            o->temporal.window = (int)n;
            break;
        case FLAG_WEATHER:
            o->weather = v;
            break;
        case FLAG_TRANSITION:
            if (!parse_double(v, 0, 86400, &o->transition_s))
                return fail_usage("--transition \"%s\": expected seconds 0..86400", v);
            break;
        case FLAG_FLY_TO: {
            char extra;
            if (sscanf(v, "%lf,%lf%c", &o->fly_lat_deg, &o->fly_lon_deg, &extra) != 2 ||
                !(fabs(o->fly_lat_deg) <= 90.0) || !(fabs(o->fly_lon_deg) <= 180.0))
                return fail_usage("--fly-to \"%s\": expected LAT,LON in degrees", v);
            o->fly = true;
            break;
        }
        case FLAG_SPEED:
            if (!parse_double(v, 0, 10000, &o->speed_mps))
                return fail_usage("--speed \"%s\": expected m/s 0..10000", v);
            break;
        case FLAG_FRAME_TIME:
            if (!parse_double(v, 0, 3600, &o->frame_time_s))
                return fail_usage("--frame-time \"%s\": expected seconds 0..3600", v);
            break;
        /* The lighting knobs that are plain numbers: overcast_set_lighting checks their
         * ranges and names the field. A value given on the command line is meant, 0 too. */
        case FLAG_G: knob = &o->lighting.g; given = OVERCAST_LIGHTING_GIVEN_G; break;
        case FLAG_G2: knob = &o->lighting.g2; given = OVERCAST_LIGHTING_GIVEN_G2; break;
        case FLAG_DRAINE_ALPHA:
            knob = &o->lighting.draine_alpha;
            given = OVERCAST_LIGHTING_GIVEN_DRAINE_ALPHA;
            break;
        case FLAG_LOBE_WEIGHT:
            knob = &o->lighting.lobe_weight;
            given = OVERCAST_LIGHTING_GIVEN_LOBE_WEIGHT;
            break;
        case FLAG_OCTAVE_A:
            knob = &o->lighting.octave_extinction;
            given = OVERCAST_LIGHTING_GIVEN_OCTAVE_EXTINCTION;
            break;
        case FLAG_OCTAVE_B:
            knob = &o->lighting.octave_contribution;
            given = OVERCAST_LIGHTING_GIVEN_OCTAVE_CONTRIBUTION;
            break;
        case FLAG_OCTAVE_C:
            knob = &o->lighting.octave_eccentricity;
            given = OVERCAST_LIGHTING_GIVEN_OCTAVE_ECCENTRICITY;
            break;
        case FLAG_GROUND_ALBEDO:
            knob = &o->lighting.ground_albedo;
            given = OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO;
            break;
        case FLAG_LIGHT_STEP: knob = &o->lighting.light_step_m; break;
        case FLAG_LIGHT_GROWTH: knob = &o->lighting.light_step_growth; break;
        case FLAG_STEP_GROWTH: knob = &o->lighting.step_growth_m; break;
        case FLAG_MAX_DISTANCE: knob = &o->lighting.max_distance_m; break;
        default:
            return fail_usage("--%s is in the flag table but not handled", flag_name(c));
        }
        if (knob && !parse_double(v, -1e9, 1e9, knob))
            return fail_usage("--%s \"%s\": expected a number", flag_name(c), v);
        o->lighting.given |= given;
    }
    if (optind < argc)
        return fail_usage("unexpected argument \"%s\"", argv[optind]);
    if (o->headless && o->window)
        return fail_usage("--headless and --window exclude each other");
    return 0;
}

/* ---- the host's own scene ------------------------------------------------------------------ */

static const char *scene_vs =
    "#version 430 core\n"
    "out vec2 ndc;\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;\n"
    "  ndc = p;\n"
    "  gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n";

/* Sky and ground in linear radiance relative to a sun of irradiance 1: a blue sky brighter
 * toward the horizon, ground below the geometric horizon dip of the altitude, the sun's disk
 * (angular radius 0.004675 rad, REFERENCE.md section 7). A stand-in for a simulator's scene. */
static const char *scene_fs =
    "#version 430 core\n"
    "in vec2 ndc;\n"
    "out vec4 colour;\n"
    "uniform vec3 u_right, u_up, u_forward;  // camera basis, ENU\n"
    "uniform vec2 u_tan_half;                 // tan(fov/2) horizontally, vertically\n"
    "uniform vec3 u_sun;                      // toward the sun, ENU\n"
    "uniform float u_dip;                     // sine of the horizon's dip below level\n"
    "void main() {\n"
    "  vec3 d = normalize(u_forward + ndc.x * u_tan_half.x * u_right + ndc.y * u_tan_half.y * u_up);\n"
    "  float h = d.z + u_dip;\n"
    "  vec3 c;\n"
    "  if (h >= 0.0) {\n"
    "    float t = pow(clamp(h, 0.0, 1.0), 0.35);\n"
    "    c = mix(vec3(0.55, 0.65, 0.80), vec3(0.12, 0.25, 0.60), t) * 0.25;\n"
    "    float sun_up = clamp(u_sun.z * 4.0 + 0.4, 0.05, 1.0);\n"
    "    c *= sun_up;\n"
    "    if (dot(d, u_sun) > cos(0.004675)) c = vec3(20.0, 19.0, 17.0);\n"
    "  } else {\n"
    "    c = vec3(0.05, 0.06, 0.035) * clamp(u_sun.z + 0.1, 0.02, 1.0);\n"
    "  }\n"
    "  colour = vec4(c, 1.0);\n"
    "}\n";

static GLuint compile(GLenum stage, const char *src)
{
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "overcast-demo: scene shader: %s\n", log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

static GLuint scene_program(void)
{
    GLuint vs = compile(GL_VERTEX_SHADER, scene_vs), fs = compile(GL_FRAGMENT_SHADER, scene_fs);
    if (!vs || !fs)
        return 0;
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

static void vec_from_angles(double az_deg, double el_deg, float out[3])
{
    out[0] = (float)(sin(az_deg * DEG) * cos(el_deg * DEG));
    out[1] = (float)(cos(az_deg * DEG) * cos(el_deg * DEG));
    out[2] = (float)sin(el_deg * DEG);
}

static void draw_scene(GLuint program, GLuint vao, const options *o, double sun_az,
                       double sun_el, int width, int height)
{
    /* Aviation attitude in East-North-Up, applied to a camera that starts level looking north
     * (right: east, forward: north, up: up): heading psi turns it clockwise about up, pitch theta
     * raises the nose about the right wing, roll phi lowers the right wing about the nose. The
     * rotation's columns are then the camera's right, forward and up. */
    mat4 attitude = GLM_MAT4_IDENTITY_INIT;
    glm_rotate_z(attitude, glm_rad(-(float)o->heading_deg), attitude);
    glm_rotate_x(attitude, glm_rad((float)o->pitch_deg), attitude);
    glm_rotate_y(attitude, glm_rad((float)o->roll_deg), attitude);
    float sun[3];
    vec_from_angles(sun_az, sun_el, sun);
    const double earth_radius_m = 6371000.0;
    double alt = o->alt_m > 0.0 ? o->alt_m : 0.0;
    double dip = sqrt(1.0 - pow(earth_radius_m / (earth_radius_m + alt), 2.0));
    double tv = tan(o->fov_deg * DEG * 0.5);
    glViewport(0, 0, width, height);
    glUseProgram(program);
    glUniform3fv(glGetUniformLocation(program, "u_right"), 1, attitude[0]);
    glUniform3fv(glGetUniformLocation(program, "u_forward"), 1, attitude[1]);
    glUniform3fv(glGetUniformLocation(program, "u_up"), 1, attitude[2]);
    glUniform2f(glGetUniformLocation(program, "u_tan_half"), (float)(tv * width / height),
                (float)tv);
    glUniform3fv(glGetUniformLocation(program, "u_sun"), 1, sun);
    glUniform1f(glGetUniformLocation(program, "u_dip"), (float)dip);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

/* The host's view of the options: the pose and a symmetric perspective projection. */
/* Where the flight is after `distance_m` along the great circle from (lat1, lon1) toward
 * (lat2, lon2) on a sphere of the mean radius, and its course there (degrees). */
static void great_circle(double lat1, double lon1, double lat2, double lon2, double distance_m,
                         double *lat, double *lon, double *course)
{
    const double r = 6371008.8;
    double p1 = lat1 * DEG, p2 = lat2 * DEG, dl = (lon2 - lon1) * DEG;
    double az = atan2(sin(dl) * cos(p2), cos(p1) * sin(p2) - sin(p1) * cos(p2) * cos(dl));
    double d = distance_m / r;
    double p = asin(sin(p1) * cos(d) + cos(p1) * sin(d) * cos(az));
    double l = lon1 * DEG + atan2(sin(az) * sin(d) * cos(p1), cos(d) - sin(p1) * sin(p));
    *lat = p / DEG;
    *lon = remainder(l / DEG, 360.0);
    double back = atan2(sin(lon1 * DEG - l) * cos(p1),
                        cos(p) * sin(p1) - sin(p) * cos(p1) * cos(lon1 * DEG - l));
    *course = fmod(back / DEG + 180.0 + 360.0, 360.0);
}

static overcast_view make_view(const options *o, int width, int height)
{
    overcast_view v;
    memset(&v, 0, sizeof v);
    v.latitude_deg = o->lat_deg;
    v.longitude_deg = o->lon_deg;
    v.height_m = o->alt_m;
    v.heading_deg = o->heading_deg;
    v.pitch_deg = o->pitch_deg;
    v.roll_deg = o->roll_deg;
    /* OpenGL's clip space, right-handed with z in -1..1: cglm's default unless a
     * CGLM_FORCE_* macro changed it. Near 1 m, far 1000 km. */
    _Static_assert(CGLM_CONFIG_CLIP_CONTROL == CGLM_CLIP_CONTROL_RH_NO, "GL clip space");
    mat4 projection;
    glm_perspective(glm_rad((float)o->fov_deg), (float)width / (float)height, 1.0f, 1e6f,
                    projection);
    _Static_assert(sizeof projection == sizeof v.projection, "a mat4 is 16 floats");
    memcpy(v.projection, projection, sizeof v.projection);
    v.viewport[2] = width;
    v.viewport[3] = height;
    return v;
}

/* ---- output -------------------------------------------------------------------------------- */

static uint8_t to_srgb8(float linear)
{
    /* Exposure 4 with Reinhard's curve, then the sRGB transfer function. */
    float x = linear * 4.0f;
    x = x / (1.0f + x);
    float s = x <= 0.0031308f ? 12.92f * x : 1.055f * powf(x, 1.0f / 2.4f) - 0.055f;
    return (uint8_t)lrintf(fminf(fmaxf(s, 0.0f), 1.0f) * 255.0f);
}

/* An image to a file: EXR with every channel, or PNG of the view's main quantity in grey. */
static bool write_image(const char *path, const overcast_image *img)
{
    size_t len = strlen(path);
    if (strcmp(path + len - 4, ".exr") == 0) {
        overcast_message msg;
        overcast_status s = overcast_exr_write(path, img, OVERCAST_EXR_FLOAT, &msg);
        if (s != OVERCAST_OK)
            fprintf(stderr, "overcast-demo: %s: %s\n", overcast_status_string(s), msg.text);
        return s == OVERCAST_OK;
    }
    size_t n = (size_t)img->width * (size_t)img->height;
    uint8_t *rgb = malloc(n * 3);
    if (!rgb)
        return false;
    int field = overcast_image_channel(img, "field"), cov = overcast_image_channel(img, "coverage");
    for (size_t i = 0; i < n; i++) {
        const float *p = img->pixels + i * (size_t)img->channels;
        /* Coverage: the field dim, the footprint bright; density slices: a square root so
         * thin cloud shows. */
        float g = field >= 0 ? 0.35f * p[field] + 0.65f * p[cov]
                             : (overcast_image_channel(img, "layer") >= 0 ? sqrtf(p[0]) : p[0]);
        uint8_t b = (uint8_t)lrintf(fminf(fmaxf(g, 0.0f), 1.0f) * 255.0f);
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = b;
    }
    char err[256];
    bool ok = write_png_rgb8(path, img->width, img->height, rgb, err, sizeof err);
    if (!ok)
        fprintf(stderr, "overcast-demo: cannot write %s: %s\n", path, err);
    free(rgb);
    return ok;
}

static bool write_frame(const options *o, int frame, int width, int height)
{
    size_t n = (size_t)width * (size_t)height;
    float *rgba = malloc(n * 4 * sizeof(float));
    overcast_image img = {0};
    img.width = width;
    img.height = height;
    img.channels = 4;
    img.pixels = malloc(n * 4 * sizeof(float));
    uint8_t *rgb = malloc(n * 3);
    bool ok = rgba && img.pixels && rgb;
    if (ok) {
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba);
        /* GL rows go bottom-up, image rows top-down. */
        for (int y = 0; y < height; y++) {
            const float *src = rgba + (size_t)(height - 1 - y) * (size_t)width * 4;
            memcpy(img.pixels + (size_t)y * (size_t)width * 4, src, (size_t)width * 4 * sizeof(float));
            for (int x = 0; x < width; x++)
                for (int c = 0; c < 3; c++)
                    rgb[((size_t)y * (size_t)width + (size_t)x) * 3 + (size_t)c] =
                        to_srgb8(src[x * 4 + c]);
        }
        char path[4096];
        if (strstr(o->out, "%d"))
            snprintf(path, sizeof path, o->out, frame);
        else
            snprintf(path, sizeof path, "%s", o->out);
        size_t len = strlen(path);
        if (strcmp(path + len - 4, ".exr") == 0) {
            strcpy(img.names[0], "R");
            strcpy(img.names[1], "G");
            strcpy(img.names[2], "B");
            strcpy(img.names[3], "A");
            overcast_message msg;
            overcast_status s = overcast_exr_write(path, &img, OVERCAST_EXR_HALF, &msg);
            if (s != OVERCAST_OK) {
                fprintf(stderr, "overcast-demo: %s: %s\n", overcast_status_string(s), msg.text);
                ok = false;
            }
        } else {
            char err[256];
            if (!write_png_rgb8(path, width, height, rgb, err, sizeof err)) {
                fprintf(stderr, "overcast-demo: cannot write %s: %s\n", path, err);
                ok = false;
            }
        }
        if (ok)
            printf("overcast-demo: wrote %s (%dx%d)\n", path, width, height);
    }
    free(rgba);
    free(img.pixels);
    free(rgb);
    return ok;
}

/* ---- the host loop ------------------------------------------------------------------------- */

static void log_to_stderr(overcast_log_level level, const char *message, void *user)
{
    const options *o = user;
    if (level == OVERCAST_LOG_ERROR || o->verbose)
        fprintf(stderr, "overcast: %s\n", message);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

typedef struct target {
    GLuint fbo, colour;
} target;

static bool target_create(target *t, int width, int height)
{
    glGenTextures(1, &t->colour);
    glBindTexture(GL_TEXTURE_2D, t->colour);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, width, height);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &t->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->colour, 0);
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

/* Sets up the sky for the options; the sky follows the clock at the observer. */
static int sky_setup(overcast_sky *sky, const options *o)
{
    overcast_status s = overcast_set_observer(sky, o->lat_deg, o->lon_deg, o->alt_m);
    if (s == OVERCAST_OK)
        s = overcast_set_time_utc(sky, &o->time);
    if (s == OVERCAST_OK)
        s = overcast_set_layers(sky, o->layers, o->layer_count);
    if (s == OVERCAST_OK)
        s = overcast_set_weather_transition(sky, o->transition_s);
    if (s == OVERCAST_OK && o->weather)
        s = overcast_load_weather(sky, o->weather);
    if (s == OVERCAST_OK && o->sun_set)
        s = overcast_set_sun(sky, o->sun_az_deg, o->sun_el_deg);
    if (s == OVERCAST_OK)
        s = overcast_set_lighting(sky, &o->lighting);
    if (s == OVERCAST_OK)
        s = overcast_set_temporal(sky, &o->temporal);
    if (s != OVERCAST_OK) {
        fprintf(stderr, "overcast-demo: %s\n", overcast_last_error(sky));
        return 1;
    }
    return 0;
}

static int run(const options *o, GLFWwindow *window)
{
    overcast_desc desc = {0};
    desc.log = log_to_stderr;
    desc.log_user = (void *)o;
    desc.seed = o->seed;
    desc.quality = o->quality;
    overcast_sky *sky = NULL;
    overcast_status s = overcast_create(&desc, &sky);
    if (s != OVERCAST_OK) {
        fprintf(stderr, "overcast-demo: overcast_create: %s\n", overcast_status_string(s));
        return 1;
    }
    printf("overcast-demo: %s, %s\n", overcast_renderer(sky), overcast_gl_version(sky));
    int rc = sky_setup(sky, o);
    if (!rc && o->view) {
        overcast_view v = make_view(o, o->width, o->height);
        overcast_image img;
        s = overcast_debug_image(sky, &v, o->view, o->layer, o->width, o->height, NULL, &img);
        if (s != OVERCAST_OK) {
            fprintf(stderr, "overcast-demo: %s\n", overcast_last_error(sky));
            rc = 1;
        } else {
            rc = write_image(o->out, &img) ? 0 : 1;
            if (!rc)
                printf("overcast-demo: wrote %s (%dx%d debug view)\n", o->out, img.width,
                       img.height);
            overcast_image_release(&img, NULL);
        }
        overcast_destroy(sky);
        return rc;
    }
    double sun_az = 0.0, sun_el = 0.0;
    overcast_get_sun(sky, &sun_az, &sun_el);
    printf("overcast-demo: observer %.4f, %.4f, %.0f m; sun azimuth %.2f, elevation %.2f deg\n",
           o->lat_deg, o->lon_deg, o->alt_m, sun_az, sun_el);

    GLuint program = rc ? 0 : scene_program();
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    target t = {0, 0};
    if (!rc && !program)
        rc = 1;
    if (!rc && !window && !target_create(&t, o->width, o->height)) {
        fprintf(stderr, "overcast-demo: cannot make a %dx%d RGBA16F framebuffer\n", o->width,
                o->height);
        rc = 1;
    }
    double start = now_s();
    int frame = 0;
    for (; !rc && (o->frames == 0 || frame < o->frames); frame++) {
        int width = o->width, height = o->height;
        if (window) {
            if (glfwWindowShouldClose(window))
                break;
            glfwGetFramebufferSize(window, &width, &height);
        }
        draw_scene(program, vao, o, sun_az, sun_el, width, height);
        overcast_view view = make_view(o, width, height);
        view.time_s = frame * o->frame_time_s;
        if (o->fly) {
            great_circle(o->lat_deg, o->lon_deg, o->fly_lat_deg, o->fly_lon_deg,
                         o->speed_mps * view.time_s, &view.latitude_deg, &view.longitude_deg,
                         &view.heading_deg);
            if (o->verbose || (o->frames > 10 && frame % (o->frames / 10) == 0))
                printf("overcast-demo: frame %d at %.3f, %.3f, heading %.1f\n", frame,
                       view.latitude_deg, view.longitude_deg, view.heading_deg);
        }
        view.target_framebuffer = window ? 0 : t.fbo;
        if (overcast_render(sky, &view) != OVERCAST_OK) {
            fprintf(stderr, "overcast-demo: %s\n", overcast_last_error(sky));
            rc = 1;
            break;
        }
        bool last = o->frames != 0 && frame == o->frames - 1;
        if (o->out && (strstr(o->out, "%d") || last) && !write_frame(o, frame, width, height))
            rc = 1;
        if (window) {
            glfwSwapBuffers(window);
            glfwPollEvents();
        }
    }
    glFinish();
    double elapsed = now_s() - start;
    if (!rc && frame > 0)
        printf("overcast-demo: %d frame%s, %.2f ms per frame (wall, with capture)\n", frame,
               frame == 1 ? "" : "s", 1e3 * elapsed / frame);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteTextures(1, &t.colour);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
    overcast_destroy(sky);
    return rc;
}

static bool display_present(void)
{
    const char *x = getenv("DISPLAY"), *w = getenv("WAYLAND_DISPLAY");
    return (x && *x) || (w && *w);
}

int main(int argc, char **argv)
{
    options o;
    int rc = parse_options(argc, argv, &o);
    if (rc)
        return rc;
    bool headless = o.headless || (!o.window && !display_present());
    if (!headless && !glfwInit()) {
        if (o.window) {
            fprintf(stderr, "overcast-demo: --window: GLFW cannot open the display\n");
            return 1;
        }
        printf("overcast-demo: no usable display; rendering headless\n");
        headless = true;
    }
    if (headless) {
        if (!o.width) {
            o.width = 320;
            o.height = 180;
        }
        if (!o.frames) { /* until a still view has converged: the window's visits of a texel */
            overcast_lighting l;
            int b = overcast_resolve_lighting(o.quality, &o.lighting, &l, NULL) == OVERCAST_OK
                        ? l.march_interleave : 1;
            o.frames = (o.temporal.window ? o.temporal.window : 8) * b * b;
        }
        if (!o.out)
            o.out = "overcast-demo.png";
        char err[512] = "";
        hgl_context *ctx = hgl_create(HGL_GL_CORE, 4, 3, err, sizeof err);
        if (!ctx) {
            fprintf(stderr, "overcast-demo: no headless OpenGL 4.3 context: %s\n", err);
            return 1;
        }
        printf("overcast-demo: headless (EGL %s platform)\n", hgl_platform(ctx));
        rc = run(&o, NULL);
        hgl_destroy(ctx);
        return rc;
    }
    if (!o.width) {
        o.width = 1280;
        o.height = 720;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow *window = glfwCreateWindow(o.width, o.height, "Overcast", NULL, NULL);
    if (!window) {
        fprintf(stderr, "overcast-demo: GLFW could not create an OpenGL 4.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    rc = run(&o, window);
    glfwDestroyWindow(window);
    glfwTerminate();
    return rc;
}
