/*
 * reference.c - runs truth/shaders/reference.comp.glsl, whose paths persist between
 * dispatches (each advances a pixel's path by at most OVC_TRUTH_STEPS tentative collisions),
 * until every pixel has all its samples, and turns the sums into means and standard errors;
 * see overcast_truth.h.
 */
#include "overcast_truth.h"

#include "sky/sky.h"
#include "truth_interface.h"

#include <math.h>
#include <string.h>

/* The tracer's shaders, embedded at build time (truth/shaders, names "truth/..."). */
extern const ovc_shader_table ovc_truth_shaders;

overcast_status overcast_truth_render(overcast_sky *sky, const overcast_view *view, int samples,
                                      uint32_t seed, overcast_truth_image *out)
{
    return overcast_truth_render_orders(sky, view, samples, seed, 0, out);
}

overcast_status overcast_truth_render_orders(overcast_sky *sky, const overcast_view *view,
                                             int samples, uint32_t seed, int max_order,
                                             overcast_truth_image *out)
{
    if (!sky || !out)
        return OVERCAST_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (samples < 1 || samples > 1 << 20)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT, "overcast_truth_render: samples "
                        "= %d: must be 1..%d", samples, 1 << 20);
    if (max_order < 0)
        return ovc_fail(&sky->core, OVERCAST_INVALID_ARGUMENT, "overcast_truth_render: "
                        "max_order = %d: must be 0 (all orders) or more", max_order);
    ovc_frame f;
    overcast_status s = ovc_sky_frame(sky, view, "overcast_truth_render", &f);
    if (s != OVERCAST_OK)
        return s;
    const int w = view->viewport[2], h = view->viewport[3], n = w * h;
    const overcast_allocator *a = &sky->core.allocator;
    out->rgbt = ovc_alloc(a, (size_t)n * 4 * sizeof(float));
    out->std_error = ovc_alloc(a, (size_t)n * sizeof(float));
    float *zeros = ovc_calloc(a, (size_t)n * 4, sizeof(float));
    if (!out->rgbt || !out->std_error || !zeros) {
        ovc_free(a, zeros);
        overcast_truth_release(sky, out);
        return ovc_fail(&sky->core, OVERCAST_OUT_OF_MEMORY, "overcast_truth_render: no memory "
                        "for %dx%d", w, h);
    }
    ovc_gl_scope scope = {0};
    ovc_sky_scene_scope(sky, &scope);
    scope.storage_buffers = 1u << OVC_TRUTH_SSBO_ACCUM | 1u << OVC_TRUTH_SSBO_MOMENTS |
                            1u << OVC_TRUTH_SSBO_PATHS | 1u << OVC_TRUTH_SSBO_ACTIVE;
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, sky->gl_policy, sky->gles);
    ovc_sky_model(sky, &f);
    /* The variant of the density the model now draws with (render.h). */
    ovc_shader_env env = ovc_sky_shader_env(sky, &ovc_truth_shaders);
    env.defines = sky->model.block.weather_mapped ? OVC_WEATHER_MAPPED_DEFINE : NULL;
    GLuint program = 0;
    s = ovc_program_build(&env, "truth/reference.comp.glsl", NULL, &program);
    if (s == OVERCAST_OK) {
        /* The scene as a still frame of this view sees it (the tracer jitters itself). */
        const ovc_jitter still = {{0.5f, 0.5f}, 0, 1, {0.0f, 0.0f}, 1, {0, 0}};
        double sun[2];
        ovc_sky_sun_at(sky, f.latitude_deg, f.longitude_deg, sun);
        ovc_sky_scene(sky, &f, view, w, h, &still, sun);
        GLuint ssbo[4];
        glGenBuffers(4, ssbo);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TRUTH_SSBO_ACCUM, ssbo[0]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)n * 4 * (GLsizeiptr)sizeof(float),
                     zeros, GL_DYNAMIC_COPY);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TRUTH_SSBO_MOMENTS, ssbo[1]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)n * (GLsizeiptr)sizeof(float), zeros,
                     GL_DYNAMIC_COPY);
        /* The paths: all zero is every pixel at its first sample's start. */
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TRUTH_SSBO_PATHS, ssbo[2]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)n * OVC_TRUTH_PATH_BYTES, NULL,
                     GL_DYNAMIC_COPY);
        for (int k = 0; k < OVC_TRUTH_PATH_BYTES / 16; k++)
            glBufferSubData(GL_SHADER_STORAGE_BUFFER, (GLintptr)k * n * 16, (GLsizeiptr)n * 16,
                            zeros);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TRUTH_SSBO_ACTIVE, ssbo[3]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(GLuint), NULL, GL_DYNAMIC_READ);
        glUseProgram(program);
        glUniform2i(glGetUniformLocation(program, "u_size"), w, h);
        glUniform1ui(glGetUniformLocation(program, "u_seed"), seed);
        glUniform1i(glGetUniformLocation(program, "u_samples"), samples);
        glUniform1i(glGetUniformLocation(program, "u_max_order"), max_order);
        /* Dispatch until no pixel has work left. The cap only guards against a hang (a path
         * that never ends would be a bug): 256 dispatches of OVC_TRUTH_STEPS collisions per
         * sample is hundreds of times what a walk through a tau-50 deck takes. A pixel still
         * busy at the cap is counted in paths_cut. */
        const long cap = 64 + 256L * samples;
        GLuint busy = 1;
        long rounds = 0;
        while (busy > 0 && rounds < cap) {
            const GLuint none = 0;
            glBindBuffer(GL_SHADER_STORAGE_BUFFER, ssbo[3]);
            glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof none, &none);
            glDispatchCompute((GLuint)(w + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE,
                              (GLuint)(h + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE, 1);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
            const GLuint *count = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, sizeof busy,
                                                   GL_MAP_READ_BIT);
            busy = count ? *count : 0;
            glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
            if (!count) {
                s = ovc_fail(&sky->core, OVERCAST_GL_ERROR, "overcast_truth_render: the work "
                             "counter could not be read");
                break;
            }
            rounds++;
        }
        out->paths_cut = busy;
        out->dispatches = rounds;
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, ssbo[0]);
        const float *sum = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0,
                                            (GLsizeiptr)n * 4 * (GLsizeiptr)sizeof(float),
                                            GL_MAP_READ_BIT);
        if (sum)
            for (int i = 0; i < n * 4; i++)
                out->rgbt[i] = (float)((double)sum[i] / samples);
        glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, ssbo[1]);
        const float *m2 = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0,
                                           (GLsizeiptr)n * (GLsizeiptr)sizeof(float),
                                           GL_MAP_READ_BIT);
        if (m2)
            for (int i = 0; i < n; i++) {
                const float *c = out->rgbt + 4 * i;
                double mean = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
                double var = fmax((double)m2[i] / samples - mean * mean, 0.0);
                out->std_error[i] = (float)sqrt(var / fmax(samples - 1, 1));
            }
        glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
        if (!sum || !m2)
            s = ovc_fail(&sky->core, OVERCAST_GL_ERROR, "overcast_truth_render: the result "
                         "buffers could not be read");
        glDeleteBuffers(4, ssbo);
        out->width = w;
        out->height = h;
        out->samples = samples;
    }
    ovc_gl_guard_end(&guard);
    if (program)
        glDeleteProgram(program);
    ovc_free(a, zeros);
    if (s != OVERCAST_OK)
        overcast_truth_release(sky, out);
    return s;
}

void overcast_truth_release(overcast_sky *sky, overcast_truth_image *image)
{
    if (!sky || !image)
        return;
    ovc_free(&sky->core.allocator, image->rgbt);
    ovc_free(&sky->core.allocator, image->std_error);
    memset(image, 0, sizeof *image);
}
