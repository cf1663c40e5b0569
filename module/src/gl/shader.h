/*
 * shader.h - loading, assembling and compiling Overcast's GLSL (gl/shader.c).
 *
 * Shader files live in tables embedded at build time (cmake/embed_shaders.cmake): the
 * library's own (shaders/, names like "model/density.glsl"), and tables that tools add (the
 * ground-truth tracer's "truth/...", the tests' kernels "tests/..."). A name is a path below a
 * table's root; `#include "dir/file.glsl"` names files the same way, from the root (never
 * relative to the including file, never with "..").
 */
#ifndef OVERCAST_SHADER_H
#define OVERCAST_SHADER_H

#include "core/core.h"
#include "gl/glstate.h"

#include <epoxy/gl.h>

typedef enum ovc_stage {
    OVC_STAGE_COMPUTE = 0,
    OVC_STAGE_VERTEX,
    OVC_STAGE_FRAGMENT
} ovc_stage;

/* One shader source file, embedded at build time. */
typedef struct ovc_shader_file {
    const char *name;     /* path below the table's root, e.g. "render/phase.glsl" */
    const char *source;   /* NUL-terminated text */
    size_t size;          /* bytes, without the NUL */
} ovc_shader_file;

/* A table of files, and the table searched after it (NULL: the library's is next). */
typedef struct ovc_shader_table {
    const ovc_shader_file *files;
    size_t count;
    const struct ovc_shader_table *next;
} ovc_shader_table;

/* The library's shaders, and the generated piece every program starts with (gl/interface.h
 * as GLSL, line for line, named "interface.glsl"). */
extern const ovc_shader_table ovc_library_shaders;
extern const ovc_shader_file ovc_interface_prelude;

/* The loader's state: where files come from and which GL dialect the prelude targets. */
typedef struct ovc_shader_env {
    const overcast_allocator *allocator;
    const char *override_dir;   /* searched first; may be NULL */
    bool gles;                  /* prelude "#version 310 es" instead of "#version 430 core" */
    overcast_log_fn log;
    void *log_user;
    overcast_message *msg;      /* receives the reason of a failure; may be NULL */
    const ovc_shader_table *extra; /* searched after override_dir, then its `next` tables,
                                      then the library's; may be NULL */
    ovc_gl_policy policy;       /* how GL work done with this env treats the host's state */
    const char *defines;        /* lines added to the prelude (a variant's "#define X 1\n");
                                   may be NULL */
} ovc_shader_env;

/* The stage an entry file is for, from its name ("x.comp.glsl", "x.vert.glsl",
 * "x.frag.glsl"); false for include files ("x.glsl"). */
bool ovc_shader_entry_stage(const char *name, ovc_stage *out_stage);

/* Builds the full source of `entry`: prelude (#version, dialect defines, interface.glsl),
 * then the file with every `#include "f.glsl"` spliced in once (later includes of the same
 * file are dropped). The caller frees the result with ovc_free. Returns
 * OVERCAST_SHADER_ERROR for a missing file, a cycle or a malformed include, naming the
 * including file and line. */
overcast_status ovc_shader_assemble(const ovc_shader_env *env, const char *entry,
                                    char **out_source);

/* Longest shader file name, NUL included. */
#define OVC_SHADER_NAME_MAX 64

/* Where a line of an assembled source came from: names[piece] line `line` (1-based), or the
 * prelude when piece is OVC_PRELUDE_PIECE. */
typedef struct ovc_line_origin {
    uint16_t piece;
    uint32_t line;
} ovc_line_origin;
#define OVC_PRELUDE_PIECE UINT16_MAX

/* Rewrites a driver's compile log so that locations of the single source string, "0:L" (Mesa,
 * AMD) or "0(L)" (NVIDIA), read "file.glsl:L" of the file the line came from: lines[L - 1].
 * The caller frees the result with ovc_free; NULL when out of memory. */
char *ovc_shader_log_remap(const overcast_allocator *a, const char *log,
                           const char (*names)[OVC_SHADER_NAME_MAX], size_t name_count,
                           const ovc_line_origin *lines, size_t line_count);

/* Compiles and links a program from one entry (compute) or two entries (vertex, fragment;
 * pass NULL as `second` for compute). Logs warnings, reports errors with file:line through
 * env->log and env->msg. Leaves the current program binding untouched. */
overcast_status ovc_program_build(const ovc_shader_env *env, const char *first,
                                  const char *second, GLuint *out_program);

#endif
