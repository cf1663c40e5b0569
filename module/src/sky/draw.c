/*
 * draw.c - the frame: overcast_render_clouds (view -> frame -> TAA jitter -> scene blocks ->
 * cloud pass -> TAA resolve), overcast_composite, overcast_render (both), overcast_prepare,
 * the cloud textures and the debug views. One guard per call saves exactly the state the
 * call's passes change (their scopes joined) and puts it back, and nothing is allocated or
 * created once a viewport size has been seen.
 */
#include "sky/sky.h"

#include "debug/debug.h"

#include <math.h>
#include <string.h>

overcast_status ovc_sky_frame(overcast_sky *sky, const overcast_view *view, const char *caller,
                              ovc_frame *out)
{
    overcast_message msg = {{0}};
    overcast_status s = ovc_view_check(view, &msg);
    double ecef[3], rotation[9];
    if (s == OVERCAST_OK)
        s = ovc_view_pose(view, ecef, rotation, &msg);
    if (s != OVERCAST_OK)
        return ovc_fail(&sky->core, s, "%s: %s", caller, msg.text);
    ovc_anchor anchor = sky->anchor;
    ovc_anchor_follow(&anchor, ecef);
    ovc_frame f;
    s = ovc_frame_build(view, &anchor, &f, &msg);
    if (s != OVERCAST_OK)
        return ovc_fail(&sky->core, s, "%s: %s", caller, msg.text);
    if (anchor.recentres != sky->anchor.recentres)
        ovc_core_log(&sky->core, OVERCAST_LOG_INFO,
                     "anchor frame re-centred at %.6f, %.6f (sphere radius %.1f m)",
                     anchor.enu.origin_lat_deg, anchor.enu.origin_lon_deg,
                     anchor.sphere_radius_m);
    sky->anchor = anchor;
    *out = f;
    return OVERCAST_OK;
}

int ovc_sky_layer_winds(const overcast_sky *sky, double wind_mps[OVC_MAX_LAYERS])
{
    int n = 0;
    const ovc_layers_block *b = &sky->model.block;
    const ovc_weather_state *st = sky->weather.state;
    if (b->weather_mapped) { /* mapped slots drift with the global layer of their slot */
        for (int i = 0; i < b->count; i++) {
            int k = b->layer[i].map_layer;
            wind_mps[n++] = k < st->layer_count ? st->layers[k].wind_speed_mps : 0.0;
        }
        return n;
    }
    for (int i = 0; i < st->layer_count; i++)
        if (st->layers[i].type != OVERCAST_CLOUD_NONE)
            wind_mps[n++] = st->layers[i].wind_speed_mps;
    return n;
}

void ovc_sky_model(overcast_sky *sky, const ovc_frame *f)
{
    if (ovc_model_update(&sky->model, &sky->core, &sky->weather, &sky->anchor, f))
        sky->scene++; /* the weather map changed what it shows: the TAA is told */
}

void ovc_sky_scene(overcast_sky *sky, const ovc_frame *f, const overcast_view *view, int width,
                   int height, const ovc_jitter *jitter, const double sun[2])
{
    ovc_frame_block_fill(f, &sky->frame_block);
    ovc_render_inputs in;
    memset(&in, 0, sizeof in);
    ovc_frame_direction(&sky->anchor, f->latitude_deg, f->longitude_deg, sun[0], sun[1],
                        in.sun_dir);
    in.sun_elevation_deg = sun[1];
    in.top_m = 0.0;
    for (int i = 0; i < sky->model.block.count; i++)
        in.top_m = fmax(in.top_m, sky->model.block.layer[i].top_m);
    in.layer_count = sky->model.block.count;
    in.weather_mapped = sky->model.block.weather_mapped;
    in.width = width;
    in.height = height;
    in.view = view;
    in.jitter = *jitter;
    ovc_render_prepare(&sky->render, f, &in);
    ovc_sky_upload(sky);
    ovc_model_bind(&sky->model);
}

void ovc_sky_upload(overcast_sky *sky)
{
    const void *blocks[OVC_UBO_COUNT] = {
        [OVC_UBO_FRAME] = &sky->frame_block, [OVC_UBO_LAYERS] = &sky->model.block,
        [OVC_UBO_RENDER] = &sky->render.block, [OVC_UBO_TEMPORAL] = &sky->temporal.block};
    const size_t sizes[OVC_UBO_COUNT] = {
        [OVC_UBO_FRAME] = sizeof sky->frame_block, [OVC_UBO_LAYERS] = sizeof sky->model.block,
        [OVC_UBO_RENDER] = sizeof sky->render.block,
        [OVC_UBO_TEMPORAL] = sizeof sky->temporal.block};
    for (int b = 0; b < OVC_UBO_COUNT; b++)
        memcpy(sky->constants + sky->constants_at[b], blocks[b], sizes[b]);
    glBindBuffer(GL_UNIFORM_BUFFER, sky->constants_ubo);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sky->constants_size, sky->constants);
    for (int b = 0; b < OVC_UBO_COUNT; b++)
        glBindBufferRange(GL_UNIFORM_BUFFER, (GLuint)b, sky->constants_ubo, sky->constants_at[b],
                          (GLsizeiptr)sizes[b]);
}

void ovc_sky_scene_scope(const overcast_sky *sky, ovc_gl_scope *scope)
{
    scope->uniform_buffers |= 1u << OVC_UBO_FRAME | 1u << OVC_UBO_LAYERS |
                              1u << OVC_UBO_RENDER | 1u << OVC_UBO_TEMPORAL;
    ovc_model_scope(&sky->model, &sky->weather, scope);
}

/* The passes' GPU times of the frame before, if its timestamps are in (never waited for). */
static void read_timer(overcast_sky *sky)
{
    int s = 1 - sky->timer_at;
    if (!sky->timer[0][0] || !sky->timer_pending[s])
        return;
    GLint ready = 0;
    glGetQueryObjectiv(sky->timer[s][OVC_TIMESTAMPS - 1], GL_QUERY_RESULT_AVAILABLE, &ready);
    if (!ready)
        return;
    GLuint64 t[OVC_TIMESTAMPS];
    for (int i = 0; i < OVC_TIMESTAMPS; i++)
        glGetQueryObjectui64v(sky->timer[s][i], GL_QUERY_RESULT, &t[i]);
    sky->stats.clouds_ms = (double)(t[1] - t[0]) * 1e-6;
    sky->stats.taa_ms = (double)(t[2] - t[1]) * 1e-6;
    sky->stats.composite_ms = (double)(t[3] - t[2]) * 1e-6;
    sky->timer_pending[s] = false;
}

/* Timestamp i of this frame's set. */
static void stamp(overcast_sky *sky, int i)
{
    if (sky->timer[0][0])
        glQueryCounter(sky->timer[sky->timer_at][i], GL_TIMESTAMP);
}

overcast_status overcast_get_stats(const overcast_sky *sky, overcast_stats *out)
{
    if (!sky || !out)
        return OVERCAST_INVALID_ARGUMENT;
    *out = sky->stats;
    return OVERCAST_OK;
}

/* Whether no layer of the scene can hold cloud: none on, or every one a shaped layer of
 * coverage 0 (mapped slots without cloud are left out of the block already). */
static bool scene_empty(const overcast_sky *sky)
{
    const ovc_layers_block *b = &sky->model.block;
    for (int i = 0; i < b->count; i++)
        if (b->weather_mapped || b->layer[i].uniform_slab || b->layer[i].coverage > 0.0f)
            return false;
    return true;
}

/* A frame's cloud pass and TAA for frame f and a cloud target of width x height, timed;
 * false when there was nothing to do: the result already shows the clear sky of a scene
 * without cloud, so both passes are skipped (going clear or cloudy again cuts the history). */
static bool cloud_passes(overcast_sky *sky, const overcast_view *view, const ovc_frame *f,
                         int width, int height)
{
    bool empty = scene_empty(sky);
    if (empty && sky->temporal.clear_shown) {
        sky->stats.frames_skipped++;
        sky->stats.texels_marched = 0;
        sky->stats.clouds_ms = sky->stats.taa_ms = sky->stats.composite_ms = 0.0;
        sky->timer_pending[0] = sky->timer_pending[1] = false; /* older than this frame */
        return false;
    }
    if (empty != sky->temporal.clear_shown) /* into or out of the clear sky: a cut, so the */
        sky->temporal.reset = true;          /* result is this frame's alone */
    ovc_temporal_inputs ti;
    memset(&ti, 0, sizeof ti);
    ti.frame = f;
    ti.view = view;
    ti.anchor = &sky->anchor;
    ovc_sky_sun_at(sky, f->latitude_deg, f->longitude_deg, ti.sun);
    ti.scene = sky->scene;
    ti.layer_count = ovc_sky_layer_winds(sky, ti.wind_speed_mps);
    ti.width = width;
    ti.height = height;
    ovc_jitter jitter;
    int layer = 0;
    ovc_temporal_begin(&sky->temporal, &ti, &jitter, &layer);
    ovc_temporal_fill(&sky->temporal, &ti);
    ovc_sky_scene(sky, f, view, width, height, &jitter, ti.sun);
    read_timer(sky);
    stamp(sky, 0);
    ovc_render_clouds(&sky->render, view->depth_texture, sky->temporal.ring,
                      sky->temporal.distance_ring, layer);
    stamp(sky, 1);
    ovc_temporal_resolve(&sky->temporal);
    stamp(sky, 2);
    const long b = sky->temporal.interleave;
    sky->stats.texels = (long)width * height;
    sky->stats.texels_marched = ((width + b - 1) / b) * ((height + b - 1) / b);
    sky->temporal.clear_shown = empty;
    return true;
}

/* The steps of a frame: the cloud pass and the TAA (when `clouds`), the composite (when
 * `composite`). Everything the view could be refused for is checked before anything
 * changes. */
static overcast_status draw(overcast_sky *sky, const overcast_view *view, const char *caller,
                            bool clouds, bool composite)
{
    if (!sky)
        return OVERCAST_INVALID_ARGUMENT;
    if (!view)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT, "%s: view is NULL", caller);
    overcast_message msg = {{0}};
    overcast_status s = clouds ? ovc_render_check_depth(view, &msg) : ovc_view_check(view, &msg);
    if (s != OVERCAST_OK)
        return ovc_fail(&sky->core, s, "%s: %s", caller, msg.text);
    if (composite && !clouds && !sky->rendered)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "%s: no clouds to composite yet (overcast_render_clouds first)", caller);
    ovc_gl_scope scope = {0};
    if (clouds) {
        ovc_sky_scene_scope(sky, &scope);
        ovc_render_scope(&scope);
        ovc_temporal_scope(&scope);
    }
    if (composite)
        ovc_composite_scope(&scope);
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, sky->gl_policy, sky->gles);
    bool timed = false;
    if (composite) {
        s = ovc_composite_check_target(view->target_framebuffer, &msg);
        if (s != OVERCAST_OK) {
            ovc_gl_guard_end(&guard);
            return ovc_fail(&sky->core, s, "%s: %s", caller, msg.text);
        }
    }
    if (clouds) {
        ovc_frame f;
        s = ovc_sky_frame(sky, view, caller, &f);
        int width = 0, height = 0;
        ovc_render_target_size(&sky->render, view->viewport, &width, &height);
        if (s == OVERCAST_OK)
            s = ovc_temporal_targets(&sky->temporal, &sky->core, width, height,
                                     sky->render.lighting.march_interleave);
        if (s != OVERCAST_OK) {
            ovc_gl_guard_end(&guard);
            return s;
        }
        ovc_sky_model(sky, &f);
        timed = cloud_passes(sky, view, &f, width, height);
        sky->rendered = true;
    }
    if (composite)
        ovc_composite_draw(&sky->composite, sky->temporal.output, view->viewport);
    if (timed) { /* the frame's last timestamp; its set is read a frame later */
        stamp(sky, 3);
        sky->timer_pending[sky->timer_at] = sky->timer[0][0] != 0;
        sky->timer_at = 1 - sky->timer_at;
    }
    ovc_gl_guard_end(&guard);
    return OVERCAST_OK;
}

overcast_status overcast_render_clouds(overcast_sky *sky, const overcast_view *view)
{
    return draw(sky, view, "overcast_render_clouds", true, false);
}

overcast_status overcast_composite(overcast_sky *sky, const overcast_view *view)
{
    return draw(sky, view, "overcast_composite", false, true);
}

overcast_status overcast_render(overcast_sky *sky, const overcast_view *view)
{
    return draw(sky, view, "overcast_render", true, true);
}

overcast_status overcast_prepare(overcast_sky *sky, const overcast_view *view)
{
    if (!sky)
        return OVERCAST_INVALID_ARGUMENT;
    ovc_frame f;
    overcast_status s = ovc_sky_frame(sky, view, "overcast_prepare", &f);
    if (s != OVERCAST_OK)
        return s;
    ovc_gl_scope scope = {0};
    ovc_model_scope(&sky->model, &sky->weather, &scope);
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, sky->gl_policy, sky->gles);
    ovc_sky_model(sky, &f);
    ovc_gl_guard_end(&guard);
    return OVERCAST_OK;
}

/* The bytes of a texture of side^3 (3D) or side^2 (2D) texels of `texel` bytes with its full
 * mip chain. */
static size_t mip_chain_bytes(size_t side, int dims, size_t texel)
{
    size_t sum = 0;
    for (size_t s = side;; s /= 2) {
        sum += (dims == 3 ? s * s * s : s * s) * texel;
        if (s == 1)
            break;
    }
    return sum;
}

overcast_status overcast_get_memory(const overcast_sky *sky, overcast_memory *out)
{
    if (!sky || !out)
        return OVERCAST_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    const ovc_model *m = &sky->model;
    if (m->noise_base)
        out->noise_bytes += mip_chain_bytes(OVC_NOISE_BASE_SIZE, 3, 4);
    if (m->noise_detail)
        out->noise_bytes += mip_chain_bytes(OVC_NOISE_DETAIL_SIZE, 3, 4);
    if (m->noise_curl)
        out->noise_bytes += mip_chain_bytes(OVC_NOISE_CURL_SIZE, 2, 4);
    if (m->maps)
        out->maps_bytes += (size_t)OVC_MAP_SIZE * OVC_MAP_SIZE * OVC_MAX_LAYERS * 8;
    if (m->profile)
        out->maps_bytes += (size_t)OVC_PROFILE_SAMPLES * OVC_PROFILE_ROWS * 2;
    if (m->weather_map)
        out->weather_map_bytes = (size_t)OVC_WMAP_SIZE * OVC_WMAP_SIZE * 2 * OVC_WMAP_LAYERS * 8;
    const ovc_temporal *t = &sky->temporal;
    if (t->ring) {
        size_t all = ovc_temporal_bytes(t->width, t->height, t->interleave, t->layers);
        out->cloud_textures_bytes = (size_t)t->width * (size_t)t->height * (8 + 4);
        out->taa_window_bytes = all - out->cloud_textures_bytes;
    }
    if (t->blue_noise)
        out->other_bytes += (size_t)OVC_BLUE_NOISE_SIDE * OVC_BLUE_NOISE_SIDE * 16;
    out->other_bytes += sizeof(ovc_frame_block) + sizeof(ovc_layers_block) +
                        sizeof(ovc_render_block) + sizeof(ovc_temporal_block);
    out->total_bytes = out->noise_bytes + out->maps_bytes + out->weather_map_bytes +
                       out->taa_window_bytes + out->cloud_textures_bytes + out->other_bytes;
    return OVERCAST_OK;
}

overcast_status overcast_get_cloud_textures(const overcast_sky *sky, unsigned *radiance,
                                            unsigned *distance, int *width, int *height)
{
    if (!sky || !sky->rendered)
        return OVERCAST_INVALID_ARGUMENT;
    if (radiance)
        *radiance = sky->temporal.output;
    if (distance)
        *distance = sky->temporal.distance;
    if (width)
        *width = sky->temporal.width;
    if (height)
        *height = sky->temporal.height;
    return OVERCAST_OK;
}

overcast_status overcast_debug_image(overcast_sky *sky, const overcast_view *view,
                                     overcast_debug_view kind, int layer, int width, int height,
                                     const overcast_allocator *allocator, overcast_image *out)
{
    if (!sky)
        return OVERCAST_INVALID_ARGUMENT;
    if (!out)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT, "overcast_debug_image: out is NULL");
    memset(out, 0, sizeof *out);
    if (kind < OVERCAST_DEBUG_COVERAGE || kind > OVERCAST_DEBUG_WEATHER)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT, "overcast_debug_image: kind = %d: "
                        "not an overcast_debug_view", (int)kind);
    if (width < 1 || height < 1 || width > 4096 || height > 4096)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "overcast_debug_image: size %dx%d: width and height must be 1..4096",
                        width, height);
    if (allocator && !allocator->alloc != !allocator->free)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "overcast_debug_image: allocator needs both alloc and free");
    if (kind == OVERCAST_DEBUG_PROFILE)
        return ovc_debug_profile(&sky->core, width, height, allocator, out);
    const ovc_weather *w = &sky->weather;
    if ((kind == OVERCAST_DEBUG_COVERAGE || kind == OVERCAST_DEBUG_TYPE) &&
        (layer < 0 || layer >= w->state->layer_count ||
         w->state->layers[layer].type == OVERCAST_CLOUD_NONE))
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "overcast_debug_image: layer = %d: no such layer (%d set) or it is off",
                        layer, w->state->layer_count);
    if (kind == OVERCAST_DEBUG_WEATHER && (layer < 0 || layer >= OVC_WEATHER_SLOTS))
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "overcast_debug_image: layer = %d: a weather slot is 0..%d", layer,
                        OVC_WEATHER_SLOTS - 1);
    if (kind == OVERCAST_DEBUG_WEATHER && !ovc_weather_state_mapped(w->state))
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT,
                        "overcast_debug_image: the weather map view needs a weather grid or "
                        "regional layers (the global layers alone draw without a map)");
    ovc_frame f;
    overcast_status s = ovc_sky_frame(sky, view, "overcast_debug_image", &f);
    if (s != OVERCAST_OK)
        return s;
    ovc_gl_scope scope = {0};
    ovc_sky_scene_scope(sky, &scope);
    ovc_debug_scope(&scope);
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, sky->gl_policy, sky->gles);
    /* The scene as a frame of this view sees it; the debug views use no jitter. */
    const ovc_jitter still = {{0.5f, 0.5f}, 0, 1, {0.0f, 0.0f}, 1, {0, 0}};
    double sun[2];
    ovc_sky_sun_at(sky, f.latitude_deg, f.longitude_deg, sun);
    ovc_sky_model(sky, &f);
    ovc_sky_scene(sky, &f, view, width, height, &still, sun);
    if (kind == OVERCAST_DEBUG_DENSITY)
        s = ovc_debug_slice(&sky->core, sky->slice_program[sky->model.block.weather_mapped ? 1 : 0],
                            &f, &sky->model.block, width, height, allocator, out);
    else if (kind == OVERCAST_DEBUG_WEATHER)
        s = ovc_wmap_active(&sky->model.wmap)
                ? ovc_debug_weather(&sky->core, &sky->model.wmap, layer, allocator, out)
                : ovc_fail(&sky->core, OVERCAST_GL_ERROR, "overcast_debug_image: the weather map "
                           "could not be made (see the log)");
    else
        s = ovc_debug_map(&sky->core, &sky->model, w, kind, layer, allocator, out);
    ovc_gl_guard_end(&guard);
    return s;
}
