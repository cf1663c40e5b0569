/*
 * temporal.h - the temporal anti-aliasing between the cloud pass and the composite (the
 * seed's unified TAA with reprojection; overcast.h, overcast_temporal, says what it does and
 * shaders/temporal/temporal.glsl how).
 *
 * Per frame: ovc_temporal_begin decides whether the view was cut, records the frame's camera
 * for its window layer and says where the frame samples (ovc_jitter) and which ring layer the
 * cloud pass writes; after the pass, ovc_temporal_resolve averages the window. The scene
 * blocks (frame, layers) must be bound for the resolve, which reads the layers' winds.
 */
#ifndef OVERCAST_TEMPORAL_H
#define OVERCAST_TEMPORAL_H

#include "frame/frame.h"
#include "gl/shader.h"

/* The C mirror of temporal/temporal.glsl's std140 struct OvcTaaFrame and block OvcTemporal. */
typedef struct ovc_taa_frame_block {
    mat4 projection;            /* frame j's projection, eye -> clip */
    vec3 to_eye_row0;           /* current anchor axes -> frame j's eye axes, by rows */
    float seconds_ago;          /* from frame j to this frame */
    vec3 to_eye_row1;
    int32_t in_window;          /* frame j is in the window */
    vec3 to_eye_row2;
    int32_t same_view;          /* frame j saw this very view: read it as it is */
    vec3 camera_delta_m;        /* this camera - frame j's camera, current anchor axes */
    float pad0;
    int32_t block_offset[2];    /* the texel of each interleave block frame j marched */
    int32_t pad1, pad2;
} ovc_taa_frame_block;

typedef struct ovc_temporal_block {
    ovc_taa_frame_block frames[OVC_TAA_MAX_FRAMES];
    float size_px[2];           /* the cloud textures */
    float clip_gamma;
    int32_t window;             /* N */
    int32_t current_layer;      /* the ring layer of this frame */
    int32_t mode;               /* OVC_TAA_* */
    int32_t interleave;         /* b: the ring's texels are the target's b x b blocks */
    int32_t all_same_view;      /* every frame of the window saw this very view */
    vec4 wind_speed_mps;        /* per cloud layer of the layers block */
    int32_t visits;             /* M: the visits a moving view's history holds (b > 1) */
    int32_t pad0, pad1, pad2;
} ovc_temporal_block;

_Static_assert(sizeof(ovc_taa_frame_block) == 144, "std140 OvcTaaFrame");
_Static_assert(offsetof(ovc_temporal_block, size_px) == 4608, "std140 OvcTemporal");
_Static_assert(offsetof(ovc_temporal_block, current_layer) == 4624, "std140 OvcTemporal");
_Static_assert(offsetof(ovc_temporal_block, wind_speed_mps) == 4640, "std140 OvcTemporal");
_Static_assert(offsetof(ovc_temporal_block, visits) == 4656, "std140 OvcTemporal");
_Static_assert(sizeof(ovc_temporal_block) == 4672, "std140 OvcTemporal");
_Static_assert(OVC_MAX_LAYERS == 4, "wind_speed_mps is a vec4");

/* One frame of the TAA window: the camera it was rendered from. */
typedef struct ovc_taa_frame {
    bool valid;                  /* in the window since the last cut */
    double ecef[3], rotation[9]; /* camera position and camera-to-ECEF rotation (row-major) */
    float projection[16];
    int viewport[4];
    double time_s, sun[2];
    uint64_t scene;              /* the scene version it was lit with */
    int offset[2];               /* the texel of each interleave block it marched */
} ovc_taa_frame;

/* The temporal anti-aliasing's state. */
typedef struct ovc_temporal {
    overcast_temporal settings;  /* defaults resolved */
    GLuint blue_noise;           /* RGBA32F 64 x 64, four void-and-cluster channels */
    GLuint ring, distance_ring;  /* RGBA16F and R32F 2D arrays, one layer per window frame,
                                    each the target's size over the interleave */
    GLuint output, distance;     /* RGBA16F result, R32F this frame's cloud distance */
    GLuint history[2], count[2]; /* interleave > 1: the last result and its visits per texel
                                    (RGBA16F, R32F), read one, written the other */
    int history_at;              /* the one this frame writes */
    int visits;                  /* M: visits of each texel the result averages */
    GLuint resolve_program;
    int width, height, layers;   /* the target's size; layers = the frames the ring holds */
    int interleave;              /* b of the march (lighting.march_interleave) */
    uint64_t frame;              /* k: frames rendered since create */
    int layer;                   /* the ring layer frame k writes */
    bool reset;                  /* the next frame cuts */
    bool clear_shown;            /* the result shows a clear sky and nothing could change it
                                    (no layer holds cloud): frames skip both passes */
    int rooks_n;                 /* the N the rooks table holds */
    float rooks[2 * OVC_TAA_MAX_FRAMES];
    ovc_taa_frame frames[OVC_TAA_MAX_FRAMES]; /* what each ring layer holds */
    ovc_taa_frame last;          /* this frame, once begun (the one before, until then) */
    ovc_taa_frame prev;          /* the frame before this one (invalid after a cut) */
    uint64_t cuts;               /* history resets, for tests and the log */
    ovc_temporal_block block;    /* what the block holds now */
} ovc_temporal;

/* What a frame tells the TAA besides its camera. */
typedef struct ovc_temporal_inputs {
    const ovc_frame *frame;
    const overcast_view *view;       /* projection and viewport */
    const ovc_anchor *anchor;        /* the current anchor (reprojection axes) */
    double sun[2];                   /* azimuth, elevation at the camera, degrees */
    uint64_t scene;                  /* bumped by every change of lighting or weather */
    int layer_count;                 /* layers of the layers block */
    double wind_speed_mps[OVC_MAX_LAYERS]; /* their winds */
    int width, height;               /* the cloud target */
} ovc_temporal_inputs;

/* The settings with every zero field replaced by its default, checked:
 * OVERCAST_INVALID_ARGUMENT naming the field (in `msg`), then *out is untouched. */
overcast_status ovc_temporal_resolve_settings(const overcast_temporal *in, overcast_temporal *out,
                                              overcast_message *msg);

/* Builds the resolve program, its block and the blue noise (from `seed`). */
overcast_status ovc_temporal_create(ovc_temporal *t, ovc_core *core, const ovc_shader_env *env,
                                    uint32_t seed);
void ovc_temporal_destroy(ovc_temporal *t);

/* New settings: a new mode or window cuts. */
void ovc_temporal_set(ovc_temporal *t, const overcast_temporal *settings);

/* (Re)creates the window textures for a cloud target of width x height (nothing when they
 * are already that size). OVERCAST_GL_ERROR (reported through `core`) when the driver could
 * not allocate them. GL state it changes: units OVC_UNIT_TAA_RING and OVC_UNIT_CLOUDS. */
overcast_status ovc_temporal_targets(ovc_temporal *t, ovc_core *core, int width, int height,
                                     int interleave);

/* The bytes of the window's textures for a target of width x height, interleave b and
 * `layers` frames: ring (RGBA16F + R32F at the target over b) and result (RGBA16F + R32F). */
size_t ovc_temporal_bytes(int width, int height, int interleave, int layers);

/* Before the cloud pass: the cut decision, the frame's record, its jitter; binds the blue
 * noise. `ring_layer` receives the window layer the pass writes. */
void ovc_temporal_begin(ovc_temporal *t, const ovc_temporal_inputs *in, ovc_jitter *jitter,
                        int *ring_layer);

/* After the cloud pass: averages the window's frames, each reprojected into this frame, into
 * t->output (and this frame's distance into t->distance), with the block ovc_temporal_fill
 * filled and the frame uploaded. */
void ovc_temporal_resolve(ovc_temporal *t);

/* Before the frame's upload (ovc_sky_upload): fills t->block, the OvcTemporal block of this
 * frame (the window's cameras seen from this one). */
void ovc_temporal_fill(ovc_temporal *t, const ovc_temporal_inputs *in);

/* The GL state begin and resolve change. */
void ovc_temporal_scope(ovc_gl_scope *scope);

#endif
