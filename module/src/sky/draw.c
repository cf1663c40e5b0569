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
    glBindBufferBase(GL_UNIFORM_BUFFER, OVC_UBO_FRAME, sky->frame_ubo);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof sky->frame_block, &sky->frame_block);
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
    ovc_model_bind(&sky->model);
}

void ovc_sky_scene_scope(const overcast_sky *sky, ovc_gl_scope *scope)
{
    scope->uniform_buffers |= 1u << OVC_UBO_FRAME | 1u << OVC_UBO_RENDER;
    ovc_model_scope(&sky->model, &sky->weather, scope);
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
            s = ovc_temporal_targets(&sky->temporal, &sky->core, width, height);
        if (s != OVERCAST_OK) {
            ovc_gl_guard_end(&guard);
            return s;
        }
        ovc_sky_model(sky, &f);
        ovc_temporal_inputs ti;
        memset(&ti, 0, sizeof ti);
        ti.frame = &f;
        ti.view = view;
        ti.anchor = &sky->anchor;
        ovc_sky_sun_at(sky, f.latitude_deg, f.longitude_deg, ti.sun);
        ti.scene = sky->scene;
        ti.layer_count = ovc_sky_layer_winds(sky, ti.wind_speed_mps);
        ti.width = width;
        ti.height = height;
        ovc_jitter jitter;
        int layer = 0;
        ovc_temporal_begin(&sky->temporal, &ti, &jitter, &layer);
        ovc_sky_scene(sky, &f, view, width, height, &jitter, ti.sun);
        ovc_render_clouds(&sky->render, view->depth_texture, sky->temporal.ring,
                          sky->temporal.distance_ring, layer);
        ovc_temporal_resolve(&sky->temporal, &ti);
        sky->rendered = true;
    }
    if (composite)
        ovc_composite_draw(&sky->composite, sky->temporal.output, view->viewport);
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
    const ovc_jitter still = {{0.5f, 0.5f}, 0, 1, {0.0f, 0.0f}};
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
