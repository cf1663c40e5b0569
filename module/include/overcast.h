/*
 * overcast.h - the public interface of Overcast, a volumetric cloud sky for OpenGL hosts.
 *
 * OVERVIEW
 *
 *   Overcast draws a planet-curved, weather-driven, raymarched cloud layer into a host's OpenGL
 *   renderer (Ford & Sung, "Real-Time Atmospheric Cloud Rendering System", SIBGRAPI 2024, with
 *   Schneider's modelling). A host creates one `overcast_sky` per GL context (or per display
 *   channel), feeds it time, weather and the observer pose, and calls it once per frame.
 *
 *   This header is the whole interface. It is C11 and includes only <stddef.h> and <stdint.h>;
 *   it needs no GL header.
 *
 * WHAT OVERCAST DOES NOT DO
 *
 *   - It creates no window, no GL context and no swap chain, and never makes a context current.
 *     Every call that takes an `overcast_sky` must be made with the sky's GL context current on
 *     the calling thread (the context that was current at `overcast_create`, or one sharing
 *     objects with it).
 *   - It does not load GL for the host and does not require the host to use any loader.
 *   - It keeps no global state: several skies (channels, contexts) live side by side.
 *   - It never aborts or exits, and never writes to stdout/stderr unless the host's log callback
 *     does.
 *
 * HOST INTEGRATION, STEP BY STEP
 *
 *   1. Make a GL 4.3 core (or newer) or OpenGL ES 3.1 (or newer) context current.
 *   2. `overcast_desc desc = {0};` set only what you need (every zero field is its default),
 *      then `overcast_create(&desc, &sky)`. On failure the status says what kind of failure
 *      and `desc.log` has received the message (there is no sky yet to ask).
 *   3. Tell it the time (`overcast_set_time_utc`), the weather (`overcast_set_layers`, and for
 *      the weather of each place `overcast_load_weather`, `overcast_set_weather_grid`,
 *      `overcast_set_regional_layers`) and where the aircraft is (`overcast_set_observer`)
 *      whenever they change.
 *   4. Each frame: render your scene, then hand Overcast the view (`overcast_view`: pose,
 *      projection, viewport, time, your depth texture and target framebuffer) with
 *      `overcast_render`, which draws the clouds into your framebuffer. A host that composites
 *      itself calls `overcast_render_clouds` and reads `overcast_get_cloud_textures`;
 *      `overcast_composite` is the second half of `overcast_render` on its own.
 *      `overcast_view_pixel_direction` tells which ECEF direction Overcast uses for each pixel.
 *   5. `overcast_destroy(sky)` with the context current.
 *
 *   A minimal host is in README.md and tests/host/host.c.
 *
 * GL STATE CONTRACT
 *
 *   A call leaves every piece of GL state it touches as it found it. `overcast_create` and
 *   `overcast_destroy` create and delete GL objects (shaders, programs, textures, buffers) and
 *   touch no binding: the current program, texture, buffer, image and framebuffer bindings
 *   and all capability enables are the host's before and after. Calls that touch more state
 *   list it in their own documentation.
 *
 *   Cost: a call saves only what its passes change, with one glGet query per item
 *   (`overcast_render`: about 63 per frame), and never calls glGetError, so an error the host
 *   has pending stays the host's. A host that keeps its own GL state cache can skip even those
 *   queries with `desc.gl_state = OVERCAST_GL_STATE_RESET`: then nothing is queried and every
 *   item a call touches is left at its GL initial value instead of the host's (the list is at
 *   overcast_gl_state_policy); reset the cache after the call.
 *
 *   Texture units Overcast binds: 0..11 (each with one target, and its sampler binding);
 *   image units 0..1; uniform buffer bindings 0..3 and the generic uniform buffer binding.
 *   With a weather grid or regional layers, a frame also uploads to the weather map: the pixel
 *   unpack state (alignment, row length, image height, skips, the unpack buffer binding) is
 *   saved and restored then too.
 *   overcast_render also sets the draw framebuffer, viewport, vertex array, blend, depth,
 *   cull, scissor, stencil and mask state for its composite.
 *
 * UNITS AND FRAMES
 *
 *   SI units throughout, written in the names (`altitude_m`, `heading_deg`, `sigma_s` in 1/m).
 *   Angles are degrees at this interface and radians inside. Geodetic positions are WGS84
 *   latitude/longitude in degrees and height above the ellipsoid in metres.
 *
 * ERROR REPORTING
 *
 *   Every function that can fail returns an `overcast_status`. No error is fatal; bad input
 *   leaves the object unchanged. The message of the last failure of a sky is kept in the sky
 *   (`overcast_last_error`), and every message, shader compile logs included, goes to the
 *   `log` callback of the desc. Functions that work without a sky (image files) write their
 *   message into an `overcast_message` the caller passes.
 *
 * THREAD SAFETY
 *
 *   An `overcast_sky` may be used from one thread at a time (the thread its GL context is
 *   current on). Different skies may be used from different threads concurrently.
 *   `overcast_status_string` and the image-file functions are safe from any thread.
 */
#ifndef OVERCAST_H
#define OVERCAST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(OVERCAST_SHARED)
#  ifdef OVERCAST_BUILDING
#    define OVERCAST_API __declspec(dllexport)
#  else
#    define OVERCAST_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && defined(OVERCAST_BUILDING)
#  define OVERCAST_API __attribute__((visibility("default")))
#else
#  define OVERCAST_API
#endif

#define OVERCAST_VERSION_MAJOR 0
#define OVERCAST_VERSION_MINOR 1
#define OVERCAST_VERSION_PATCH 0

/* ------------------------------------------------------------------------------------------ */
/* Status codes                                                                                */
/* ------------------------------------------------------------------------------------------ */

/* The result of every fallible call. OVERCAST_OK is 0; every failure is non-zero. */
typedef enum overcast_status {
    OVERCAST_OK = 0,
    /* A parameter is NULL, out of range or not finite; the message names it and its value. */
    OVERCAST_INVALID_ARGUMENT,
    /* The allocator returned NULL. */
    OVERCAST_OUT_OF_MEMORY,
    /* No current context, a context too old or missing a needed limit, or a GL call failed. */
    OVERCAST_GL_ERROR,
    /* A shader failed to load, compile or link; the log names the file and line. */
    OVERCAST_SHADER_ERROR,
    /* A file could not be opened, read or written. */
    OVERCAST_IO_ERROR,
    /* A file was read but is malformed, truncated or of an unsupported kind. */
    OVERCAST_FORMAT_ERROR
} overcast_status;

/* A constant English name for a status ("OVERCAST_GL_ERROR: GL context or call failed"); never
 * NULL, also for values outside the enum. Thread-safe; the string lives forever. */
OVERCAST_API const char *overcast_status_string(overcast_status status);

/* A message buffer for calls that have no sky to keep their error in. */
typedef struct overcast_message {
    char text[512];
} overcast_message;

/* ------------------------------------------------------------------------------------------ */
/* Host hooks: logging and memory                                                              */
/* ------------------------------------------------------------------------------------------ */

typedef enum overcast_log_level {
    OVERCAST_LOG_ERROR = 0,
    OVERCAST_LOG_WARNING,
    OVERCAST_LOG_INFO
} overcast_log_level;

/* Receives every message: errors (also kept for `overcast_last_error`), warnings, and shader
 * compile logs with file names and line numbers of the shader sources. `message` is valid only
 * during the call. Called on the thread that made the Overcast call. */
typedef void (*overcast_log_fn)(overcast_log_level level, const char *message, void *user);

/* Memory hooks. Either both functions are set, or both are NULL (then malloc/free are used).
 * `alloc` returns memory aligned for any C type (as malloc does) or NULL on failure, which
 * Overcast reports as OVERCAST_OUT_OF_MEMORY. `free` is never called with NULL. Every byte
 * Overcast itself allocates goes through these hooks; its dependencies (the GL driver,
 * OpenEXRCore's internal buffers) use their own allocators, because their interfaces give no
 * way to pass a user pointer without global state. */
typedef struct overcast_allocator {
    void *(*alloc)(size_t size, void *user);
    void (*free)(void *ptr, void *user);
    void *user;
} overcast_allocator;

/* ------------------------------------------------------------------------------------------ */
/* The sky                                                                                     */
/* ------------------------------------------------------------------------------------------ */

/* Quality preset. 0 is the default (BALANCED). The knobs behind each preset are documented in
 * README.md; they are chosen from the error-against-time chart of the benchmark. */
typedef enum overcast_quality {
    OVERCAST_QUALITY_DEFAULT = 0,
    OVERCAST_QUALITY_LOW,
    OVERCAST_QUALITY_BALANCED,
    OVERCAST_QUALITY_HIGH,
    /* The settings of the seed's public code (Ford & Sung's main scene). */
    OVERCAST_QUALITY_SEED
} overcast_quality;

/* How Overcast treats the host's GL state (GL STATE CONTRACT above). 0 is the default
 * (RESTORE). */
typedef enum overcast_gl_state_policy {
    OVERCAST_GL_STATE_DEFAULT = 0,  /* RESTORE */
    /* Every call queries what it will change and puts it back afterwards. */
    OVERCAST_GL_STATE_RESTORE,
    /* No queries: every item a call changes is left at GL's initial value (program 0;
     * texture, sampler, image, buffer, framebuffer and vertex array bindings 0 with active
     * texture unit 0; blend, depth test, cull face, scissor and stencil tests disabled;
     * blend equation ADD, functions ONE/ZERO; colour and depth masks all true; pack and
     * unpack alignment 4, row lengths, image height and skips 0), except the viewport, which a composite
     * leaves at the view's. For hosts whose renderer caches GL state and resets its cache
     * after foreign GL code (as sokol_gfx's sg_reset_state_cache does). */
    OVERCAST_GL_STATE_RESET
} overcast_gl_state_policy;

/* Which fields of an overcast_desc were set on purpose where 0 is a real value. */
enum {
    OVERCAST_DESC_GIVEN_SEED = 1 << 0   /* desc.seed is used as given, 0 included */
};

/* Creation parameters. Zero-initialise (`overcast_desc d = {0};`): every zero field means its
 * default. Where 0 is also a real value (the seed), `given` says the field was set on purpose.
 * Nothing in the desc is referenced after `overcast_create` returns, except the log
 * callback, the allocator functions and their user pointers, which must stay valid until
 * `overcast_destroy`. */
typedef struct overcast_desc {
    /* Message sink. Default NULL: messages are only kept for `overcast_last_error`. */
    overcast_log_fn log;
    void *log_user;

    /* Memory hooks. Default: malloc and free. */
    overcast_allocator allocator;

    /* Quality preset. Default OVERCAST_QUALITY_BALANCED. */
    overcast_quality quality;

    /* Seed of every procedural field (noise, procedural coverage). The same seed, weather and
     * time give the same clouds in every channel and on every run. 0 without
     * OVERCAST_DESC_GIVEN_SEED in `given` means the default, seed 1; with it, seed 0. */
    uint32_t seed;

    /* OVERCAST_DESC_GIVEN_* flags. */
    unsigned given;

    /* How calls treat the host's GL state. Default OVERCAST_GL_STATE_RESTORE. */
    overcast_gl_state_policy gl_state;

    /* Development override: a directory searched first for every shader file by name
     * (e.g. "phase.glsl"); files not found there come from the copy embedded at build time.
     * Default NULL: embedded shaders only. The string is copied. */
    const char *shader_dir;
} overcast_desc;

/* The opaque sky object. One per context or display channel. */
typedef struct overcast_sky overcast_sky;

/* Creates a sky in the GL context current on the calling thread.
 *
 *   desc     creation parameters, may be NULL for all defaults.
 *   out_sky  receives the new sky; set to NULL on failure. Must not be NULL.
 *
 * Checks the context first: OpenGL 4.3 or newer, or OpenGL ES 3.1 or newer, with compute
 * shaders and the limits Overcast needs (compute work group of 8x8 invocations, 4 image
 * units in compute shaders, 3D textures of 128^3, float colour buffers on ES). Then it
 * compiles its shaders and generates the cloud noise from desc.seed on the GPU (0.5-0.9 s
 * on Mesa llvmpipe with 2 CPU cores; no GPU timing has been measured yet).
 *
 * Every program, table and texture a frame uses that does not depend on the viewport is
 * made here (a frame at a new viewport size makes the cloud textures for it; no other frame
 * allocates memory or creates a GL object).
 *
 * Returns OVERCAST_OK; OVERCAST_INVALID_ARGUMENT (out_sky NULL, only one allocator hook set,
 * unknown quality, gl_state or given bit); OVERCAST_GL_ERROR (no current context, or too old: the message says which
 * version or limit is missing, e.g. "OpenGL 3.3 ... needs 4.3 core or ES 3.1");
 * OVERCAST_SHADER_ERROR (a shader failed; the log has the file and line);
 * OVERCAST_OUT_OF_MEMORY. On failure nothing is left allocated and no GL object remains; the
 * reason went to desc->log. Touches no GL binding (see the GL state contract). */
OVERCAST_API overcast_status overcast_create(const overcast_desc *desc, overcast_sky **out_sky);

/* Destroys a sky and every GL object it made. Needs the sky's context current. NULL is a
 * no-op. After it returns every byte allocated through desc.allocator has been freed. */
OVERCAST_API void overcast_destroy(overcast_sky *sky);

/* The message of the most recent failure of a call on `sky` ("" when none failed). For a NULL
 * sky, a fixed message saying so. The string stays valid until the next call on the sky. */
OVERCAST_API const char *overcast_last_error(const overcast_sky *sky);

/* The renderer string of the sky's context, as GL reported it at creation
 * (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"), and its version string. Valid for the sky's life. */
OVERCAST_API const char *overcast_renderer(const overcast_sky *sky);
OVERCAST_API const char *overcast_gl_version(const overcast_sky *sky);

/* ------------------------------------------------------------------------------------------ */
/* Observer and sun                                                                            */
/* ------------------------------------------------------------------------------------------ */

/* A UTC instant, proleptic Gregorian calendar. `second` may reach 60.x for a leap second. */
typedef struct overcast_utc {
    int year;       /* 1..9999 (the sun is accurate to about 0.01 deg in 1901..2099) */
    int month;      /* 1..12 */
    int day;        /* 1..days of the month */
    int hour;       /* 0..23 */
    int minute;     /* 0..59 */
    double second;  /* [0, 61) */
} overcast_utc;

/* Sets where the observer (the host's aircraft) is: WGS84 latitude (north positive, -90..90),
 * longitude (east positive, any finite value, wrapped into [-180, 180)) in degrees, height
 * above the ellipsoid in metres (-1000..1e6). overcast_get_sun reports the sun as seen from
 * here; the weather around the observer will follow it. Rendering never moves the observer:
 * each view is lit by the sun seen from its own camera (overcast_set_sun, overcast_render).
 * The default observer is (0, 0, 0).
 * Returns OVERCAST_OK, or OVERCAST_INVALID_ARGUMENT naming the bad parameter and value (then
 * nothing changes). No GL calls. */
OVERCAST_API overcast_status overcast_set_observer(overcast_sky *sky, double latitude_deg,
                                                   double longitude_deg, double height_m);

/* Sets the simulation clock. From then on the sun follows the clock and the observer: its
 * apparent position (NOAA/Meeus solar equations with standard-atmosphere refraction, about
 * 0.01 deg in 1901..2099) is recomputed whenever the time or the observer changes.
 * Returns OVERCAST_OK, or OVERCAST_INVALID_ARGUMENT naming the bad field ("utc.month = 13:
 * must be 1..12"; then nothing changes). No GL calls. */
OVERCAST_API overcast_status overcast_set_time_utc(overcast_sky *sky, const overcast_utc *utc);

/* Places the sun by hand, overriding the clock until the next overcast_set_time_utc: azimuth
 * clockwise from true north (any finite value, wrapped into [0, 360)) and apparent elevation
 * (-90..90), degrees. A view is lit with the sun at this azimuth and elevation in the horizon
 * frame of its own camera (with the clock, by the sun the clock puts over the camera). The
 * default, before either call, is azimuth 135, elevation 45. Returns OVERCAST_OK or
 * OVERCAST_INVALID_ARGUMENT. No GL calls. */
OVERCAST_API overcast_status overcast_set_sun(overcast_sky *sky, double azimuth_deg,
                                              double elevation_deg);

/* Where the sun is for the observer (overcast_set_observer; a render does not change it),
 * so that a host lights its terrain the same way:
 * azimuth clockwise from true north in [0, 360) and apparent elevation in [-90, 90], degrees
 * (negative: below the horizon). Either output may be NULL. Returns OVERCAST_OK, or
 * OVERCAST_INVALID_ARGUMENT for a NULL sky. */
OVERCAST_API overcast_status overcast_get_sun(const overcast_sky *sky, double *azimuth_deg,
                                              double *elevation_deg);

/* ------------------------------------------------------------------------------------------ */
/* Cloud layers                                                                                */
/* ------------------------------------------------------------------------------------------ */

/* Cloud types, numbered as CIGI's Weather Control packet numbers them (SISO-STD-013). Each
 * has a height profile (density by height within its layer, README "Cloud types"); the three
 * cirriform types share one thin high profile. */
typedef enum overcast_cloud_type {
    OVERCAST_CLOUD_NONE = 0,
    OVERCAST_CLOUD_ALTOCUMULUS = 1,
    OVERCAST_CLOUD_ALTOSTRATUS = 2,
    OVERCAST_CLOUD_CIRROCUMULUS = 3,
    OVERCAST_CLOUD_CIRROSTRATUS = 4,
    OVERCAST_CLOUD_CIRRUS = 5,
    OVERCAST_CLOUD_CUMULONIMBUS = 6,
    OVERCAST_CLOUD_CUMULUS = 7,
    OVERCAST_CLOUD_NIMBOSTRATUS = 8,
    OVERCAST_CLOUD_STRATOCUMULUS = 9,
    OVERCAST_CLOUD_STRATUS = 10
} overcast_cloud_type;

#define OVERCAST_MAX_LAYERS 4

/* One cloud layer, CIGI-like: a shell between base_m and base_m + thickness_m above the
 * ellipsoid (concentric with the planet), filled to `coverage` with clouds of `type`. */
typedef struct overcast_layer {
    overcast_cloud_type type;   /* NONE: the layer is off */
    double coverage;            /* fraction of the sky covered, seen from below: 0..1
                                   (oktas / 8; 1 is overcast without holes) */
    double base_m;              /* base height above the ellipsoid, -500..20000 m */
    double thickness_m;         /* 10..20000 m; base + thickness <= 25000 m */
    double wind_speed_mps;      /* 0..150 m/s, at the base */
    double wind_from_deg;       /* meteorological: the direction the wind blows from,
                                   clockwise from true north */
    /* Uniform layer mode: when > 0, the layer is a homogeneous slab of this extinction
     * (1/m, up to 1) filling its whole shell: no coverage map, profile or noise (the idealised
     * stratus deck, with closed-form answers to compare renderers on). 0: the cloud model. */
    double extinction_per_m;
    /* Single-scattering albedo of the layer's medium, 0..1. 0 without
     * OVERCAST_LAYER_GIVEN_ALBEDO in `given` means the default, 0.999 (water droplets at
     * visible wavelengths absorb almost nothing); with it, a black medium. */
    double albedo;
    /* OVERCAST_LAYER_GIVEN_* flags. */
    unsigned given;
} overcast_layer;

/* Which fields of an overcast_layer were set on purpose where 0 is a real value. */
enum {
    OVERCAST_LAYER_GIVEN_ALBEDO = 1 << 0
};

/* Sets the cloud layers, replacing all earlier ones. `count` 0..OVERCAST_MAX_LAYERS (0 clears
 * the sky); `layers` may be NULL when count is 0. Layers may come in any order but must not
 * overlap in height. The array is copied.
 * Returns OVERCAST_OK or OVERCAST_INVALID_ARGUMENT, naming the layer, field and value
 * ("layers[1].coverage = 1.5: must be 0..1"); then the earlier layers stay. No GL calls. */
OVERCAST_API overcast_status overcast_set_layers(overcast_sky *sky, const overcast_layer *layers,
                                                 int count);

/* The current layers: copies up to `capacity` of them into `out` and returns how many there
 * are (0..OVERCAST_MAX_LAYERS), or -1 for a NULL sky. */
OVERCAST_API int overcast_get_layers(const overcast_sky *sky, overcast_layer *out, int capacity);

/* The English name of a cloud type ("cumulus"); "unknown" outside the enum. */
OVERCAST_API const char *overcast_cloud_type_name(overcast_cloud_type type);

/* ------------------------------------------------------------------------------------------ */
/* Geographic weather: grids, files, regions                                                   */
/* ------------------------------------------------------------------------------------------ */

/*
 * The weather is composed per point from a stack of sources, into the layer slots (slot k is
 * layer k everywhere; README "Weather" has the whole story and the type table):
 *   1. the global layers (overcast_set_layers), the same everywhere;
 *   2. one weather grid (overcast_set_weather_grid or overcast_load_weather): inside its
 *      extent its slots replace the global layers; it fades into them over `edge_m` outside
 *      its edge and around missing (NaN) points;
 *   3. regional layer sets (overcast_set_regional_layers), in index order: inside a circle they
 *      replace everything below, fading over a transition band.
 * Slots blend one by one: coverage linearly, base, top and type weighted by coverage.
 * With a grid or a region the sky draws through a weather map around the camera: geographic
 * tiles (0.7 deg, resampled from the sources) resampled into a 256 x 256 texture of 5 km
 * texels, refreshed one texel line per frame as the aircraft flies (README "Weather map").
 * A change replaces the weather at the next frame, or blends in over
 * overcast_set_weather_transition seconds of view time. Winds stay the global layers': slot
 * k's clouds drift with layer k's wind wherever slot k's weather comes from.
 * Uniform-slab layers (extinction_per_m > 0) are global only: they cannot be combined with a
 * grid or regions. None of these calls makes GL calls.
 */

#define OVERCAST_MAX_REGIONS 16

/* A circle on the globe: full weight within radius_m of the centre (geodesic distance on the
 * mean sphere, R = 6371 km), falling smoothly to 0 over transition_m beyond it. */
typedef struct overcast_region {
    double latitude_deg, longitude_deg;
    double radius_m;            /* 0..20000 km */
    double transition_m;        /* 0..20000 km */
} overcast_region;

/* Sets regional layer set `index` (0..OVERCAST_MAX_REGIONS-1): `layers` (checked as
 * overcast_set_layers checks them) over `where`. `where` NULL or count 0 removes the set.
 * Returns OVERCAST_OK or OVERCAST_INVALID_ARGUMENT naming the field ("where.radius_m = -1:
 * must be 0..2e7"); then nothing changes. */
OVERCAST_API overcast_status overcast_set_regional_layers(overcast_sky *sky, int index,
                                                          const overcast_region *where,
                                                          const overcast_layer *layers,
                                                          int count);

/* Units of a grid's values. */
typedef enum overcast_coverage_unit {
    OVERCAST_COVERAGE_FRACTION = 0,     /* 0..1 */
    OVERCAST_COVERAGE_PERCENT = 1       /* 0..100 */
} overcast_coverage_unit;

typedef enum overcast_height_unit {
    OVERCAST_HEIGHT_METRES = 0,         /* above the ellipsoid, -500..25000 */
    OVERCAST_HEIGHT_PASCALS = 1         /* pressure, 1000..110000 Pa, to height by the ICAO
                                           standard atmosphere */
} overcast_height_unit;

/* What a grid layer is, which picks its default heights and how its type follows from the
 * values when `type` is NONE (README "Weather", the type table). */
typedef enum overcast_grid_role {
    OVERCAST_GRID_LOW = 0,              /* default 800..1800 m */
    OVERCAST_GRID_MIDDLE,               /* 3000..4500 m */
    OVERCAST_GRID_HIGH,                 /* 8000..9500 m */
    OVERCAST_GRID_CONVECTIVE,           /* 1000..8000 m */
    OVERCAST_GRID_TOTAL                 /* total cloud cover alone: 1000..2200 m */
} overcast_grid_role;

/* One layer of a grid: ni * nj values each, value (i, j) (column i, row j) at [j * ni + i]. */
typedef struct overcast_grid_layer {
    const float *coverage;              /* required; NaN: missing */
    const float *base;                  /* NULL or NaN: the role's default */
    const float *top;
    overcast_cloud_type type;           /* NONE: by the role's rule */
    overcast_grid_role role;
} overcast_grid_layer;

/* A regular latitude/longitude grid of the host's. Rows run from lat_first_deg to
 * lat_last_deg (north to south or south to north), columns eastward from lon_first_deg to
 * lon_last_deg in either convention (-180..180 or 0..360; a last below the first crosses the
 * antimeridian). A grid whose columns close the circle (ni steps of 360 / ni) wraps. */
typedef struct overcast_weather_grid {
    int ni, nj;                         /* columns, rows: 2..65536 each, ni * nj <= 2^26 */
    double lat_first_deg, lat_last_deg;
    double lon_first_deg, lon_last_deg;
    overcast_coverage_unit coverage_unit;
    overcast_height_unit height_unit;
    /* Optional, ni * nj values 0..1: how convective the air is (e.g. CAPE / 1000 J/kg,
     * clamped); it turns low layers cumuliform and convective ones into cumulonimbus. */
    const float *convective;
    double edge_m;                      /* fade band outside the extent; 0: 100 km */
    int layer_count;                    /* 1..OVERCAST_MAX_LAYERS */
    overcast_grid_layer layers[OVERCAST_MAX_LAYERS]; /* layer k fills slot k */
} overcast_weather_grid;

/* Sets the weather grid (NULL removes it), copying the values. Every field is checked:
 * OVERCAST_INVALID_ARGUMENT names it and its value ("grid.layers[1].coverage[4410] = 140:
 * must be 0..100 (%)"); then the weather stays as it was. */
OVERCAST_API overcast_status overcast_set_weather_grid(overcast_sky *sky,
                                                       const overcast_weather_grid *grid);

/* Loads the weather grid from a file: GRIB edition 1 or 2 (through ecCodes: regular
 * lat/lon, reduced Gaussian and any grid ecCodes geolocates; NCEP's low, middle, high,
 * convective and boundary-layer cloud covers with their bottom and top pressures and CAPE,
 * or total cloud cover alone, identified by their GRIB parameters) or an EXR weather tile
 * (overcast_save_weather_exr's layout: README "EXR weather"). Returns OVERCAST_OK,
 * OVERCAST_INVALID_ARGUMENT, OVERCAST_IO_ERROR, OVERCAST_FORMAT_ERROR (not GRIB or EXR,
 * truncated, corrupt, no cloud field) or OVERCAST_OUT_OF_MEMORY, with the reason in the
 * log and overcast_last_error; on failure the weather stays as it was. */
OVERCAST_API overcast_status overcast_load_weather(overcast_sky *sky, const char *path);

/* How long (seconds of view time) a change of the weather takes to blend in; 0 (the
 * default): the next frame shows it. 0..86400. */
OVERCAST_API overcast_status overcast_set_weather_transition(overcast_sky *sky, double seconds);

/* The weather the sky uses at a point, per slot. */
typedef struct overcast_weather_sample {
    struct {
        overcast_cloud_type type;       /* NONE: no cloud in this slot here */
        double coverage;                /* 0..1 */
        double base_m, top_m;           /* above the ellipsoid */
    } layer[OVERCAST_MAX_LAYERS];
    int layer_count;                    /* slots that have cloud somewhere: 0..MAX_LAYERS */
} overcast_weather_sample;

/* The weather at (latitude, longitude) in degrees, composed exactly from the sources: the
 * weather set, or with a transition time the weather the sky still draws (a change is built
 * over frames, then blended in: the blend of old and new). The weather map on the GPU holds it
 * resampled at 5 km. OVERCAST_INVALID_ARGUMENT for a latitude outside -90..90 or a
 * non-finite value. */
OVERCAST_API overcast_status overcast_sample_weather(const overcast_sky *sky, double latitude_deg,
                                                     double longitude_deg,
                                                     overcast_weather_sample *out);

/* ------------------------------------------------------------------------------------------ */
/* The view: observer pose, projection, viewport                                               */
/* ------------------------------------------------------------------------------------------ */

/*
 * How the camera's pose is given. 0 is the default (GEODETIC).
 *
 * GEODETIC: position as WGS84 latitude, longitude, height above the ellipsoid; attitude as
 * aviation angles in the local East-North-Up frame at the camera:
 *
 *     angle          zero                    positive                 range at the API
 *     heading_deg    nose to true north      clockwise seen from above (090 = east)   any finite
 *     pitch_deg      nose level              nose up                  -90..90
 *     roll_deg       wings level             right wing down          -180..180
 *
 *   applied in that order (yaw, then pitch about the new right axis, then roll about the
 *   nose): forward = (sin h cos p, cos h cos p, sin p) in (east, north, up).
 *
 * ECEF: `camera_to_ecef`, a rigid 4x4 matrix in double, column-major as OpenGL stores
 *   matrices: columns 0, 1, 2 are the camera's right, up and backward (the camera looks down
 *   its -Z, as in OpenGL eye space) unit vectors in ECEF, column 3 its position in ECEF metres,
 *   row 3 is (0, 0, 0, 1). For hosts that keep their world in ECEF.
 */
typedef enum overcast_pose_kind {
    OVERCAST_POSE_GEODETIC = 0,
    OVERCAST_POSE_ECEF
} overcast_pose_kind;

/* How the host's depth texture stores depth. 0 is the default (GL). For the
 * projection-based kinds, Overcast inverts the view's own projection, so symmetric, off-axis,
 * infinite and reversed-Z projections all work. */
typedef enum overcast_depth_kind {
    /* Window depth in [0, 1] from NDC z in [-1, 1] (OpenGL's default glDepthRange, glClipControl
     * GL_NEGATIVE_ONE_TO_ONE). */
    OVERCAST_DEPTH_GL = 0,
    /* Window depth equals NDC z in [0, 1] (glClipControl GL_ZERO_TO_ONE; reversed-Z hosts use
     * this with their reversed projection). */
    OVERCAST_DEPTH_ZERO_TO_ONE,
    /* Logarithmic depth written by the host's shaders (see log_depth_c, log_depth_far_m). */
    OVERCAST_DEPTH_LOGARITHMIC
} overcast_depth_kind;

/* One channel's view for one frame. Zero-initialise, then fill the pose, projection and
 * viewport; nothing in it is referenced after the call it is passed to returns. */
typedef struct overcast_view {
    overcast_pose_kind pose;

    /* GEODETIC pose (see overcast_pose_kind). */
    double latitude_deg;        /* -90..90 */
    double longitude_deg;       /* any finite value */
    double height_m;            /* above the WGS84 ellipsoid, -1000..1e6 */
    double heading_deg;         /* any finite value */
    double pitch_deg;           /* -90..90 */
    double roll_deg;            /* -180..180 */

    /* ECEF pose: camera-to-ECEF, column-major, metres (see overcast_pose_kind). */
    double camera_to_ecef[16];

    /* The host's projection matrix, column-major (OpenGL's layout), eye space to clip space,
     * eye space looking down -Z. Any perspective projection: symmetric or off-axis (several
     * display channels), finite or infinite far plane, GL [-1, 1] or [0, 1] depth, reversed-Z.
     * Orthographic projections are refused. */
    float projection[16];

    /* The target rectangle in pixels, origin at the bottom left (glViewport's convention):
     * x, y, width >= 1, height >= 1. Pixel (i, j) covers [x + i, x + i + 1) x [y + j, y + j + 1). */
    int viewport[4];

    /* Simulation time in seconds (any origin, finite): drives wind and cloud evolution. The
     * wind's drift v t is formed in double and folded into each texture's period, so clouds
     * keep millimetre precision while v t < 1e12 m (30,000 years at 1 m/s); beyond, they are
     * still finite, only no longer continuous in time. */
    double time_s;

    /* The host's scene depth, so clouds behind terrain and models stay hidden: a GL texture
     * name (GL_TEXTURE_2D, a depth or single-channel float format, sized like the viewport)
     * or 0 for none (clouds over everything). How its values map to distance is `depth`. */
    unsigned depth_texture;
    overcast_depth_kind depth;
    /* For OVERCAST_DEPTH_LOGARITHMIC: the constant C and the far distance F (m) of
     * depth = log(C w + 1) / log(C F + 1), w the eye-space distance along -Z. */
    double log_depth_c;
    double log_depth_far_m;

    /* The framebuffer overcast_render composites into (0: the default framebuffer); it is
     * drawn into within `viewport`. */
    unsigned target_framebuffer;
} overcast_view;

/* The direction, as a unit ECEF vector, of the ray through window position (px, py) (pixel
 * centres at half-integers, origin bottom left, as gl_FragCoord) of `view` — exactly the
 * direction Overcast marches for that pixel, so a host can check its conventions against it.
 * Returns OVERCAST_OK or OVERCAST_INVALID_ARGUMENT (the message, in `msg` if not NULL, names
 * the view field and its value: "view.pitch_deg = 95: must be -90..90"). No GL calls; no sky
 * needed; thread-safe. */
OVERCAST_API overcast_status overcast_view_pixel_direction(const overcast_view *view, double px,
                                                           double py, double out_ecef[3],
                                                           overcast_message *msg);

/* ------------------------------------------------------------------------------------------ */
/* Lighting and rendering                                                                      */
/* ------------------------------------------------------------------------------------------ */

/* Single-scattering phase functions. 0 is the default: Jendersie-d'Eon at the droplet
 * diameter (20 um unless set). */
typedef enum overcast_phase {
    OVERCAST_PHASE_DEFAULT = 0,
    OVERCAST_PHASE_ISOTROPIC,
    OVERCAST_PHASE_HG,              /* Henyey-Greenstein, asymmetry g */
    OVERCAST_PHASE_TWO_LOBE_HG,     /* (1 - w) HG(g) + w HG(g2) */
    OVERCAST_PHASE_JENDERSIE_DEON,  /* HG + Draine fitted to Mie for droplet_diameter_um */
    OVERCAST_PHASE_HG_DRAINE        /* (1 - w) HG(g) + w Draine(g2, draine_alpha), w the
                                       lobe_weight: a hand-set blend (the seed's code) */
} overcast_phase;

/* How light that has scattered more than once is found (README "Multiple scattering").
 * 0 is the preset's choice. */
typedef enum overcast_multiple_scattering {
    OVERCAST_MS_DEFAULT = 0,
    OVERCAST_MS_OCTAVES,            /* the seed's: Wrenninge's octave sum of the sunlight plus
                                       a height-fraction ambient of sky and ground light */
    OVERCAST_MS_TWO_STREAM,         /* each sample in a local plane-parallel slab: the
                                       delta-Eddington two-stream field of sun, sky and ground
                                       (exact depths in uniform layers, estimated in shaped
                                       clouds), the forward peak's sunlight along the sun */
    OVERCAST_MS_TWO_STREAM_SERIES   /* the same with the forward-scattered sunlight spread
                                       around the sun order by order (the presets' choice) */
} overcast_multiple_scattering;

/* Which fields of an overcast_lighting were set on purpose where 0 is a real value: a field
 * whose flag is in `given` is used as it is, 0 included (g = 0, no ambient light, a black
 * ground); a zero field without its flag takes the preset's value. */
enum {
    OVERCAST_LIGHTING_GIVEN_G = 1 << 0,
    OVERCAST_LIGHTING_GIVEN_G2 = 1 << 1,
    OVERCAST_LIGHTING_GIVEN_LOBE_WEIGHT = 1 << 2,
    OVERCAST_LIGHTING_GIVEN_DRAINE_ALPHA = 1 << 3,
    OVERCAST_LIGHTING_GIVEN_OCTAVE_EXTINCTION = 1 << 4,
    OVERCAST_LIGHTING_GIVEN_OCTAVE_CONTRIBUTION = 1 << 5,
    OVERCAST_LIGHTING_GIVEN_OCTAVE_ECCENTRICITY = 1 << 6,
    OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE = 1 << 7,   /* all three channels */
    OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY = 1 << 8,      /* all three channels */
    OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO = 1 << 9,
    OVERCAST_LIGHTING_GIVEN_MAX_CLOUD_TEXELS = 1 << 10, /* 0 with it: no cap */
    OVERCAST_LIGHTING_GIVEN_LOD_DISTANCE = 1 << 11      /* 0 with it: no level of detail */
};

/* How clouds are lit and marched. Zero-initialise; every zero field takes the value of the
 * sky's quality preset (desc.quality; README "Presets" lists them; the defaults below are
 * BALANCED's), unless `given` says 0 is meant. Fields whose range excludes 0 (steps, octaves,
 * distances, the render scale) need no flag. */
typedef struct overcast_lighting {
    overcast_phase phase;
    double droplet_diameter_um;     /* 5..50; default 20 (the seed's diameter) */
    double g;                       /* HG asymmetry, -0.99..0.99; default 0.8 */
    double g2;                      /* second lobe; default -0.3 */
    double lobe_weight;             /* weight of the second lobe, 0..1; default 0.25 */
    double draine_alpha;            /* HG_DRAINE: Draine's alpha, 0..100; default 27.113694
                                       (the d = 20 um fit) */
    overcast_multiple_scattering multiple_scattering; /* default TWO_STREAM_SERIES (the
                                       seed preset: OCTAVES); the octave and ambient fields
                                       below act only under OCTAVES */
    int octaves;                    /* Wrenninge octaves N, 1..16; default 8 */
    double octave_extinction;       /* a in [0, 1]; default 0.5 (a <= b keeps energy; not
                                       enforced: one of the seed's presets has a > b) */
    double octave_contribution;     /* b in [0, 1]; default 0.65 (fitted to the path
                                       tracer before its repair, README "Presets") */
    double octave_eccentricity;     /* c in [0, 1]; default 0.5 */
    double sun_irradiance[3];       /* linear RGB; default (1, 1, 1): output radiance is then
                                       relative to a sun of irradiance 1 */
    double ambient_sky[3];          /* sky radiance lighting the clouds, each 0..1e6;
                                       default (0.05, 0.07, 0.11) x sun, a clear blue sky;
                                       (0, 0, 0) with its flag: none */
    double ground_albedo;           /* 0..1; default 0.15 (lights cloud bases from below);
                                       0 with its flag: no ground light */
    int steps;                      /* primary march samples across a layer's thickness
                                       near the camera, 4..2048; default 96 */
    double step_growth_m;           /* distance at which the primary step has doubled (it
                                       grows linearly with distance), 100..1e8 m; default
                                       8 km; 1e8 is uniform steps */
    int light_steps;                /* samples toward the sun, 1..64; default 12 */
    double light_step_m;            /* first light step, metres, 1..10000; default 30;
                                       growing steps (growth > 1) are lengthened where they
                                       would end inside the shaped layers (a low sun); fixed
                                       ones (growth 1, the seed preset's) stay as set */
    double light_step_growth;       /* each light step is this times the one before, 1..4;
                                       default 1.4 */
    double max_distance_m;          /* march no farther; default 300 km. Overcast also stops
                                       where the highest layer's top meets the horizon seen
                                       from the camera (nothing beyond it can be seen) */
    double render_scale;            /* cloud resolution relative to the viewport, 0.1..1;
                                       default 1 */
    int march_interleave;           /* reduced-rate marching, b = 1, 2 or 4: each frame marches
                                       one texel of every b x b block of the cloud texture (all,
                                       1/4, 1/16 of them, in the 4 x 4 Bayer order) and the
                                       TAA rebuilds the rest from the window (overcast_temporal);
                                       default 4 (low: 2, high and seed: 1) */
    double max_cloud_texels;        /* the cloud texture holds at most this many texels: the
                                       render scale is lowered to fit (a 4K or 1080p view gets
                                       upsampled clouds at a bounded cost and memory); 0..2^26;
                                       default 921600 = 1280 x 720 (low: 640 x 360; high and
                                       seed: no cap, as 0 with its flag) */
    double lod_distance_m;          /* level of detail: a sample farther than this from the
                                       camera skips the detail erosion and takes half the light
                                       steps; 0..1e7 m, 0 never (the presets' default: the
                                       benchmark's chart did not show it worth its error) */
    unsigned given;                 /* OVERCAST_LIGHTING_GIVEN_* flags */
} overcast_lighting;

/* Sets the lighting and march settings; NULL restores every default. Returns OVERCAST_OK or
 * OVERCAST_INVALID_ARGUMENT naming the field ("lighting.octaves = 40: must be 1..16"), then
 * nothing changes. No GL calls. */
OVERCAST_API overcast_status overcast_set_lighting(overcast_sky *sky,
                                                   const overcast_lighting *lighting);

/* The lighting in use, every default filled in (the preset's values where the host gave
 * none) and every OVERCAST_LIGHTING_GIVEN_* flag set, so that it can be set again as it is.
 * Returns OVERCAST_OK, or OVERCAST_INVALID_ARGUMENT for a NULL sky or out. */
OVERCAST_API overcast_status overcast_get_lighting(const overcast_sky *sky,
                                                   overcast_lighting *out);

/* What `lighting` (NULL: all defaults) resolves to under preset `quality`, as
 * overcast_get_lighting would report it for a sky of that quality: for a host that switches
 * presets without a new sky (set the result with overcast_set_lighting). Returns OVERCAST_OK,
 * or OVERCAST_INVALID_ARGUMENT naming the field (in `msg`, which may be NULL) or an unknown
 * quality; then *out is untouched. No sky, no GL; thread-safe. */
OVERCAST_API overcast_status overcast_resolve_lighting(overcast_quality quality,
                                                       const overcast_lighting *lighting,
                                                       overcast_lighting *out,
                                                       overcast_message *msg);

/* Temporal anti-aliasing (the seed's "Unified TAA"). Each frame k samples differently: the
 * primary ray of every pixel starts at the pixel's blue-noise offset shifted by the N-rooks
 * offset of k mod N (one sample per row and column of an N x N sub-pixel grid over N frames),
 * and every march step (and light step) is split into N frame segments, frame k sampling
 * inside segment k mod N where blue noise says. The frames are combined:
 *  - UNIFIED (the default): the mean of the last N frames (a sliding window), each frame
 *    seen from this one: a frame rendered from exactly this view (camera, projection, sun,
 *    lighting) is read as it is, so a still view gets the exact mean; any other is
 *    reprojected through this frame's cloud distance and the camera it was rendered from
 *    (and the wind's drift since), dropped where it lands off its image, behind its camera
 *    or (near, opaque texels) at a distance that disagrees, and clipped to this frame's
 *    neighbourhood (variance clipping in YCoCg). One formula for still and moving views, so
 *    stopping and starting do not pop. A camera cut (a jump farther than cut_distance_m or a
 *    turn of more than cut_angle_deg in one frame, a jump in time across which the wind carried
 *    the clouds farther than cut_distance_m, a new viewport or render scale, or
 *    overcast_reset_history) starts again from the current frame alone.
 *  - SLIDING_WINDOW: the seed's plain window, the mean of the last N frames whatever moved
 *    (it ghosts on a moving camera; kept to compare with).
 *  - OFF: every frame stands alone (N = 1 sampling, still jittered from frame to frame).
 * Under reduced-rate marching (lighting.march_interleave b > 1) each frame marches one texel of
 * every b x b block and the result is a per-texel history instead of the window: a texel this
 * frame marched takes its sample with weight 1 / n (n its visits so far), the others keep the
 * history; a still view reads it as it is (and converges to the mean of every visit since it
 * stood still), a moving one reprojects it through the cloud distance, clips it to this frame's
 * neighbourhood and holds n to N (SLIDING_WINDOW: holds n to N and reads it as it is, whatever
 * moved); where there is no history (a cut, newly seen) this frame's
 * own marched texels interpolated stand in. A sky whose layers hold no cloud (every one a shaped
 * layer of coverage 0) shows the clear sky and then skips both passes.
 * One history per sky: a host drawing several views (channels, mirrors) uses a sky each.
 * Memory at the cloud resolution W x H: N x 12 + 12 bytes per texel marching every texel,
 * 12 / b^2 + 36 bytes per texel under interleave b (overcast_get_memory reports it). */
typedef enum overcast_taa_mode {
    OVERCAST_TAA_DEFAULT = 0,       /* UNIFIED */
    OVERCAST_TAA_UNIFIED,
    OVERCAST_TAA_SLIDING_WINDOW,
    OVERCAST_TAA_OFF
} overcast_taa_mode;

typedef struct overcast_temporal {
    overcast_taa_mode mode;
    int window;                     /* N, the visits of each texel the result averages, 1..32;
                                       default 8 (the seed's). Marching every texel (lighting.
                                       march_interleave 1) that is the last N frames, a sliding
                                       window; marching one texel in b^2, a history that a
                                       moving view holds to N visits (N b^2 frames) and a still
                                       one lets grow (the mean of every visit since it stood
                                       still) */
    double cut_distance_m;          /* a camera jump this far in one frame resets the history;
                                       1..1e7; default 1000 (a jet at 600 m/s moves 20 m per
                                       frame at 30 Hz) */
    double cut_angle_deg;           /* a view turn this large in one frame resets it; 1..180;
                                       default 30 */
    double clip_gamma;              /* variance clipping half-width in standard deviations,
                                       0.25..16; default 6. Salvi's 1.25 suits noise-free
                                       frames; here each frame samples one segment of every
                                       step, its neighbourhood is noisy, and a tight box
                                       would clip the window to that noise (a moving view
                                       then shimmers 9 % from frame to frame, 1.5 % at 6) */
} overcast_temporal;

/* Sets the temporal anti-aliasing; NULL restores the defaults. A new mode or window resets
 * the history. Returns OVERCAST_OK or OVERCAST_INVALID_ARGUMENT naming the field
 * ("temporal.window = 40: must be 1..32"), then nothing changes. No GL calls. */
OVERCAST_API overcast_status overcast_set_temporal(overcast_sky *sky,
                                                   const overcast_temporal *temporal);

/* Forgets the history: the next frame shows only itself (call it on a scene change the camera
 * pose does not show, e.g. a new weather). No GL calls; NULL is a no-op. */
OVERCAST_API void overcast_reset_history(overcast_sky *sky);

/* Renders the clouds of `view` into the sky's cloud textures (overcast_get_cloud_textures),
 * limited by the host's depth: the cloud pass at the render scale, then the temporal
 * anti-aliasing. Each call is one frame of the TAA (overcast_temporal). Needs no target
 * framebuffer. The first call at a viewport size (times the render scale) creates the cloud
 * textures for it; every later call allocates nothing and creates no GL object.
 * GL state: changes, and restores (GL STATE CONTRACT), the current program, texture units
 * 0..11 (on each one target: 3D on 0 and 1, 2D array on 4, 7, 8, 10 and 11, 2D on the
 * others; and its sampler binding) and the active texture unit, image units 0..1, uniform buffer bindings
 * 0..3 and the generic uniform buffer binding.
 * Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT (bad view: the message names the field; a
 * depth texture GL does not know), OVERCAST_GL_ERROR (cloud textures that cannot be created).
 * A refused view changes nothing, and no GL error is left behind. */
OVERCAST_API overcast_status overcast_render_clouds(overcast_sky *sky,
                                                    const overcast_view *view);

/* Composites the last overcast_render_clouds over the host's colour in
 * view->target_framebuffer within view->viewport: out = clouds + host * transmittance
 * (premultiplied; destination alpha untouched), bilinearly upsampled from the render scale.
 * Only the view's viewport and target framebuffer are used (the rest must still be valid).
 * GL state: changes, and restores, the current program, texture unit 9 (2D, and its sampler)
 * and the active texture unit, the draw framebuffer, viewport, vertex array, the enables of
 * blend, depth test, cull face, scissor and stencil tests, blend equations and functions,
 * colour and depth masks. Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT (no clouds rendered
 * yet; a bad view; a target framebuffer that is not one or is incomplete, such as framebuffer
 * 0 in a context without a surface: then nothing is drawn). */
OVERCAST_API overcast_status overcast_composite(overcast_sky *sky, const overcast_view *view);

/* overcast_render_clouds and overcast_composite of the same view in one call (one save and
 * restore of the state both change). Call it after the host drew its opaque scene. The
 * target is checked first: when the call fails, nothing is drawn and the TAA has not
 * advanced. */
OVERCAST_API overcast_status overcast_render(overcast_sky *sky, const overcast_view *view);

/* Does what a view at a new place needs before its first frame, without rendering: moves the
 * anchor frame when the camera went far and remakes the local weather maps there, so that
 * the next frame does not pay for it (after a teleport, at load time), and takes the weather
 * map's step for the view's time (a frame's share of resampling, a transition's progress).
 * The TAA is not advanced. GL state: as overcast_render_clouds, restored. Returns OVERCAST_OK or
 * OVERCAST_INVALID_ARGUMENT (bad view, named). */
OVERCAST_API overcast_status overcast_prepare(overcast_sky *sky, const overcast_view *view);

/* The GPU memory a sky holds, by resource, in bytes (texture sizes from their dimensions and
 * formats, mip chains included; what a driver adds for alignment is not known to it). */
typedef struct overcast_memory {
    size_t noise_bytes;             /* the tileable noise: 128^3 and 32^3 RGBA8, 128^2 curl */
    size_t maps_bytes;              /* coverage and type maps (512^2 x 4 RGBA16F), profiles */
    size_t weather_map_bytes;       /* the weather map (256^2 x 10 RGBA16F), made at the first
                                       frame with mapped weather; 0 before */
    size_t taa_window_bytes;        /* the TAA ring: N frames of the cloud target over the
                                       march interleave, RGBA16F + R32F */
    size_t cloud_textures_bytes;    /* the result and its distance, RGBA16F + R32F */
    size_t other_bytes;             /* blue noise, uniform blocks */
    size_t total_bytes;
} overcast_memory;

/* What the last frames cost and did. */
typedef struct overcast_stats {
    double clouds_ms;               /* GPU time of the cloud pass of the latest frame whose
                                       timestamps are in (one frame behind, never waited for;
                                       0 after a frame that needed no pass); -1 where the
                                       context has no timestamps (GLES) or none is in yet */
    double taa_ms;                  /* its temporal anti-aliasing pass */
    double composite_ms;            /* its composite (0 when it had none) */
    long texels_marched;            /* cloud texels the cloud pass marched that frame */
    long texels;                    /* of the cloud texture */
    long frames_skipped;            /* frames that needed no pass (a clear sky), since create */
} overcast_stats;

/* Fills `out` (OVERCAST_INVALID_ARGUMENT for a NULL sky or out). No GL calls. */
OVERCAST_API overcast_status overcast_get_stats(const overcast_sky *sky, overcast_stats *out);

/* Fills `out` with the memory in use now (the cloud textures exist after the first render at
 * a size). Returns OVERCAST_OK, or OVERCAST_INVALID_ARGUMENT for a NULL sky or out. No GL
 * calls. */
OVERCAST_API overcast_status overcast_get_memory(const overcast_sky *sky, overcast_memory *out);

/* The cloud textures of the last overcast_render_clouds (or overcast_render), for a host that
 * composites itself:
 * `radiance` (GL_TEXTURE_2D RGBA16F, after the temporal anti-aliasing: linear premultiplied
 * radiance in RGB, transmittance in A; sample it with texelFetch or a nearest/linear sampler
 * where the context filters float textures) and `distance` (R32F: the current frame's
 * transmittance-weighted mean distance to the clouds in metres, 0 where the sky is clear),
 * both `width` x `height` (the viewport times the render scale).
 * Owned by the sky; their contents change with the next render and the names stay valid
 * until a render at another size or overcast_destroy. Any output may be NULL. Returns
 * OVERCAST_OK, or OVERCAST_INVALID_ARGUMENT before the first render. */
OVERCAST_API overcast_status overcast_get_cloud_textures(const overcast_sky *sky,
                                                         unsigned *radiance, unsigned *distance,
                                                         int *width, int *height);

/* ------------------------------------------------------------------------------------------ */
/* Weather from station reports (METAR)                                                        */
/* ------------------------------------------------------------------------------------------ */

/* Turns the sky condition of a METAR or SPECI station report into cloud layers for
 * overcast_set_layers: the layers a pilot reading "FEW015 SCT040CB BKN100" expects.
 *
 *   report               the report as transmitted: upper case, groups separated by
 *                        whitespace, optionally ended by '=' (anything after it is ignored).
 *                        Must not be NULL or empty. Read during the call only, never changed,
 *                        not referenced after it returns.
 *   station_elevation_m  height of the station above the WGS84 ellipsoid, metres, -500..9000.
 *                        Published aerodrome elevations are above mean sea level: a host adds
 *                        the geoid undulation there (e.g. from GeographicLib's Geoid class) or
 *                        accepts its error, up to about 100 m.
 *   out                  receives the layers, sorted by base. Must not be NULL.
 *   capacity             how many layers `out` holds, >= 0. At most OVERCAST_MAX_LAYERS are
 *                        written whatever it is.
 *   count                receives the number of layers written: 0..min(capacity, 4); 0 on
 *                        failure. Must not be NULL.
 *   msg                  may be NULL. On success: the layers and a note for every group
 *                        skipped or dropped and for an ignored trend ("2 layers: FEW015
 *                        cumulonimbus, BKN100 altocumulus; dropped SCT040: ..."); on failure:
 *                        the reason, naming the parameter or the token.
 *
 * Which groups are read: the report's sky condition groups after its day-time group (ddhhmmZ;
 * without one, after a leading METAR/SPECI/COR/AUTO and station identifier), up to RMK or the
 * first trend (TEMPO, BECMG, NOSIG, INTER, PROBnn, FMnnnn): remarks and trends may name clouds
 * too, but those are not observed. Other groups (wind, visibility, weather, temperature,
 * pressure) are skipped. A group's base hhh is in hundreds of feet above the station; a
 * layer's base is station_elevation_m + hhh x 30.48 m.
 *
 *   group                     coverage  type (h: base above the station)  typical thickness
 *   FEW|SCT|BKN|OVC hhh CB    as below  cumulonimbus                      8000 m
 *   FEW|SCT|BKN|OVC hhh TCU   as below  cumulus (towering)                5000 m
 *   VV hhh                    1         stratus (sky obscured)             400 m
 *   FEW hhh, SCT hhh          1.5/8,    h < 300 m: stratus                 400 m
 *                             3.5/8     300..2000 m: cumulus              1500 m
 *                                       2000..6000 m: altocumulus          500 m
 *                                       >= 6000 m: cirrus                  500 m
 *   BKN hhh                   6/8       h < 300 m: stratus                 400 m
 *                                       300..2000 m: stratocumulus         600 m
 *                                       2000..6000 m: altocumulus          500 m
 *                                       >= 6000 m: cirrostratus           1000 m
 *   OVC hhh                   1         h < 300 m: stratus                 400 m
 *                                       300..2000 m: stratocumulus         600 m
 *                                       2000..6000 m: altostratus         1500 m
 *                                       >= 6000 m: cirrostratus           1000 m
 *   SKC, CLR, NSC, NCD        no layer (no cloud)
 *   CAVOK                     no layer (no cloud below 5000 ft, no CB or TCU)
 *
 * Coverage is the middle of the amount's okta range (FEW 1-2, SCT 3-4, BKN 5-7, OVC 8). The
 * heights are the WMO International Cloud Atlas's étages; the sources of every number are in
 * module/src/weather/metar.c. A type suffix /// (not observed) reads as no suffix. Each layer
 * has its type's typical thickness, shortened to end at least 100 m below the next layer's base
 * (layers must not overlap), never thinner than 50 m, its top at most 25000 m. Wind, extinction
 * and albedo stay 0 (the model's cloud, the default albedo): a station's surface wind is not
 * the wind at a layer.
 *
 * What is left out, with a note in msg and OVERCAST_OK: groups whose base or amount is not
 * known (BKN///, VV///, ///CB, //////), whose base is above 20000 m; and, when there are more
 * groups than layers (a METAR may report six, Overcast has four, `out` may hold fewer), the
 * ones ranked last: CB and TCU first, then the larger coverage, then the lower base. A group
 * whose base is within 150 m of a kept layer's is dropped too (the kept layer covers it). A
 * report without sky condition groups (a NIL report, or only wind and visibility) gives 0
 * layers and says so.
 *
 * Returns OVERCAST_OK; OVERCAST_INVALID_ARGUMENT (report NULL or empty, out or count NULL,
 * capacity < 0, station_elevation_m not finite or out of range: the message names it);
 * OVERCAST_FORMAT_ERROR (a token that starts like a sky condition group but is none, e.g.
 * "BKN02", "OVC0200", "SCT0A0", "FEWCB", the message naming the token and its position; more
 * than 16 cloud groups; a TAF, which is a forecast). On failure nothing is written to `out`.
 * Every set of layers it returns passes overcast_set_layers' checks.
 * No sky, no GL, no allocation, no global state: thread-safe, callable from any thread. */
OVERCAST_API overcast_status overcast_layers_from_metar(const char *report,
                                                        double station_elevation_m,
                                                        overcast_layer *out, int capacity,
                                                        int *count, overcast_message *msg);

/* ------------------------------------------------------------------------------------------ */
/* Debug views                                                                                 */
/* ------------------------------------------------------------------------------------------ */

#define OVERCAST_IMAGE_MAX_CHANNELS 16
#define OVERCAST_CHANNEL_NAME_MAX 32
#define OVERCAST_IMAGE_MAX_ATTRIBUTES 16

/* A float image with named channels: captures (R, G, B, A), reference images, and weather
 * tiles (e.g. "coverage", "type"). Pixels are interleaved per pixel in channel order, rows
 * from the top of the image down: pixel (x, y) channel c is
 * pixels[(y * width + x) * channels + c]. */
typedef struct overcast_image {
    int width;                   /* pixels, >= 1 */
    int height;                  /* pixels, >= 1 */
    int channels;                /* 1..OVERCAST_IMAGE_MAX_CHANNELS */
    char names[OVERCAST_IMAGE_MAX_CHANNELS][OVERCAST_CHANNEL_NAME_MAX]; /* non-empty, unique */
    float *pixels;               /* width * height * channels floats */
    /* Numeric header attributes (EXR "double"), e.g. a weather tile's geographic bounds:
     * written by overcast_exr_write, and read back by overcast_exr_read (file attributes of
     * type double or float that are not OpenEXR's own, the first OVERCAST_IMAGE_MAX_ATTRIBUTES
     * in file order). Names are non-empty and unique. */
    int attribute_count;         /* 0..OVERCAST_IMAGE_MAX_ATTRIBUTES */
    char attribute_names[OVERCAST_IMAGE_MAX_ATTRIBUTES][OVERCAST_CHANNEL_NAME_MAX];
    double attribute_values[OVERCAST_IMAGE_MAX_ATTRIBUTES];
} overcast_image;

/* The value of image attribute `name` into *value: 1 when found, else 0 (value untouched). */
OVERCAST_API int overcast_image_attribute(const overcast_image *image, const char *name,
                                          double *value);

/* What a developer looks at first when clouds look wrong. 0 is not a view. */
typedef enum overcast_debug_view {
    /* A layer's coverage map around the anchor (512 x 512 texels of 500 m, north up, east
     * right): channel "field" the uniformised coverage field u, channel "coverage" the
     * footprint kappa for the layer's coverage (0 no cloud .. 1 full). */
    OVERCAST_DEBUG_COVERAGE = 1,
    /* A layer's type map, same grid: "type" the type field t and "row" the height-profile
     * row it selects (clouds.h table). */
    OVERCAST_DEBUG_TYPE,
    /* The height-gradient table: x height fraction 0..1 left to right, y profile row top
     * (stratus) to bottom (cirriform), channel "density". Needs no layer. */
    OVERCAST_DEBUG_PROFILE,
    /* A vertical slice of the density through the camera along its heading: y altitude from
     * the lowest layer's base (bottom row) to the highest top, 5 % margins; x distance
     * centred on the camera at the same metres per pixel (2 to 200 km across);
     * channels "density" (0..1), "layer" (index + 1, 0 none), "extinction" (1/m). */
    OVERCAST_DEBUG_DENSITY,
    /* The weather map around the camera (README "Weather map"): 256 x 256 texels of 5 km in
     * the map frame's axes (north and east of its origin, up and right), for weather slot
     * `layer` (0..3): channels "coverage", "base_m", "top_m" and "row" (the type's mean
     * height-gradient row). Needs a weather grid or regional layers (mapped weather). */
    OVERCAST_DEBUG_WEATHER
} overcast_debug_view;

/* Renders a debug view into a new image (float, channels named as listed above) of `width` x
 * `height` pixels (1..4096; the map views ignore them and use the map's own 512 x 512).
 * `view` gives the camera (for DENSITY, and the anchor of the maps; may be NULL for
 * PROFILE); `layer` indexes the layers as set (COVERAGE, TYPE). `allocator` may be NULL; free
 * the image with overcast_image_release and the same allocator.
 * Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT (unknown view, bad size or layer, bad view:
 * the message names it), OVERCAST_OUT_OF_MEMORY, OVERCAST_GL_ERROR. Leaves the host's GL state
 * as it was. */
OVERCAST_API overcast_status overcast_debug_image(overcast_sky *sky, const overcast_view *view,
                                                  overcast_debug_view kind, int layer,
                                                  int width, int height,
                                                  const overcast_allocator *allocator,
                                                  overcast_image *out);

/* ------------------------------------------------------------------------------------------ */
/* Images and OpenEXR files                                                                    */
/* ------------------------------------------------------------------------------------------ */


/* How samples are stored in a written EXR file. 0 is the default (FLOAT). */
typedef enum overcast_exr_pixel {
    OVERCAST_EXR_DEFAULT = 0,
    OVERCAST_EXR_FLOAT,          /* 32-bit float: exact */
    OVERCAST_EXR_HALF            /* 16-bit half: 11 significant bits, range +-65504 */
} overcast_exr_pixel;

/* Writes `image` to a scanline OpenEXR file at `path` (ZIP compression, one part, channels
 * named as in the image). Values outside the half range are clamped when writing HALF.
 * Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT (bad image field: the message names it),
 * or OVERCAST_IO_ERROR. `msg` may be NULL; it receives the reason of a failure. */
OVERCAST_API overcast_status overcast_exr_write(const char *path, const overcast_image *image,
                                                overcast_exr_pixel pixel,
                                                overcast_message *msg);

/* Reads the first part of an OpenEXR file (scanline or tiled; half, float or uint channels,
 * all converted to float) into `out`. Channels keep the file's order, which OpenEXR sorts by
 * name. `allocator` may be NULL (malloc/free); the pixels are released with
 * `overcast_image_release` and the same allocator.
 * Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT, OVERCAST_IO_ERROR (cannot open),
 * OVERCAST_FORMAT_ERROR (not EXR, truncated, corrupted, deep or subsampled data, too many
 * channels), OVERCAST_OUT_OF_MEMORY. On failure `out` holds no memory. */
OVERCAST_API overcast_status overcast_exr_read(const char *path,
                                               const overcast_allocator *allocator,
                                               overcast_image *out, overcast_message *msg);

/* Frees the pixels of an image filled by `overcast_exr_read` and zeroes it. NULL is a no-op. */
OVERCAST_API void overcast_image_release(overcast_image *image,
                                         const overcast_allocator *allocator);

/* Index of the channel called `name` in `image`, or -1. */
OVERCAST_API int overcast_image_channel(const overcast_image *image, const char *name);

#ifdef __cplusplus
}
#endif

#endif /* OVERCAST_H */
