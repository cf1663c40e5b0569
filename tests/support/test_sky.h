/*
 * test_sky.h - the steps of a frame that the GPU tests take one at a time, to probe the cloud
 * field a render would march: a view's frame with the model brought up to date for it, and the
 * blocks and textures a probe kernel reads.
 */
#ifndef OVERCAST_TEST_SKY_H
#define OVERCAST_TEST_SKY_H

#include "kernels.h"
#include "sky/sky.h"

/* The frame of `v` (the anchor moved as a render would move it) and the model (maps, layers
 * block) made for it. */
static inline overcast_status test_sky_frame(overcast_sky *sky, const overcast_view *v,
                                             ovc_frame *f)
{
    overcast_status s = ovc_sky_frame(sky, v, "test", f);
    if (s == OVERCAST_OK)
        ovc_model_update(&sky->model, &sky->core, &sky->weather, &sky->anchor, f);
    return s;
}

/* Binds what density.glsl reads: the frame block in `frame_ubo`, the layers block and the
 * model's textures. */
static inline void test_bind_model(const overcast_sky *sky, GLuint frame_ubo)
{
    ovc_sky_upload((overcast_sky *)sky); /* the layers block, as a frame would */
    glBindBufferBase(GL_UNIFORM_BUFFER, OVC_UBO_FRAME, frame_ubo);
    ovc_model_bind(&sky->model);
}

/* Makes the frame of `v` and its model (test_sky_frame), uploads the frame block into
 * `frame_ubo`, binds it and the model (test_bind_model) and binds `out_buffer` at
 * OVC_TEST_SSBO_OUT: what a probe kernel needs to run. */
static inline overcast_status test_probe_view(overcast_sky *sky, const overcast_view *v,
                                              GLuint frame_ubo, GLuint out_buffer)
{
    ovc_frame f;
    overcast_status s = test_sky_frame(sky, v, &f);
    if (s != OVERCAST_OK)
        return s;
    ovc_frame_block block;
    ovc_frame_block_fill(&f, &block);
    glBindBuffer(GL_UNIFORM_BUFFER, frame_ubo);
    glBufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STATIC_DRAW);
    test_bind_model(sky, frame_ubo);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OVC_TEST_SSBO_OUT, out_buffer);
    return OVERCAST_OK;
}

/* Runs tests/column_probe.comp.glsl (`program`, the model bound) over side x side columns
 * `spacing` metres apart through block layer `layer` and reads their optical depths into
 * `tau` (side * side floats) through `buffer`, already bound at OVC_TEST_SSBO_OUT. */
static inline void test_column_depths(GLuint program, GLuint buffer, int layer, int side,
                                      float spacing, float *tau)
{
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_layer"), layer);
    glUniform1i(glGetUniformLocation(program, "u_size"), side);
    glUniform1f(glGetUniformLocation(program, "u_spacing"), spacing);
    glDispatchCompute((GLuint)(side / OVC_GROUP_SIDE), (GLuint)(side / OVC_GROUP_SIDE), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    size_t bytes = (size_t)side * (size_t)side * sizeof(float);
    const float *got = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, (GLsizeiptr)bytes,
                                        GL_MAP_READ_BIT);
    memcpy(tau, got, bytes);
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
}

#endif
