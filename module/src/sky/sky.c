/*
 * sky.c - the sky object: defaults of the desc, the context check, creation (every program,
 * table and texture that does not depend on the viewport) and destruction, and the sky's
 * shader environment.
 */
#define _POSIX_C_SOURCE 200809L
#include "sky/sky.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

ovc_shader_env ovc_sky_shader_env(overcast_sky *sky, const ovc_shader_table *extra)
{
    ovc_shader_env env = {&sky->core.allocator, sky->shader_dir, sky->gles, sky->core.log,
                          sky->core.log_user, &sky->core.last_error, extra, sky->gl_policy, NULL};
    return env;
}

/* Fails creation: the message goes to the desc's log, as there is no sky to keep it. */
static overcast_status create_fail(const overcast_desc *d, overcast_status status,
                                   const char *fmt, ...) OVC_PRINTF(3, 4);
static overcast_status create_fail(const overcast_desc *d, overcast_status status,
                                   const char *fmt, ...)
{
    char text[sizeof(overcast_message)];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    ovc_log(d->log, d->log_user, OVERCAST_LOG_ERROR, "overcast_create: %s", text);
    return status;
}

/* What Overcast needs of a context: compute shaders with 8x8 work groups, four image units
 * (the cloud, history and output images of one pass), a texture unit for each of
 * interface.h's units, 128^3 3D textures (the base noise), and float colour buffers (HDR
 * cloud targets; core in GL, EXT_color_buffer_float or ES 3.2 in ES). */
static overcast_status check_context(const overcast_desc *d, overcast_sky *sky)
{
    const char *version = (const char *)glGetString(GL_VERSION);
    if (!version)
        return create_fail(d, OVERCAST_GL_ERROR,
                           "no GL context is current on this thread (glGetString(GL_VERSION) "
                           "returned NULL); make the host's context current first");
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    snprintf(sky->version, sizeof sky->version, "%s", version);
    snprintf(sky->renderer, sizeof sky->renderer, "%s", renderer ? renderer : "(unknown)");
    sky->gles = !epoxy_is_desktop_gl();
    sky->gl_version = epoxy_gl_version();
    int need = sky->gles ? 31 : 43;
    if (sky->gl_version < need)
        return create_fail(d, OVERCAST_GL_ERROR,
                           "the current context is %s %d.%d (\"%s\", renderer %s); Overcast "
                           "needs OpenGL 4.3 core or OpenGL ES 3.1 for compute shaders",
                           sky->gles ? "OpenGL ES" : "OpenGL", sky->gl_version / 10,
                           sky->gl_version % 10, version, sky->renderer);
    if (sky->gles && sky->gl_version < 32 && !epoxy_has_gl_extension("GL_EXT_color_buffer_float"))
        return create_fail(d, OVERCAST_GL_ERROR,
                           "OpenGL ES %d.%d context without GL_EXT_color_buffer_float (renderer "
                           "%s); Overcast renders to float colour buffers",
                           sky->gl_version / 10, sky->gl_version % 10, sky->renderer);
    static const struct { GLenum name; GLint index; GLint need; const char *what; } limits[] = {
        {GL_MAX_COMPUTE_WORK_GROUP_SIZE, 0, OVC_GROUP_SIDE, "GL_MAX_COMPUTE_WORK_GROUP_SIZE[x]"},
        {GL_MAX_COMPUTE_WORK_GROUP_SIZE, 1, OVC_GROUP_SIDE, "GL_MAX_COMPUTE_WORK_GROUP_SIZE[y]"},
        {GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, -1, OVC_GROUP_SIDE * OVC_GROUP_SIDE,
         "GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS"},
        {GL_MAX_COMPUTE_IMAGE_UNIFORMS, -1, 4, "GL_MAX_COMPUTE_IMAGE_UNIFORMS"},
        {GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS, -1, OVC_UNIT_COUNT,
         "GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS"},
        {GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, -1, OVC_UNIT_COUNT,
         "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS"},
        {GL_MAX_UNIFORM_BUFFER_BINDINGS, -1, OVC_UBO_COUNT, "GL_MAX_UNIFORM_BUFFER_BINDINGS"},
        {GL_MAX_3D_TEXTURE_SIZE, -1, OVC_NOISE_BASE_SIZE, "GL_MAX_3D_TEXTURE_SIZE"},
    };
    for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
        GLint value = 0;
        if (limits[i].index >= 0)
            glGetIntegeri_v(limits[i].name, (GLuint)limits[i].index, &value);
        else
            glGetIntegerv(limits[i].name, &value);
        if (value < limits[i].need)
            return create_fail(d, OVERCAST_GL_ERROR,
                               "%s is %d on renderer %s (%s); Overcast needs at least %d",
                               limits[i].what, value, sky->renderer, version, limits[i].need);
    }
    return OVERCAST_OK;
}

/* The GL objects every frame uses, made once: the programs, the noise and the tables, the
 * blocks, the blue noise. The viewport's textures come with the first frame at a size. */
static overcast_status build(overcast_sky *sky)
{
    ovc_shader_env env = ovc_sky_shader_env(sky, NULL);
    ovc_gl_scope scope = {0};
    scope.uniform_buffers = 1u << OVC_UBO_FRAME;
    scope.units = 1u << OVC_UNIT_BLUE_NOISE;
    scope.groups = OVC_GL_PIXELS;
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, sky->gl_policy, sky->gles);
    overcast_status s = ovc_render_create(&sky->render, &env, sky->quality);
    if (s == OVERCAST_OK)
        s = ovc_temporal_create(&sky->temporal, &sky->core, &env, sky->seed);
    if (s == OVERCAST_OK)
        s = ovc_composite_create(&sky->composite, &env);
    if (s == OVERCAST_OK)
        for (int v = 0; v < 2 && s == OVERCAST_OK; v++) {
            ovc_shader_env variant = env;
            variant.defines = v ? OVC_WEATHER_MAPPED_DEFINE : NULL;
            s = ovc_program_build(&variant, "debug/slice.comp.glsl", NULL,
                                  &sky->slice_program[v]);
        }
    if (s == OVERCAST_OK) {
        GLint align = 256;
        glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
        align = align < 1 || align > 256 ? 256 : align;
        const size_t sizes[OVC_UBO_COUNT] = {
            [OVC_UBO_FRAME] = sizeof(ovc_frame_block), [OVC_UBO_LAYERS] = sizeof(ovc_layers_block),
            [OVC_UBO_RENDER] = sizeof(ovc_render_block),
            [OVC_UBO_TEMPORAL] = sizeof(ovc_temporal_block)};
        size_t at = 0;
        for (int b = 0; b < OVC_UBO_COUNT; b++) {
            sky->constants_at[b] = (GLintptr)at;
            at += (sizes[b] + (size_t)align - 1) / (size_t)align * (size_t)align;
        }
        sky->constants_size = (GLsizeiptr)at;
        if (!sky->gles) { /* timestamps are core GL 3.3; GLES has them only as an extension */
            glGenQueries(2 * OVC_TIMESTAMPS, &sky->timer[0][0]);
            /* A query object exists from its first use: use each now, not in a frame. */
            for (int i = 0; i < 2 * OVC_TIMESTAMPS; i++)
                glQueryCounter(sky->timer[i / OVC_TIMESTAMPS][i % OVC_TIMESTAMPS], GL_TIMESTAMP);
        }
        sky->stats.clouds_ms = sky->stats.taa_ms = sky->stats.composite_ms = -1.0;
        glGenBuffers(1, &sky->constants_ubo);
        glBindBuffer(GL_UNIFORM_BUFFER, sky->constants_ubo);
        glBufferData(GL_UNIFORM_BUFFER, sky->constants_size, NULL, GL_DYNAMIC_DRAW);
    }
    ovc_gl_guard_end(&guard);
    /* The model last: its noise is the slow step (0.5 s on a CPU rasteriser), so a failure
     * before it (a shader, memory) costs none. */
    if (s == OVERCAST_OK)
        s = ovc_model_create(&sky->model, &sky->core, &env, sky->seed);
    return s;
}

overcast_status overcast_create(const overcast_desc *desc, overcast_sky **out_sky)
{
    static const overcast_desc defaults = {0};
    const overcast_desc *d = desc ? desc : &defaults;
    if (!out_sky)
        return create_fail(d, OVERCAST_INVALID_ARGUMENT, "out_sky is NULL");
    *out_sky = NULL;
    if (!d->allocator.alloc != !d->allocator.free)
        return create_fail(d, OVERCAST_INVALID_ARGUMENT,
                           "desc.allocator: alloc is %s but free is %s; set both or neither",
                           d->allocator.alloc ? "set" : "NULL",
                           d->allocator.free ? "set" : "NULL");
    if ((int)d->quality < OVERCAST_QUALITY_DEFAULT || (int)d->quality > OVERCAST_QUALITY_SEED)
        return create_fail(d, OVERCAST_INVALID_ARGUMENT,
                           "desc.quality = %d: must be 0 (default) or an overcast_quality value "
                           "1..%d", (int)d->quality, (int)OVERCAST_QUALITY_SEED);
    if ((int)d->gl_state < OVERCAST_GL_STATE_DEFAULT || (int)d->gl_state > OVERCAST_GL_STATE_RESET)
        return create_fail(d, OVERCAST_INVALID_ARGUMENT,
                           "desc.gl_state = %d: must be 0 (default) or an "
                           "overcast_gl_state_policy value 1..%d", (int)d->gl_state,
                           (int)OVERCAST_GL_STATE_RESET);
    if (d->given & ~(unsigned)OVERCAST_DESC_GIVEN_SEED)
        return create_fail(d, OVERCAST_INVALID_ARGUMENT,
                           "desc.given = 0x%x: bits 0x%x are no OVERCAST_DESC_GIVEN_* flag",
                           d->given, d->given & ~(unsigned)OVERCAST_DESC_GIVEN_SEED);

    struct stat st;
    if (d->shader_dir && (stat(d->shader_dir, &st) != 0 || !S_ISDIR(st.st_mode)))
        return create_fail(d, OVERCAST_INVALID_ARGUMENT,
                           "desc.shader_dir = \"%s\": not a directory", d->shader_dir);

    overcast_allocator allocator = ovc_allocator_resolve(&d->allocator);
    overcast_sky *sky = ovc_calloc(&allocator, 1, sizeof *sky);
    if (!sky)
        return create_fail(d, OVERCAST_OUT_OF_MEMORY, "allocating the sky (%zu bytes)",
                           sizeof *sky);
    sky->core.allocator = allocator;
    sky->core.log = d->log;
    sky->core.log_user = d->log_user;
    sky->quality = d->quality ? d->quality : OVERCAST_QUALITY_BALANCED;
    sky->seed = (d->given & OVERCAST_DESC_GIVEN_SEED) || d->seed ? d->seed : 1u;
    sky->gl_policy = d->gl_state == OVERCAST_GL_STATE_RESET ? OVC_GL_POLICY_RESET
                                                            : OVC_GL_POLICY_RESTORE;
    sky->sun.azimuth_deg = 135.0;
    sky->sun.elevation_deg = 45.0;
    overcast_status s = check_context(d, sky);
    if (s == OVERCAST_OK && ovc_weather_init(&sky->weather, &sky->core.allocator) != OVERCAST_OK)
        s = create_fail(d, OVERCAST_OUT_OF_MEMORY, "allocating the weather");
    if (s == OVERCAST_OK && d->shader_dir) {
        sky->shader_dir = ovc_strdup(&sky->core.allocator, d->shader_dir);
        if (!sky->shader_dir)
            s = create_fail(d, OVERCAST_OUT_OF_MEMORY, "copying desc.shader_dir");
    }
    if (s == OVERCAST_OK)
        s = build(sky); /* a failure is in the log already (the sky's log is desc.log) */
    if (s != OVERCAST_OK) {
        overcast_destroy(sky);
        return s;
    }
    ovc_core_log(&sky->core, OVERCAST_LOG_INFO, "overcast %d.%d.%d on %s (%s)",
                 OVERCAST_VERSION_MAJOR, OVERCAST_VERSION_MINOR, OVERCAST_VERSION_PATCH,
                 sky->renderer, sky->version);
    *out_sky = sky;
    return OVERCAST_OK;
}

void overcast_destroy(overcast_sky *sky)
{
    if (!sky)
        return;
    overcast_allocator allocator = sky->core.allocator;
    ovc_composite_destroy(&sky->composite);
    ovc_temporal_destroy(&sky->temporal);
    ovc_render_destroy(&sky->render);
    ovc_model_destroy(&sky->model);
    ovc_weather_destroy(&sky->weather);
    for (int v = 0; v < 2; v++)
        if (sky->slice_program[v])
            glDeleteProgram(sky->slice_program[v]);
    if (sky->constants_ubo)
        glDeleteBuffers(1, &sky->constants_ubo);
    if (sky->timer[0][0])
        glDeleteQueries(2 * OVC_TIMESTAMPS, &sky->timer[0][0]);
    ovc_free(&allocator, sky->shader_dir);
    ovc_free(&allocator, sky);
}

const char *overcast_last_error(const overcast_sky *sky)
{
    return sky ? sky->core.last_error.text : "overcast_last_error: sky is NULL";
}

const char *overcast_renderer(const overcast_sky *sky)
{
    return sky ? sky->renderer : "";
}

const char *overcast_gl_version(const overcast_sky *sky)
{
    return sky ? sky->version : "";
}
