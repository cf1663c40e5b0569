/*
 * temporal.c - the temporal anti-aliasing of the cloud textures: the seed's unified TAA
 * (Ford & Sung 2024: pixel-area N-rooks + blue noise, volumetric frame segments, a sliding
 * window of N frames) with reprojection for a moving camera (Karis 2014, "High quality
 * temporal supersampling"; Salvi 2016, variance clipping). overcast.h documents the
 * behaviour; shaders/temporal/temporal.glsl the formula.
 *
 * Per frame the CPU decides, from the previous frame's camera (ECEF, double), whether the
 * view was cut (the window empties); the cloud pass writes ring layer k mod N; and the
 * resolve pass averages the window's frames, each reprojected from the camera it was
 * rendered from (kept here in double) into this frame's, or read as it is where that camera
 * saw exactly this view. Reprojecting every frame of the window, not one blended history,
 * keeps a moving view's mean balanced over all N frame segments: a single exponential
 * history would let each frame's segment bias through (17 % of it at N = 8, a visible
 * period-N shimmer).
 */
#include "temporal/temporal.h"

#include "gl/glstate.h"
#include "temporal/sampling.h"

#include <math.h>
#include <string.h>

/* Wind that drifted the clouds less than this since a frame of the window leaves that frame
 * "the same view" (read as it is; 1 m at 1 km is 0.06 deg); beyond it the frame is
 * reprojected with the drift. */
#define OVC_STILL_WIND_M 1.0

_Static_assert(OVERCAST_TAA_UNIFIED == OVC_TAA_UNIFIED, "interface.h: OVC_TAA_UNIFIED");
_Static_assert(OVERCAST_TAA_SLIDING_WINDOW == OVC_TAA_SLIDING_WINDOW, "interface.h");
_Static_assert(OVERCAST_TAA_OFF == OVC_TAA_OFF, "interface.h: OVC_TAA_OFF");

overcast_status ovc_temporal_resolve_settings(const overcast_temporal *in, overcast_temporal *out,
                                              overcast_message *msg)
{
    overcast_temporal t = {0};
    if (in)
        t = *in;
    if ((int)t.mode < OVERCAST_TAA_DEFAULT || (int)t.mode > OVERCAST_TAA_OFF)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "temporal.mode = %d: not an overcast_taa_mode", (int)t.mode);
    if (t.mode == OVERCAST_TAA_DEFAULT)
        t.mode = OVERCAST_TAA_UNIFIED;
    if (t.cut_distance_m == 0)
        t.cut_distance_m = 1000.0;
    if (t.cut_angle_deg == 0)
        t.cut_angle_deg = 30.0;
    if (t.clip_gamma == 0)
        t.clip_gamma = 6.0;
    if (t.window < 0 || t.window > OVC_ROOKS_MAX)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "temporal.window = %d: must be 1..%d (0: the default)", t.window,
                               OVC_ROOKS_MAX);
#define RANGE(field, lo, hi)                                                                  \
    if (!(t.field >= (lo) && t.field <= (hi)))                                                \
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,                                \
                               "temporal." #field " = %g: must be %g..%g", t.field,           \
                               (double)(lo), (double)(hi));
    RANGE(cut_distance_m, 1.0, 1e7)
    RANGE(cut_angle_deg, 1.0, 180.0)
    RANGE(clip_gamma, 0.25, 16.0)
#undef RANGE
    *out = t;
    return OVERCAST_OK;
}

void ovc_temporal_set(ovc_temporal *t, const overcast_temporal *settings)
{
    if (settings->mode != t->settings.mode || settings->window != t->settings.window)
        t->reset = true;
    t->settings = *settings;
}

/* ---- resources ------------------------------------------------------------------------------- */

static void nearest_clamped(GLenum target)
{
    /* Float textures read with texelFetch: NEAREST keeps them complete on GLES, where
     * RGBA32F is not filterable. */
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/* A texture with immutable storage on `unit`; 0 when the driver could not allocate it. */
static GLuint texture_on(int unit, GLenum target, GLenum format, int width, int height,
                         int layers)
{
    GLuint t = 0;
    glGenTextures(1, &t);
    ovc_gl_bind_unit(unit, target, t);
    if (target == GL_TEXTURE_2D_ARRAY)
        glTexStorage3D(target, 1, format, width, height, layers);
    else
        glTexStorage2D(target, 1, format, width, height);
    nearest_clamped(target);
    GLint immutable = GL_FALSE;
    glGetTexParameteriv(target, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    ovc_gl_bind_unit(unit, target, 0);
    if (!immutable) {
        glDeleteTextures(1, &t);
        return 0;
    }
    return t;
}

static overcast_status make_blue_noise(ovc_temporal *t, ovc_core *core, uint32_t seed)
{
    const int side = OVC_BLUE_NOISE_SIDE, n = side * side;
    const overcast_allocator *a = &core->allocator;
    float *channels = ovc_alloc(a, (size_t)n * OVC_BLUE_NOISE_CHANNELS * 2 * sizeof(float));
    void *scratch = ovc_alloc(a, ovc_blue_noise_scratch_bytes(side));
    if (!channels || !scratch) {
        ovc_free(a, channels);
        ovc_free(a, scratch);
        return ovc_fail(core, OVERCAST_OUT_OF_MEMORY, "no memory for the blue-noise textures");
    }
    float *texels = channels + (size_t)n * OVC_BLUE_NOISE_CHANNELS;
    for (int c = 0; c < OVC_BLUE_NOISE_CHANNELS; c++)
        ovc_blue_noise(seed * 4u + (uint32_t)c + 1u, side, channels + (size_t)c * n, scratch);
    for (int i = 0; i < n; i++)
        for (int c = 0; c < OVC_BLUE_NOISE_CHANNELS; c++)
            texels[OVC_BLUE_NOISE_CHANNELS * i + c] = channels[(size_t)c * n + i];
    t->blue_noise = texture_on(OVC_UNIT_BLUE_NOISE, GL_TEXTURE_2D, GL_RGBA32F, side, side, 1);
    if (t->blue_noise) {
        ovc_gl_bind_unit(OVC_UNIT_BLUE_NOISE, 0, t->blue_noise);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, side, side, GL_RGBA, GL_FLOAT, texels);
        ovc_gl_bind_unit(OVC_UNIT_BLUE_NOISE, 0, 0);
    }
    ovc_free(a, channels);
    ovc_free(a, scratch);
    if (!t->blue_noise)
        return ovc_fail(core, OVERCAST_GL_ERROR, "the blue-noise texture (RGBA32F %dx%d) could "
                        "not be created", side, side);
    return OVERCAST_OK;
}

overcast_status ovc_temporal_create(ovc_temporal *t, ovc_core *core, const ovc_shader_env *env,
                                    uint32_t seed)
{
    memset(t, 0, sizeof *t);
    ovc_temporal_resolve_settings(NULL, &t->settings, NULL);
    overcast_status s = ovc_program_build(env, "temporal/resolve.comp.glsl", NULL,
                                          &t->resolve_program);
    if (s != OVERCAST_OK)
        return s; /* the loader has put the reason in env->msg and the log */
    return make_blue_noise(t, core, seed);
}

static void delete_targets(ovc_temporal *t)
{
    GLuint all[8] = {t->ring, t->distance_ring, t->output, t->distance, t->history[0],
                     t->history[1], t->count[0], t->count[1]};
    for (int i = 0; i < 8; i++)
        if (all[i])
            glDeleteTextures(1, &all[i]);
    t->ring = t->distance_ring = t->output = t->distance = 0;
    t->history[0] = t->history[1] = t->count[0] = t->count[1] = 0;
    t->width = t->height = t->layers = 0;
}

void ovc_temporal_destroy(ovc_temporal *t)
{
    delete_targets(t);
    if (t->blue_noise)
        glDeleteTextures(1, &t->blue_noise);
    if (t->resolve_program)
        glDeleteProgram(t->resolve_program);
    memset(t, 0, sizeof *t);
}

/* M, the visits of each texel the result averages: the window N (default 8, the seed's);
 * 1 without TAA. Marching every texel (b = 1) that is N frames, the ring's layers; marching
 * one in b^2, N b^2 frames, held as a history (the ring keeps this frame alone). */
static int visits_of(const ovc_temporal *t)
{
    if (t->settings.mode == OVERCAST_TAA_OFF)
        return 1;
    return t->settings.window ? t->settings.window : 8;
}

static int window_of(const ovc_temporal *t, int interleave)
{
    return interleave == 1 ? visits_of(t) : 1;
}

/* The texel of each b x b block that frame q (mod b^2) marches: the Bayer order, so that
 * consecutive frames are far apart in the block and any b^2 frames in a row cover it. */
static void block_offset(int interleave, int q, int offset[2])
{
    static const int bayer2[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    static const int bayer4[16][2] = {{0, 0}, {2, 2}, {2, 0}, {0, 2}, {1, 1}, {3, 3},
                                      {3, 1}, {1, 3}, {1, 0}, {3, 2}, {3, 0}, {1, 2},
                                      {0, 1}, {2, 3}, {2, 1}, {0, 3}};
    const int *o = interleave == 4 ? bayer4[q & 15] : interleave == 2 ? bayer2[q & 3]
                                                                      : bayer2[0];
    offset[0] = o[0];
    offset[1] = o[1];
}

size_t ovc_temporal_bytes(int width, int height, int interleave, int layers)
{
    size_t w = (size_t)(width + interleave - 1) / (size_t)interleave;
    size_t h = (size_t)(height + interleave - 1) / (size_t)interleave;
    size_t texels = (size_t)width * (size_t)height;
    size_t history = interleave > 1 ? 2 * texels * (8 + 4) : 0;
    return w * h * (size_t)layers * (8 + 4) + texels * (8 + 4) + history;
}

overcast_status ovc_temporal_targets(ovc_temporal *t, ovc_core *core, int width, int height,
                                     int interleave)
{
    const int layers = window_of(t, interleave);
    if (t->ring && t->width == width && t->height == height && t->layers == layers &&
        t->interleave == interleave)
        return OVERCAST_OK;
    delete_targets(t);
    /* The ring holds the marched texels alone: a layer is the target over b. */
    int w = (width + interleave - 1) / interleave, h = (height + interleave - 1) / interleave;
    t->ring = texture_on(OVC_UNIT_TAA_RING, GL_TEXTURE_2D_ARRAY, GL_RGBA16F, w, h, layers);
    t->distance_ring = texture_on(OVC_UNIT_TAA_RING, GL_TEXTURE_2D_ARRAY, GL_R32F, w, h,
                                  layers);
    t->output = texture_on(OVC_UNIT_CLOUDS, GL_TEXTURE_2D, GL_RGBA16F, width, height, 1);
    t->distance = texture_on(OVC_UNIT_CLOUDS, GL_TEXTURE_2D, GL_R32F, width, height, 1);
    bool history = true;
    for (int i = 0; i < 2 && interleave > 1; i++) {
        t->history[i] = texture_on(OVC_UNIT_TAA_HISTORY, GL_TEXTURE_2D, GL_RGBA16F, width,
                                   height, 1);
        t->count[i] = texture_on(OVC_UNIT_TAA_COUNT, GL_TEXTURE_2D, GL_R32F, width, height, 1);
        history = history && t->history[i] && t->count[i];
    }
    if (!t->ring || !t->distance_ring || !t->output || !t->distance || !history) {
        delete_targets(t);
        return ovc_fail(core, OVERCAST_GL_ERROR, "the TAA textures (%dx%d, window of %d, "
                        "interleave %d) could not be created", width, height, layers,
                        interleave);
    }
    t->width = width;
    t->height = height;
    t->layers = layers;
    t->interleave = interleave;
    t->reset = true;
    t->clear_shown = false;
    return OVERCAST_OK;
}

/* ---- the frame ------------------------------------------------------------------------------- */

/* The angle (rad) of the rotation between two row-major camera-to-ECEF rotations. */
static double rotation_angle(const double a[9], const double b[9])
{
    double trace = 0.0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            trace += a[3 * r + c] * b[3 * r + c]; /* trace(a^T b) */
    double cosine = fmax(-1.0, fmin(1.0, 0.5 * (trace - 1.0)));
    return acos(cosine);
}

void ovc_temporal_begin(ovc_temporal *t, const ovc_temporal_inputs *in, ovc_jitter *jitter,
                        int *ring_layer)
{
    const ovc_frame *f = in->frame;
    const overcast_view *view = in->view;
    const int n = t->layers, blocks = t->interleave * t->interleave;
    const int visits = visits_of(t); /* M */
    t->visits = visits;
    t->prev = t->last;
    if (t->rooks_n != visits) {
        ovc_rooks(visits, t->rooks);
        t->rooks_n = visits;
    }

    /* A cut empties the window: a reset, the first frame, a new viewport, a jump or turn
     * beyond the thresholds since the last frame, or a jump in time that let the wind carry
     * the clouds farther than a camera jump that cuts (reprojecting across it would smear, and
     * an absurd one would overflow float). */
    bool cut = t->reset || !t->last.valid ||
               memcmp(view->viewport, t->last.viewport, sizeof t->last.viewport) != 0;
    if (!cut) {
        double dx = f->camera_ecef[0] - t->last.ecef[0], dy = f->camera_ecef[1] - t->last.ecef[1];
        double dz = f->camera_ecef[2] - t->last.ecef[2];
        double angle = rotation_angle(f->camera_to_ecef, t->last.rotation);
        double wind = 0.0;
        for (int i = 0; i < in->layer_count; i++)
            wind = fmax(wind, in->wind_speed_mps[i]);
        double drift = wind * fabs(f->time_s - t->last.time_s);
        cut = sqrt(dx * dx + dy * dy + dz * dz) > t->settings.cut_distance_m ||
              angle > t->settings.cut_angle_deg * (3.14159265358979323846 / 180.0) ||
              !(drift <= t->settings.cut_distance_m);
    }
    if (cut) {
        for (int i = 0; i < OVC_TAA_MAX_FRAMES; i++)
            t->frames[i].valid = false;
        t->prev.valid = false;
        t->cuts++;
    }
    const int k = (int)(t->frame % (uint64_t)n);
    const int q = (int)(t->frame % (uint64_t)blocks);               /* texel of the block */
    const int v = (int)(t->frame / (uint64_t)blocks % (uint64_t)visits); /* its visit */
    *ring_layer = k;
    t->layer = k;
    ovc_taa_frame *mine = &t->frames[k];
    mine->valid = true;
    memcpy(mine->ecef, f->camera_ecef, sizeof mine->ecef);
    memcpy(mine->rotation, f->camera_to_ecef, sizeof mine->rotation);
    memcpy(mine->projection, view->projection, sizeof mine->projection);
    memcpy(mine->viewport, view->viewport, sizeof mine->viewport);
    mine->time_s = f->time_s;
    mine->sun[0] = in->sun[0];
    mine->sun[1] = in->sun[1];
    mine->scene = in->scene;
    block_offset(t->interleave, q, mine->offset);
    t->last = *mine;
    jitter->rooks[0] = t->rooks[2 * v];
    jitter->rooks[1] = t->rooks[2 * v + 1];
    jitter->segment = v;
    jitter->window = visits;
    jitter->interleave = t->interleave;
    jitter->offset[0] = mine->offset[0];
    jitter->offset[1] = mine->offset[1];
    /* The R2 sequence (Roberts 2018): frame k shifts the blue noise by k (1/g, 1/g^2),
     * g = 1.3247... the plastic number; formed in double, so it stays exact for long runs. */
    const double g = 1.32471795724474602596;
    double kd = (double)t->frame;
    jitter->noise_phase[0] = (float)(kd / g - floor(kd / g));
    jitter->noise_phase[1] = (float)(kd / (g * g) - floor(kd / (g * g)));
    ovc_gl_bind_unit(OVC_UNIT_BLUE_NOISE, 0, t->blue_noise);
}

/* Whether window frame j saw exactly this frame's view: same camera, projection, sun and
 * scene, and the wind drifted the clouds less than OVC_STILL_WIND_M since. */
static bool same_view(const ovc_temporal_inputs *in, const ovc_taa_frame *j,
                      const ovc_taa_frame *now)
{
    double drift = 0.0;
    for (int i = 0; i < in->layer_count; i++)
        drift = fmax(drift, in->wind_speed_mps[i] * fabs(now->time_s - j->time_s));
    return memcmp(j->ecef, now->ecef, sizeof j->ecef) == 0 &&
           memcmp(j->rotation, now->rotation, sizeof j->rotation) == 0 &&
           memcmp(j->projection, now->projection, sizeof j->projection) == 0 &&
           j->sun[0] == now->sun[0] && j->sun[1] == now->sun[1] && j->scene == now->scene &&
           drift < OVC_STILL_WIND_M;
}

/* Frame j's entry of the block as seen from this frame `now` (anchor axes `a`); returns
 * whether it saw this very view. */
static bool fill_frame(const ovc_temporal_inputs *in, const ovc_taa_frame *j,
                       const ovc_taa_frame *now, const double *a, ovc_taa_frame_block *out)
{
    memcpy(out->projection, j->projection, sizeof out->projection);
    /* Current anchor axes -> frame j's eye axes: Cj^T A, by rows. */
    float *rows[3] = {out->to_eye_row0, out->to_eye_row1, out->to_eye_row2};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double v = 0.0;
            for (int e = 0; e < 3; e++)
                v += j->rotation[3 * e + r] * a[3 * e + c];
            rows[r][c] = (float)v;
        }
    /* This camera - frame j's camera, in the current anchor axes: A^T (c - cj). */
    for (int c = 0; c < 3; c++) {
        double v = 0.0;
        for (int e = 0; e < 3; e++)
            v += a[3 * e + c] * (now->ecef[e] - j->ecef[e]);
        out->camera_delta_m[c] = (float)v;
    }
    out->in_window = 1;
    out->same_view = same_view(in, j, now) ? 1 : 0;
    out->seconds_ago = (float)(now->time_s - j->time_s);
    out->block_offset[0] = j->offset[0];
    out->block_offset[1] = j->offset[1];
    return out->same_view != 0;
}

/* The block: interleave 1, every frame of the window (the ring's layers); interleave > 1,
 * this frame in entry 0 and the one before (the history's) in entry 1. */
static void fill_block(const ovc_temporal *t, const ovc_temporal_inputs *in,
                       ovc_temporal_block *b)
{
    const ovc_taa_frame *now = &t->frames[t->layer];
    const double *a = in->anchor->enu.enu_to_ecef; /* row-major: ECEF rows, ENU columns */
    const int n = t->layers;
    memset(b, 0, sizeof *b);
    b->all_same_view = t->settings.mode == OVERCAST_TAA_UNIFIED ? 1 : 0;
    if (t->interleave > 1) {
        fill_frame(in, now, now, a, &b->frames[0]);
        if (t->prev.valid && t->settings.mode != OVERCAST_TAA_OFF &&
            !fill_frame(in, &t->prev, now, a, &b->frames[1]))
            b->all_same_view = 0;
    } else {
        for (int f = 0; f < n; f++)
            if (t->frames[f].valid && !fill_frame(in, &t->frames[f], now, a, &b->frames[f]))
                b->all_same_view = 0;
    }
    for (int i = 0; i < in->layer_count && i < OVC_MAX_LAYERS; i++)
        b->wind_speed_mps[i] = (float)in->wind_speed_mps[i];
    b->size_px[0] = (float)t->width;
    b->size_px[1] = (float)t->height;
    b->clip_gamma = (float)t->settings.clip_gamma;
    b->window = n;
    b->current_layer = t->layer;
    b->mode = (int32_t)t->settings.mode;
    b->interleave = t->interleave;
    b->visits = t->visits;
}

void ovc_temporal_fill(ovc_temporal *t, const ovc_temporal_inputs *in)
{
    fill_block(t, in, &t->block);
}

void ovc_temporal_resolve(ovc_temporal *t)
{
    glUseProgram(t->resolve_program);
    ovc_gl_bind_unit(OVC_UNIT_TAA_RING, 0, t->ring);
    ovc_gl_bind_unit(OVC_UNIT_TAA_DISTANCE_RING, 0, t->distance_ring);
    glBindImageTexture(OVC_IMAGE_TAA_OUTPUT, t->output, 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
    glBindImageTexture(OVC_IMAGE_TAA_DISTANCE, t->distance, 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_R32F);
    if (t->interleave > 1) { /* read the history of the frame before, write this frame's */
        int w = t->history_at, r = 1 - w;
        ovc_gl_bind_unit(OVC_UNIT_TAA_HISTORY, 0, t->history[r]);
        ovc_gl_bind_unit(OVC_UNIT_TAA_COUNT, 0, t->count[r]);
        glBindImageTexture(OVC_IMAGE_TAA_HISTORY, t->history[w], 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        glBindImageTexture(OVC_IMAGE_TAA_COUNT, t->count[w], 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_R32F);
        t->history_at = r;
    }
    glDispatchCompute((GLuint)(t->width + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE,
                      (GLuint)(t->height + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    t->reset = false;
    t->frame++;
}

void ovc_temporal_scope(ovc_gl_scope *scope)
{
    scope->groups |= OVC_GL_PROGRAM;
    scope->units |= 1u << OVC_UNIT_BLUE_NOISE | 1u << OVC_UNIT_TAA_RING |
                    1u << OVC_UNIT_TAA_DISTANCE_RING | 1u << OVC_UNIT_CLOUDS;
    scope->units |= 1u << OVC_UNIT_TAA_HISTORY | 1u << OVC_UNIT_TAA_COUNT;
    scope->images |= 1u << OVC_IMAGE_TAA_OUTPUT | 1u << OVC_IMAGE_TAA_DISTANCE |
                     1u << OVC_IMAGE_TAA_HISTORY | 1u << OVC_IMAGE_TAA_COUNT;
    scope->uniform_buffers |= 1u << OVC_UBO_TEMPORAL;
}
