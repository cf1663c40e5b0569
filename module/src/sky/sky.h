/*
 * sky.h - the sky object: the subsystems it composes, and the steps a frame is made of, which
 * the public calls (sky/draw.c) and tools built on the library (the ground-truth tracer in
 * truth/, tests) share. The top of the include graph: nothing in the library includes it but
 * the sky's own files.
 */
#ifndef OVERCAST_SKY_H
#define OVERCAST_SKY_H

#include "composite/composite.h"
#include "core/core.h"
#include "frame/frame.h"
#include "gl/shader.h"
#include "model/model.h"
#include "render/render.h"
#include "temporal/temporal.h"
#include "weather/weather.h"

/* Where the sun is: hand-set, or from the clock (then azimuth/elevation are the clock's at
 * the observer, kept current). */
typedef struct ovc_sun_setting {
    bool from_clock;
    overcast_utc utc;
    double azimuth_deg;         /* apparent, [0, 360) */
    double elevation_deg;
} ovc_sun_setting;

/* Timestamps of a frame: before the cloud pass, after it, after the TAA, after the composite. */
#define OVC_TIMESTAMPS 4

/* Room for the four uniform blocks at offsets aligned to at most 256 bytes (the largest
 * GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT GL allows). */
#define OVC_CONSTANTS_MAX (4 * 256 + sizeof(ovc_frame_block) + sizeof(ovc_layers_block) + \
                           sizeof(ovc_render_block) + sizeof(ovc_temporal_block))

struct overcast_sky {
    ovc_core core;
    overcast_quality quality;       /* resolved */
    uint32_t seed;                  /* resolved */
    char *shader_dir;
    bool gles;
    int gl_version;                 /* major * 10 + minor */
    ovc_gl_policy gl_policy;
    char renderer[128];
    char version[128];

    struct {
        double latitude_deg;
        double longitude_deg;       /* [-180, 180) */
        double height_m;
    } observer;                     /* the host's, never moved by a render */
    ovc_sun_setting sun;
    ovc_anchor anchor;
    uint64_t scene;                 /* bumped by every change of weather, lighting or TAA
                                       settings: what the TAA compares frames by */

    /* The frame's uniform blocks (OvcFrame, OvcLayers, OvcRender, OvcTemporal) in one buffer
     * at offsets aligned for glBindBufferRange, uploaded once per frame (ovc_sky_upload). */
    GLuint constants_ubo;
    GLintptr constants_at[OVC_UBO_COUNT];
    GLsizeiptr constants_size;
    unsigned char constants[OVC_CONSTANTS_MAX];
    ovc_frame_block frame_block;
    ovc_weather weather;
    ovc_model model;
    ovc_render render;
    ovc_temporal temporal;
    ovc_composite composite;
    GLuint slice_program[2];        /* debug/slice.comp.glsl: global layers, mapped weather */

    bool rendered;                  /* the cloud textures hold a frame */

    /* GPU time per pass from timestamps (GL; GLES has none in core): query set k % 2 brackets
     * frame k's passes, read back without waiting one frame later. */
    GLuint timer[2][OVC_TIMESTAMPS];
    bool timer_pending[2];
    int timer_at;
    overcast_stats stats;
};

/* The shader environment of a sky (its allocator, log, override directory, dialect, GL state
 * policy), with `extra` searched before the library's table (NULL: none). */
ovc_shader_env ovc_sky_shader_env(overcast_sky *sky, const ovc_shader_table *extra);

/* The sun (azimuth, elevation in degrees) a view at (lat, lon) sees: the clock's there, or
 * the hand-set one in that place's horizon frame. */
void ovc_sky_sun_at(const overcast_sky *sky, double lat_deg, double lon_deg, double sun[2]);

/* A view's frame: the view checked (failures name the field after "`caller`: "), the anchor
 * moved when the camera went far, the frame constants built. No GL calls. */
overcast_status ovc_sky_frame(overcast_sky *sky, const overcast_view *view, const char *caller,
                              ovc_frame *out);

/* The model brought up to date for frame f (the weather map's step, the maps, the layers
 * block); a change of what the weather map shows bumps the scene the TAA compares. Before
 * ovc_sky_scene, inside the caller's guard (ovc_sky_scene_scope). */
void ovc_sky_model(overcast_sky *sky, const ovc_frame *f);

/* The scene of a frame on the GPU, as every pass reads it (ovc_sky_model first): the
 * frame and lighting blocks filled for a cloud target of width x height with `jitter` and the
 * sun `sun` (azimuth, elevation at the camera: ovc_sky_sun_at), uploaded and bound with the
 * model's textures. The caller's guard covers ovc_sky_scene_scope. */
void ovc_sky_scene(overcast_sky *sky, const ovc_frame *f, const overcast_view *view, int width,
                   int height, const ovc_jitter *jitter, const double sun[2]);
void ovc_sky_scene_scope(const overcast_sky *sky, ovc_gl_scope *scope);

/* The one uniform upload of a frame: the frame, layers, render and temporal blocks as their
 * subsystems filled them, in one glBufferSubData, each bound at its binding point. */
void ovc_sky_upload(overcast_sky *sky);

/* The block layers' winds (m/s), as the TAA needs them; returns their count. */
int ovc_sky_layer_winds(const overcast_sky *sky, double wind_mps[OVC_MAX_LAYERS]);

#endif
