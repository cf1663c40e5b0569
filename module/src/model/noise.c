/*
 * noise.c - creates the cloud model's tileable noise textures (noise.h): for each, a compute
 * program from shaders/model/noise_*.comp.glsl writes level 0 through an image unit,
 * glGenerateMipmap fills the chain, and the program is deleted. The host's GL state is saved
 * before and restored after (gl/glstate.h). Failures are found without glGetError, which
 * would clear a host's pending error: a program reports its own compile and link status, and a texture whose storage could
 * not be allocated is not immutable afterwards.
 */
#include "model/noise.h"

#include "gl/glstate.h"

#include <string.h>

typedef struct noise_kind {
    const char *name;
    const char *entry;
    int size;      /* texels along each axis */
    int levels;    /* log2(size) + 1: the full mip chain */
    bool volume;   /* GL_TEXTURE_3D, else GL_TEXTURE_2D */
    int local;     /* work-group size along each axis, as in the entry's layout */
} noise_kind;

static const noise_kind kinds[OVC_NOISE_COUNT] = {
    {"base", "model/noise_base.comp.glsl", OVC_NOISE_BASE_SIZE, 8, true, OVC_NOISE_GROUP_SIDE},
    {"detail", "model/noise_detail.comp.glsl", OVC_NOISE_DETAIL_SIZE, 6, true,
     OVC_NOISE_GROUP_SIDE},
    {"curl", "model/noise_curl.comp.glsl", OVC_NOISE_CURL_SIZE, 8, false, OVC_GROUP_SIDE},
};

static overcast_status fail(const ovc_shader_env *env, overcast_status s, const char *what,
                            const char *detail)
{
    ovc_message_set(env->msg, s, "noise %s: %s", what, detail);
    ovc_log(env->log, env->log_user, OVERCAST_LOG_ERROR, "noise %s: %s", what, detail);
    return s;
}

/* Allocates and fills one texture; the caller saved and restores the state it touches. */
static overcast_status fill(const ovc_shader_env *env, uint32_t seed, const noise_kind *k,
                            GLuint *out_texture)
{
    GLuint program = 0;
    overcast_status s = ovc_program_build(env, k->entry, NULL, &program);
    if (s != OVERCAST_OK)
        return s;
    GLenum target = k->volume ? GL_TEXTURE_3D : GL_TEXTURE_2D;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    ovc_gl_bind_unit(OVC_UNIT_NOISE_BASE, target, texture);
    if (k->volume)
        glTexStorage3D(target, k->levels, GL_RGBA8, k->size, k->size, k->size);
    else
        glTexStorage2D(target, k->levels, GL_RGBA8, k->size, k->size);
    GLint immutable = GL_FALSE;
    glGetTexParameteriv(target, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    if (!immutable) {
        glDeleteTextures(1, &texture);
        glDeleteProgram(program);
        return fail(env, OVERCAST_GL_ERROR, k->name,
                    "the driver could not allocate the RGBA8 texture (out of memory?)");
    }
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (k->volume)
        glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_REPEAT);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glUseProgram(program);
    glUniform1ui(glGetUniformLocation(program, "u_seed"), seed);
    glBindImageTexture(OVC_IMAGE_NOISE, texture, 0, k->volume ? GL_TRUE : GL_FALSE, 0,
                       GL_WRITE_ONLY, GL_RGBA8);
    GLuint groups = (GLuint)(k->size / k->local);
    glDispatchCompute(groups, groups, k->volume ? groups : 1);
    /* Whatever reads the texture next must see the image stores: the density shader's
     * fetches, a framebuffer readback, and the mip generation, which no barrier bit names, so
     * all of them (once per sky). */
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glGenerateMipmap(target);
    /* Still current, so GL frees it when the caller's restore rebinds the host's program. */
    glDeleteProgram(program);
    *out_texture = texture;
    return OVERCAST_OK;
}

overcast_status ovc_noise_generate(const ovc_shader_env *env, uint32_t seed, int which,
                                   GLuint *out_texture, int *out_size)
{
    *out_texture = 0;
    *out_size = 0;
    if (which < 0 || which >= OVC_NOISE_COUNT)
        return ovc_message_set(env->msg, OVERCAST_INVALID_ARGUMENT,
                               "noise texture %d: must be 0 (base), 1 (detail) or 2 (curl)",
                               which);
    ovc_gl_scope scope = {0};
    scope.groups = OVC_GL_PROGRAM;
    scope.units = 1u << OVC_UNIT_NOISE_BASE;
    scope.unit_target[OVC_UNIT_NOISE_BASE] = kinds[which].volume ? GL_TEXTURE_3D : GL_TEXTURE_2D;
    scope.images = 1u << OVC_IMAGE_NOISE;
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, env->policy, env->gles);
    overcast_status s = fill(env, seed, &kinds[which], out_texture);
    ovc_gl_guard_end(&guard);
    if (s == OVERCAST_OK)
        *out_size = kinds[which].size;
    return s;
}

overcast_status ovc_noise_create(const ovc_shader_env *env, uint32_t seed, ovc_noise *out)
{
    memset(out, 0, sizeof *out);
    GLuint *textures[OVC_NOISE_COUNT] = {&out->base, &out->detail, &out->curl};
    int *sizes[OVC_NOISE_COUNT] = {&out->base_size, &out->detail_size, &out->curl_size};
    for (int i = 0; i < OVC_NOISE_COUNT; i++) {
        overcast_status s = ovc_noise_generate(env, seed, i, textures[i], sizes[i]);
        if (s != OVERCAST_OK) {
            ovc_noise_destroy(out);
            return s;
        }
    }
    return OVERCAST_OK;
}

void ovc_noise_destroy(ovc_noise *n)
{
    if (!n)
        return;
    GLuint textures[OVC_NOISE_COUNT] = {n->base, n->detail, n->curl};
    for (int i = 0; i < OVC_NOISE_COUNT; i++)
        if (textures[i])
            glDeleteTextures(1, &textures[i]);
    memset(n, 0, sizeof *n);
}
