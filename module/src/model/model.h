/*
 * model.h - the cloud model on the GPU: the resources model.c keeps for a sky (noise,
 * height-gradient table, coverage/type maps, the layers' uniform block), how it follows the
 * weather and the anchor, and how a pass binds it for shaders/model/density.glsl.
 */
#ifndef OVERCAST_MODEL_H
#define OVERCAST_MODEL_H

#include "frame/frame.h"
#include "gl/shader.h"
#include "model/weather_map.h"
#include "weather/weather.h"

#include <stddef.h>

/* Map texels per side and their size: 512 x 500 m covers 256 km around the anchor, the
 * distance at which a layer at 2 km meets the horizon seen from 3 km. */
#define OVC_MAP_TEXEL_M 500.0

/* Standard deviation of the coverage field F (weather_map.comp.glsl) over the sphere,
 * measured (tests/test_density.c prints it): 0.1342..0.1374 over seeds 1, 2 and 3, two maps
 * each (it is a property of the noise design, not of the seed). */
#define OVC_COVERAGE_FIELD_SIGMA 0.136

/* Width of the soft coverage edge, in uniformised field units: the outer 12 % of each cloud's
 * footprint thins out, where the noise carves the shapes. */
#define OVC_COVERAGE_EDGE 0.12f

/* Coverage calibration (tests/test_sky_fraction.c builds and checks it). u > 1 - g on a
 * fraction g of the ground, but the noise erodes each footprint's edge, so the sky fraction of
 * columns thicker than 0.1 falls short of g. The table holds, for c = k/16, the footprint
 * fraction g that gives sky fraction c, measured with the uncalibrated threshold (seeds 1 and
 * 2, 154 km squares): one row for water clouds (their erosion is alike), one for the thin
 * cirriform row. */
typedef float ovc_calibration[2][OVC_CALIBRATION_STEPS + 1];
extern const ovc_calibration ovc_coverage_calibration;
/* g(c) = c: the threshold 1 - c, the field's own fraction (what the calibration is measured
 * against). */
extern const ovc_calibration ovc_coverage_identity;

/* The threshold on the uniformised coverage field u for a layer of coverage c whose type's
 * rows end at `row_hi`, from calibration table `table`: 1 - g(c). */
float ovc_coverage_threshold(const ovc_calibration *table, double coverage, float row_hi);

/* The footprint kappa of a layer where the field is u, for threshold theta: the C twin of
 * density.glsl's layer_coverage. */
float ovc_coverage_kappa(float u, double coverage, float theta);

/* The C mirror of model/layers.glsl's struct OvcLayer and block OvcLayers, field for field. */
typedef struct ovc_layer_block {
    float base_m, top_m, inv_thickness, coverage;
    float row_lo, row_hi, extinction, threshold;
    vec3 wind_offset_m;         /* noise-coordinate displacement by the wind, ECEF axes, folded */
    float edge;                 /* width of the soft coverage edge, field units */
    vec3 wind_dir;              /* unit downwind, ECEF axes */
    float skew_m;               /* how far tops lean downwind */
    float map_drift_m[2];       /* the maps' wind drift since they were made, anchor east/north */
    float map_texel_m, map_half_m;
    int32_t map_layer;          /* the maps' array layer */
    float dome;                 /* 0 flat-topped sheet .. 1 heaped domes */
    float albedo;               /* single-scattering albedo */
    int32_t uniform_slab;       /* 1: a homogeneous slab of `extinction` filling the shell */
} ovc_layer_block;

/* A weather map generation as the shaders see it (layers.glsl OvcWeatherGen). */
typedef struct ovc_wmap_gen_block {
    vec4 to_map[3];             /* anchor ENU axes -> map ENU axes, std140 mat3 columns */
    vec3 anchor_in_map_m;
    float radius_m;
    float window_min_m[2];
    float inv_extent;
    float weight;
    int32_t layer0;
    int32_t pad[3];
} ovc_wmap_gen_block;

typedef struct ovc_layers_block {
    ovc_layer_block layer[OVC_MAX_LAYERS];
    int32_t count;
    int32_t weather_mapped;     /* 1: the layers are slots of the weather map */
    float wmap_texel_m;
    int32_t pad0;
    ovc_wmap_gen_block wgen[2];
    float calibration[40];      /* g(k/16), k = 0..16: water at [0..16], cirriform at [20..36] */
    float row_extinction[8];
    float row_dome[8];
} ovc_layers_block;

_Static_assert(OVC_MAX_LAYERS == OVERCAST_MAX_LAYERS, "interface.h: OVC_MAX_LAYERS");
_Static_assert(offsetof(ovc_layer_block, wind_offset_m) == 32, "std140 OvcLayer");
_Static_assert(offsetof(ovc_layer_block, map_drift_m) == 64, "std140 OvcLayer");
_Static_assert(sizeof(ovc_layer_block) == 96, "std140 OvcLayer");
_Static_assert(offsetof(ovc_layers_block, count) == 384, "std140 OvcLayers");
_Static_assert(sizeof(ovc_wmap_gen_block) == 96, "std140 OvcWeatherGen");
_Static_assert(offsetof(ovc_layers_block, wgen) == 400, "std140 OvcLayers");
_Static_assert(offsetof(ovc_layers_block, calibration) == 592, "std140 OvcLayers");
_Static_assert(offsetof(ovc_layers_block, row_extinction) == 752, "std140 OvcLayers");
_Static_assert(sizeof(ovc_layers_block) == 816, "std140 OvcLayers");

/* Extinction of density 1 for each profile row (1/m): cloud-interior visibility of 50-130 m
 * for water clouds (3.9 / sigma); the cirriform row gives a 600 m ice layer an optical depth
 * near 1, as typical cirrus has. */
extern const float ovc_row_extinction[OVC_PROFILE_ROWS];

/* The cloud model's GPU resources and what they were made for. */
typedef struct ovc_model {
    GLuint noise_base;      /* 3D, 128^3 RGBA8: Perlin-Worley and Worley fBm (noise.h) */
    GLuint noise_detail;    /* 3D, 32^3 RGBA8: Worley fBm */
    GLuint noise_curl;      /* 2D, 128^2 RGBA8: curl vectors */
    GLuint profile;         /* 2D, 128 x 8 R16F: the height-gradient table (clouds.h) */
    GLuint maps;            /* 2D array, 512^2 x 4 RGBA16F: coverage (R), type (G) per layer */
    GLuint maps_max;        /* 2D array, 128^2 x 4 RGBA16F: each 2 km cell's largest coverage
                               field value (R), for empty-space skipping */
    GLuint maps_max_program; /* model/maps_max.comp.glsl */
    GLint maps_max_layer;   /* its u_layer */
    GLuint weather_map;     /* 2D array, 256^2 x 10 RGBA16F: the weather map's generations,
                               made at the first frame with mapped weather (0 before) */
    GLuint weather_program; /* model/weather_map.comp.glsl */
    GLint weather_uniforms[10];
    uint32_t seed;
    const ovc_calibration *calibration; /* the coverage calibration in use */
    unsigned maps_anchor;   /* anchor.recentres when the maps were made (0: never) */
    unsigned maps_version;  /* weather version the maps were made for; maps_valid says whether */
    bool maps_valid;
    double maps_time_s;     /* view time the maps were made at: they hold the weather field
                               advected by each layer's wind until then */
    bool wind_frame_set;    /* wind_to_ecef holds the ENU frame winds are defined in */
    double wind_to_ecef[9];
    ovc_layers_block block; /* what the layers block holds now */
    ovc_wmap wmap;          /* the weather map's CPU side */
    bool wmap_updated;      /* wmap_time_s holds the time of the last update */
    double wmap_time_s;
    unsigned wmap_version;  /* weather version of the last update */
    bool mapped;            /* the block draws the weather map */
} ovc_model;

/* Creates the model's resources (noise from `seed`, the profile table, the maps texture, the
 * layers block, the maps program) in the current context. Leaves the host's GL state as
 * env->policy says and, on failure, nothing allocated; reports through `core`. */
overcast_status ovc_model_create(ovc_model *m, ovc_core *core, const ovc_shader_env *env,
                                 uint32_t seed);
void ovc_model_destroy(ovc_model *m);

/* Fills the layers block for `weather` around `anchor` at frame time f->time_s (wind
 * displacement, map drift). */
void ovc_layers_block_fill(const ovc_model *m, const ovc_weather *weather,
                           const ovc_anchor *anchor, const ovc_frame *f, ovc_layers_block *out);

/* Brings the model up to date with the frame: the weather map (once per view time: its
 * budget of resampling and the uploads), the coverage/type maps when the anchor moved, the
 * weather changed or the wind carried them too far, and the layers block. Returns whether
 * what the weather map shows changed (new texels in sight, a transition's step), which the
 * TAA is told. Failures (the weather map's memory or texture) go to `core`'s log and leave
 * the global layers drawn. GL state it changes (the caller's guard covers
 * ovc_model_scope): the current program, image unit OVC_IMAGE_MAPS, the generic uniform
 * buffer binding, unit OVC_UNIT_WEATHER_MAP and the unpack state. */
bool ovc_model_update(ovc_model *m, ovc_core *core, const ovc_weather *weather,
                      const ovc_anchor *anchor, const ovc_frame *f);

/* Binds what density.glsl reads besides the frame block: the layers block at OVC_UBO_LAYERS
 * and the textures at OVC_UNIT_NOISE_BASE .. OVC_UNIT_MAPS. */
void ovc_model_bind(const ovc_model *m);

/* The GL scope ovc_model_update and ovc_model_bind change for `weather`, to join a caller's
 * guard. */
void ovc_model_scope(const ovc_model *m, const ovc_weather *weather, ovc_gl_scope *scope);

#endif
