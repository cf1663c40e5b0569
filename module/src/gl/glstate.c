/*
 * glstate.c - the guard around Overcast's GL work; see glstate.h. Only queries of state that
 * both desktop GL 4.3 core and GLES 3.1 define are made. No glGetError: a host's pending error
 * stays the host's.
 */
#include "gl/glstate.h"

#include <string.h>

/* interface.h's sampler type of each unit. */
static const GLenum unit_targets[OVC_UNIT_COUNT] = {
    [OVC_UNIT_NOISE_BASE] = GL_TEXTURE_3D,
    [OVC_UNIT_NOISE_DETAIL] = GL_TEXTURE_3D,
    [OVC_UNIT_NOISE_CURL] = GL_TEXTURE_2D,
    [OVC_UNIT_PROFILE] = GL_TEXTURE_2D,
    [OVC_UNIT_MAPS] = GL_TEXTURE_2D_ARRAY,
    [OVC_UNIT_HOST_DEPTH] = GL_TEXTURE_2D,
    [OVC_UNIT_BLUE_NOISE] = GL_TEXTURE_2D,
    [OVC_UNIT_TAA_RING] = GL_TEXTURE_2D_ARRAY,
    [OVC_UNIT_TAA_DISTANCE_RING] = GL_TEXTURE_2D_ARRAY,
    [OVC_UNIT_CLOUDS] = GL_TEXTURE_2D,
    [OVC_UNIT_WEATHER_MAP] = GL_TEXTURE_2D_ARRAY,
    [OVC_UNIT_MAPS_MAX] = GL_TEXTURE_2D_ARRAY,
    [OVC_UNIT_TAA_HISTORY] = GL_TEXTURE_2D,
    [OVC_UNIT_TAA_COUNT] = GL_TEXTURE_2D,
};

GLenum ovc_gl_unit_target(int unit)
{
    return unit >= 0 && unit < OVC_UNIT_COUNT ? unit_targets[unit] : GL_TEXTURE_2D;
}

static GLenum target_of(const ovc_gl_scope *s, int unit)
{
    return s->unit_target[unit] ? s->unit_target[unit] : unit_targets[unit];
}

static GLenum binding_query(GLenum target)
{
    switch (target) {
    case GL_TEXTURE_3D: return GL_TEXTURE_BINDING_3D;
    case GL_TEXTURE_2D_ARRAY: return GL_TEXTURE_BINDING_2D_ARRAY;
    default: return GL_TEXTURE_BINDING_2D;
    }
}

static int bits(uint32_t x)
{
    int n = 0;
    for (; x; x &= x - 1)
        n++;
    return n;
}

int ovc_gl_scope_queries(const ovc_gl_scope *s)
{
    int n = 0;
    n += (s->groups & OVC_GL_PROGRAM) ? 1 : 0;
    int units = bits(s->units);
    n += units ? 1 + 2 * units : 0;
    n += 6 * bits(s->images);
    n += s->uniform_buffers ? 1 + 3 * bits(s->uniform_buffers) : 0;
    n += s->storage_buffers ? 1 + 3 * bits(s->storage_buffers) : 0;
    bool draw = s->groups & OVC_GL_DRAW, fbos = s->groups & OVC_GL_FRAMEBUFFERS;
    n += (draw || fbos ? 1 : 0) + (fbos ? 1 : 0);
    n += draw ? 2 + 5 + 6 + 2 : 0;
    n += (s->groups & OVC_GL_PIXELS) ? 10 : 0;
    return n;
}

static void save_indexed(GLenum binding, GLenum start, GLenum size, GLuint i, ovc_gl_indexed *out)
{
    glGetIntegeri_v(binding, i, &out->buffer);
    glGetInteger64i_v(start, i, &out->offset);
    glGetInteger64i_v(size, i, &out->size);
}

static void restore_indexed(GLenum target, GLuint i, const ovc_gl_indexed *b)
{
    if (b->buffer == 0 || (b->offset == 0 && b->size == 0))
        glBindBufferBase(target, i, (GLuint)b->buffer);
    else
        glBindBufferRange(target, i, (GLuint)b->buffer, (GLintptr)b->offset,
                          (GLsizeiptr)b->size);
}

static void set_enabled(GLenum cap, GLboolean on)
{
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}

/* GL's initial values of everything a guard covers: what RESET leaves behind. */
static void initial_values(ovc_gl_guard *g)
{
    g->active_texture = GL_TEXTURE0;
    for (int i = 0; i < OVC_IMAGE_COUNT; i++) {
        g->image[i].access = GL_READ_ONLY;
        g->image[i].format = GL_R8;
    }
    g->blend_eq_rgb = g->blend_eq_alpha = GL_FUNC_ADD;
    g->blend_src_rgb = g->blend_src_alpha = GL_ONE;
    g->blend_dst_rgb = g->blend_dst_alpha = GL_ZERO;
    for (int i = 0; i < 4; i++)
        g->colour_mask[i] = GL_TRUE;
    g->depth_mask = GL_TRUE;
    g->pack_alignment = g->unpack_alignment = 4;
}

void ovc_gl_guard_begin(ovc_gl_guard *g, const ovc_gl_scope *scope, ovc_gl_policy policy,
                        bool gles)
{
    memset(g, 0, sizeof *g);
    g->scope = *scope;
    g->policy = policy;
    g->gles = gles;
    if (policy == OVC_GL_POLICY_RESET) {
        initial_values(g);
        /* The viewport has no fixed initial value (it is the surface's size): RESET leaves
         * Overcast's, as the header says. */
        return;
    }
    const ovc_gl_scope *s = scope;
    if (s->groups & OVC_GL_PROGRAM)
        glGetIntegerv(GL_CURRENT_PROGRAM, &g->program);
    if (s->units) {
        glGetIntegerv(GL_ACTIVE_TEXTURE, &g->active_texture);
        for (int u = 0; u < OVC_UNIT_COUNT; u++) {
            if (!(s->units & (1u << u)))
                continue;
            glActiveTexture(GL_TEXTURE0 + (GLenum)u);
            glGetIntegerv(binding_query(target_of(s, u)), &g->texture[u]);
            glGetIntegerv(GL_SAMPLER_BINDING, &g->sampler[u]);
        }
        glActiveTexture((GLenum)g->active_texture);
    }
    for (GLuint i = 0; i < OVC_IMAGE_COUNT; i++) {
        if (!(s->images & (1u << i)))
            continue;
        ovc_gl_image_unit *u = &g->image[i];
        glGetIntegeri_v(GL_IMAGE_BINDING_NAME, i, &u->texture);
        glGetIntegeri_v(GL_IMAGE_BINDING_LEVEL, i, &u->level);
        glGetIntegeri_v(GL_IMAGE_BINDING_LAYERED, i, &u->layered);
        glGetIntegeri_v(GL_IMAGE_BINDING_LAYER, i, &u->layer);
        glGetIntegeri_v(GL_IMAGE_BINDING_ACCESS, i, &u->access);
        glGetIntegeri_v(GL_IMAGE_BINDING_FORMAT, i, &u->format);
    }
    if (s->uniform_buffers)
        glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &g->ubo);
    if (s->storage_buffers)
        glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &g->ssbo);
    for (GLuint i = 0; i < OVC_GL_BUFFER_SLOTS; i++) {
        if (s->uniform_buffers & (1u << i))
            save_indexed(GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START,
                         GL_UNIFORM_BUFFER_SIZE, i, &g->ubo_at[i]);
        if (s->storage_buffers & (1u << i))
            save_indexed(GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START,
                         GL_SHADER_STORAGE_BUFFER_SIZE, i, &g->ssbo_at[i]);
    }
    if (s->groups & (OVC_GL_DRAW | OVC_GL_FRAMEBUFFERS))
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &g->draw_fbo);
    if (s->groups & OVC_GL_FRAMEBUFFERS)
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &g->read_fbo);
    if (s->groups & OVC_GL_DRAW) {
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &g->vao);
        glGetIntegerv(GL_VIEWPORT, g->viewport);
        g->blend = glIsEnabled(GL_BLEND);
        g->depth_test = glIsEnabled(GL_DEPTH_TEST);
        g->cull_face = glIsEnabled(GL_CULL_FACE);
        g->scissor_test = glIsEnabled(GL_SCISSOR_TEST);
        g->stencil_test = glIsEnabled(GL_STENCIL_TEST);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &g->blend_eq_rgb);
        glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &g->blend_eq_alpha);
        glGetIntegerv(GL_BLEND_SRC_RGB, &g->blend_src_rgb);
        glGetIntegerv(GL_BLEND_DST_RGB, &g->blend_dst_rgb);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &g->blend_src_alpha);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &g->blend_dst_alpha);
        glGetBooleanv(GL_COLOR_WRITEMASK, g->colour_mask);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &g->depth_mask);
    }
    if (s->groups & OVC_GL_PIXELS) {
        glGetIntegerv(GL_PACK_ALIGNMENT, &g->pack_alignment);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &g->unpack_alignment);
        glGetIntegerv(GL_PACK_ROW_LENGTH, &g->pack_row_length);
        glGetIntegerv(GL_UNPACK_ROW_LENGTH, &g->unpack_row_length);
        glGetIntegerv(GL_PACK_SKIP_PIXELS, &g->pack_skip_pixels);
        glGetIntegerv(GL_PACK_SKIP_ROWS, &g->pack_skip_rows);
        glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &g->unpack_skip_pixels);
        glGetIntegerv(GL_UNPACK_SKIP_ROWS, &g->unpack_skip_rows);
        glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &g->unpack_image_height);
        glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &g->unpack_skip_images);
        glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &g->pack_buffer);
        glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &g->unpack_buffer);
    }
}

void ovc_gl_guard_end(const ovc_gl_guard *g)
{
    const ovc_gl_scope *s = &g->scope;
    if (s->groups & OVC_GL_PROGRAM)
        glUseProgram((GLuint)g->program);
    if (s->units) {
        for (int u = 0; u < OVC_UNIT_COUNT; u++) {
            if (!(s->units & (1u << u)))
                continue;
            glActiveTexture(GL_TEXTURE0 + (GLenum)u);
            glBindTexture(target_of(s, u), (GLuint)g->texture[u]);
            glBindSampler((GLuint)u, (GLuint)g->sampler[u]);
        }
        glActiveTexture((GLenum)g->active_texture);
    }
    for (GLuint i = 0; i < OVC_IMAGE_COUNT; i++) {
        if (!(s->images & (1u << i)))
            continue;
        const ovc_gl_image_unit *u = &g->image[i];
        glBindImageTexture(i, (GLuint)u->texture, u->level, (GLboolean)u->layered, u->layer,
                           (GLenum)u->access, (GLenum)u->format);
    }
    for (GLuint i = 0; i < OVC_GL_BUFFER_SLOTS; i++) {
        if (s->uniform_buffers & (1u << i))
            restore_indexed(GL_UNIFORM_BUFFER, i, &g->ubo_at[i]);
        if (s->storage_buffers & (1u << i))
            restore_indexed(GL_SHADER_STORAGE_BUFFER, i, &g->ssbo_at[i]);
    }
    /* Indexed binds also set the generic binding, so the generic ones go last. */
    if (s->uniform_buffers)
        glBindBuffer(GL_UNIFORM_BUFFER, (GLuint)g->ubo);
    if (s->storage_buffers)
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, (GLuint)g->ssbo);
    if (s->groups & OVC_GL_FRAMEBUFFERS)
        glBindFramebuffer(GL_READ_FRAMEBUFFER, (GLuint)g->read_fbo);
    if (s->groups & (OVC_GL_DRAW | OVC_GL_FRAMEBUFFERS))
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)g->draw_fbo);
    if (s->groups & OVC_GL_DRAW) {
        glBindVertexArray((GLuint)g->vao);
        if (g->policy == OVC_GL_POLICY_RESTORE)
            glViewport(g->viewport[0], g->viewport[1], g->viewport[2], g->viewport[3]);
        set_enabled(GL_BLEND, g->blend);
        set_enabled(GL_DEPTH_TEST, g->depth_test);
        set_enabled(GL_CULL_FACE, g->cull_face);
        set_enabled(GL_SCISSOR_TEST, g->scissor_test);
        set_enabled(GL_STENCIL_TEST, g->stencil_test);
        glBlendEquationSeparate((GLenum)g->blend_eq_rgb, (GLenum)g->blend_eq_alpha);
        glBlendFuncSeparate((GLenum)g->blend_src_rgb, (GLenum)g->blend_dst_rgb,
                            (GLenum)g->blend_src_alpha, (GLenum)g->blend_dst_alpha);
        glColorMask(g->colour_mask[0], g->colour_mask[1], g->colour_mask[2], g->colour_mask[3]);
        glDepthMask(g->depth_mask);
    }
    if (s->groups & OVC_GL_PIXELS) {
        glPixelStorei(GL_PACK_ALIGNMENT, g->pack_alignment);
        glPixelStorei(GL_UNPACK_ALIGNMENT, g->unpack_alignment);
        glPixelStorei(GL_PACK_ROW_LENGTH, g->pack_row_length);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, g->unpack_row_length);
        glPixelStorei(GL_PACK_SKIP_PIXELS, g->pack_skip_pixels);
        glPixelStorei(GL_PACK_SKIP_ROWS, g->pack_skip_rows);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, g->unpack_skip_pixels);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, g->unpack_skip_rows);
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, g->unpack_image_height);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, g->unpack_skip_images);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, (GLuint)g->pack_buffer);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, (GLuint)g->unpack_buffer);
    }
}

void ovc_gl_bind_unit(int unit, GLenum target, GLuint texture)
{
    glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
    glBindTexture(target ? target : unit_targets[unit], texture);
    glBindSampler((GLuint)unit, 0);
}
