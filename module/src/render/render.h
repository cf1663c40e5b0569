/*
 * render.h - the cloud pass (render.c, shaders/render/clouds.comp.glsl): the quality presets
 * and the lighting settings they fill, the C mirror of render/lighting.glsl's uniform block,
 * and the pass itself, which marches every pixel of a cloud target.
 */
#ifndef OVERCAST_RENDER_H
#define OVERCAST_RENDER_H

#include "frame/frame.h"
#include "gl/shader.h"

/* The C mirror of render/lighting.glsl's std140 block OvcRender, field for field. */
typedef struct ovc_render_block {
    vec3 sun_dir;               /* unit, toward the sun, anchor ENU */
    int32_t sun_visible;        /* 1 while the sun (its disk) is above the horizon */
    vec3 sun_irradiance;        /* linear RGB */
    float ground_albedo;
    vec3 ambient_sky;           /* linear RGB sky radiance */
    float phase_g;              /* the phase function's mean cosine (multiple.glsl) */
    vec4 phase_params;          /* the phase kind's parameters (lighting.glsl) */
    float octave_a, octave_b, octave_c;
    int32_t octave_count;
    float max_distance_m;
    int32_t steps;              /* primary samples per layer crossing */
    int32_t light_steps;
    float light_step_m;         /* the first light step */
    float target_size[2];       /* cloud texture, pixels */
    float light_step_growth;
    float step_growth_m;        /* distance at which the primary step has doubled */
    int32_t depth_kind;         /* OVC_DEPTH_* */
    float log_depth_c, log_depth_far_m;
    int32_t phase_kind;         /* OVC_PHASE_* */
    float taa_rooks[2];         /* this frame's N-rooks offset */
    int32_t taa_segment, taa_window;
    float taa_noise_phase[2];   /* the blue noise's shifts, primary and light march */
    int32_t ms_model;           /* OVC_MS_* */
    int32_t interleave;         /* b: one texel of each b x b block is marched per frame */
    int32_t block_offset[2];    /* which one, 0..b-1 */
    float lod_distance_m;       /* beyond it: no detail erosion, half the light steps */
    int32_t pad1;
} ovc_render_block;

_Static_assert(offsetof(ovc_render_block, phase_params) == 48, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, max_distance_m) == 80, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, target_size) == 96, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, depth_kind) == 112, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, taa_rooks) == 128, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, taa_noise_phase) == 144, "std140 OvcRender");
_Static_assert(offsetof(ovc_render_block, block_offset) == 160, "std140 OvcRender");
_Static_assert(sizeof(ovc_render_block) == 176, "std140 OvcRender");

/* The prelude line of the mapped-weather variant of a program that reads the cloud density
 * (model/density.glsl): the layers are the weather map's slots. Such a program is built in
 * both variants and the layers block's weather_mapped picks one, so the global layers' march
 * carries none of the weather map's code (on llvmpipe an untaken branch's loads still cost,
 * and the mapped path doubled the plain march's time; on a GPU its registers would). */
#define OVC_WEATHER_MAPPED_DEFINE "#define OVC_WEATHER_MAPPED 1\n"

/* The cloud pass: its program, its block and its settings. */
typedef struct ovc_render {
    overcast_quality quality;       /* resolved: never DEFAULT */
    overcast_lighting lighting;     /* resolved: every default filled in */
    GLuint clouds_program[2];       /* [0] global layers, [1] mapped weather */
    int mapped;                     /* the variant the prepared frame uses */
    GLuint depth_sampler;           /* nearest, no comparison: reads a host depth as it is */
    ovc_render_block block;         /* what the block holds now */
} ovc_render;

/* What the block of a frame needs besides the frame constants and the settings. */
typedef struct ovc_render_inputs {
    double sun_dir[3];              /* unit, toward the sun, anchor ENU */
    double sun_elevation_deg;       /* at the camera */
    double top_m;                   /* the highest layer top (horizon distance), metres */
    int layer_count;                /* 0: no layers, nothing to march */
    int weather_mapped;             /* 1: the layers are weather map slots */
    int width, height;              /* the cloud target */
    const overcast_view *view;      /* depth kind and constants */
    ovc_jitter jitter;
} ovc_render_inputs;

/* The lighting with every default filled in from the quality preset (overcast.h, README
 * "Presets"), checked: OVERCAST_INVALID_ARGUMENT naming the field and value (in `msg`), then
 * *out is untouched. */
overcast_status ovc_lighting_resolve(overcast_quality quality, const overcast_lighting *in,
                                     overcast_lighting *out, overcast_message *msg);

/* Builds the pass (program, block, sampler) for `quality`; a failure is in env->msg and
 * the log. */
overcast_status ovc_render_create(ovc_render *r, const ovc_shader_env *env,
                                  overcast_quality quality);
void ovc_render_destroy(ovc_render *r);

/* The cloud target's size for a viewport: the render scale applied, at least 1 x 1. */
void ovc_render_target_size(const ovc_render *r, const int viewport[4], int *width,
                            int *height);

/* The view's depth fields the pass reads: OVERCAST_INVALID_ARGUMENT naming the field. */
overcast_status ovc_render_check_depth(const overcast_view *view, overcast_message *msg);

/* Fills and uploads the block of a frame (binding it at OVC_UBO_RENDER). */
void ovc_render_prepare(ovc_render *r, const ovc_frame *f, const ovc_render_inputs *in);

/* Fills a block without uploading it (for tools that march with their own program). */
void ovc_render_block_fill(const ovc_render *r, const ovc_frame *f,
                           const ovc_render_inputs *in, ovc_render_block *out);

/* Marches every pixel of the cloud target: radiance into layer `layer` of `radiance_ring`
 * (RGBA16F) and distance into `distance_ring` (R32F), reading the host's depth texture (0:
 * none). The scene blocks and the model must be bound (the caller's guard covers
 * ovc_render_scope). */
void ovc_render_clouds(const ovc_render *r, GLuint depth_texture, GLuint radiance_ring,
                       GLuint distance_ring, int layer);

/* The GL state the pass changes. */
void ovc_render_scope(ovc_gl_scope *scope);

#endif
