/*
 * composite.h - the clouds over the host's colour (composite.c, shaders/composite/): a
 * full-screen triangle into the host's framebuffer within its viewport, premultiplied,
 * out = clouds + host * transmittance, alpha left alone.
 */
#ifndef OVERCAST_COMPOSITE_H
#define OVERCAST_COMPOSITE_H

#include "gl/shader.h"

typedef struct ovc_composite {
    GLuint program;
    GLuint vao;             /* empty: the triangle comes from gl_VertexID */
} ovc_composite;

/* Builds the program; a failure is in env->msg and the log. */
overcast_status ovc_composite_create(ovc_composite *c, const ovc_shader_env *env);
void ovc_composite_destroy(ovc_composite *c);

/* Whether `framebuffer` can be drawn into (complete); else OVERCAST_INVALID_ARGUMENT with the
 * reason in `msg`. Binds it as the draw framebuffer (the caller's guard covers
 * OVC_GL_DRAW). */
overcast_status ovc_composite_check_target(GLuint framebuffer, overcast_message *msg);

/* Draws `clouds` (RGBA16F: premultiplied radiance, transmittance) over the bound draw
 * framebuffer within `viewport`. */
void ovc_composite_draw(const ovc_composite *c, GLuint clouds, const int viewport[4]);

/* The GL state check_target and draw change. */
void ovc_composite_scope(ovc_gl_scope *scope);

#endif
