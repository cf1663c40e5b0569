/*
 * shader.c - loading, assembling and compiling Overcast's GLSL; see shader.h.
 *
 * Shader files come from a development override directory first (desc.shader_dir, laid out
 * like shaders/), then from the tables embedded at build time (cmake/embed_shaders.cmake). An
 * entry file is assembled into one source: a prelude (#version and dialect defines, so one
 * file serves GL 4.3 core and GLES 3.1, then interface.glsl, the constants C shares), then the
 * file with each `#include "dir/x.glsl"` spliced in once.
 *
 * Error locations: the assembly records, for every line of the assembled string, the file and
 * line it came from, and the driver's log ("0:L(c): error" on Mesa, "0(L) : error" on NVIDIA)
 * is rewritten to "file.glsl:L(c)". `#line N K` directives would be the textbook way, but
 * Mesa 22 ignores the source-string number K in its logs, so only the physical line of the
 * one assembled string is trusted.
 */
#include "gl/shader.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

enum {
    OVC_MAX_PIECES = 64,       /* distinct files in one assembled program */
    OVC_MAX_NAME = OVC_SHADER_NAME_MAX,
    OVC_MAX_DEPTH = 16,        /* include nesting */
    OVC_MAX_FILE = 1 << 20     /* bytes of one override file: a guard against reading a device */
};

/* ---- a growable text buffer over the host allocator (it has no realloc) ------------------ */

typedef struct ovc_text {
    const overcast_allocator *allocator;
    char *data;
    size_t size;
    size_t capacity;
    bool failed;
} ovc_text;

static void text_append(ovc_text *t, const char *s, size_t n)
{
    if (t->failed)
        return;
    if (t->size + n + 1 > t->capacity) {
        size_t cap = t->capacity ? t->capacity : 4096;
        while (t->size + n + 1 > cap)
            cap *= 2;
        char *grown = ovc_alloc(t->allocator, cap);
        if (!grown) {
            t->failed = true;
            return;
        }
        if (t->data)
            memcpy(grown, t->data, t->size);
        ovc_free(t->allocator, t->data);
        t->data = grown;
        t->capacity = cap;
    }
    memcpy(t->data + t->size, s, n);
    t->size += n;
    t->data[t->size] = '\0';
}

static void text_printf(ovc_text *t, const char *fmt, ...) OVC_PRINTF(2, 3);
static void text_printf(ovc_text *t, const char *fmt, ...)
{
    char line[256];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (n > 0)
        text_append(t, line, (size_t)n < sizeof line ? (size_t)n : sizeof line - 1);
}

/* ---- files -------------------------------------------------------------------------------- */

bool ovc_shader_entry_stage(const char *name, ovc_stage *out_stage)
{
    static const struct { const char *suffix; ovc_stage stage; } kinds[] = {
        {".comp.glsl", OVC_STAGE_COMPUTE},
        {".vert.glsl", OVC_STAGE_VERTEX},
        {".frag.glsl", OVC_STAGE_FRAGMENT},
    };
    size_t n = strlen(name);
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        size_t k = strlen(kinds[i].suffix);
        if (n > k && strcmp(name + n - k, kinds[i].suffix) == 0) {
            if (out_stage)
                *out_stage = kinds[i].stage;
            return true;
        }
    }
    return false;
}

/* A loaded file: embedded text is borrowed, override text is owned. */
typedef struct ovc_file {
    const char *text;
    char *owned;
    bool from_override;
} ovc_file;

/* Reads `name` from the override directory. Returns OK with file->text NULL when the file is not
 * there, so the embedded copy is used. */
static overcast_status read_override(const ovc_shader_env *env, const char *name, ovc_file *file)
{
    char path[1024];
    int n = snprintf(path, sizeof path, "%s/%s", env->override_dir, name);
    if (n < 0 || (size_t)n >= sizeof path)
        return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                               "shader_dir \"%s\": path of \"%s\" is too long",
                               env->override_dir, name);
    FILE *f = fopen(path, "rb");
    if (!f)
        return OVERCAST_OK;
    ovc_text t = {env->allocator, NULL, 0, 0, false};
    char chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof chunk, f)) > 0 && t.size <= OVC_MAX_FILE)
        text_append(&t, chunk, got);
    bool bad = ferror(f) != 0;
    fclose(f);
    if (t.failed) {
        ovc_free(env->allocator, t.data);
        return ovc_message_set(env->msg, OVERCAST_OUT_OF_MEMORY, "reading %s: out of memory",
                               path);
    }
    if (bad || t.size > OVC_MAX_FILE) {
        ovc_free(env->allocator, t.data);
        return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                               "reading %s: %s", path,
                               bad ? "read error" : "larger than 1 MiB");
    }
    if (!t.data)
        text_append(&t, "", 0);
    if (t.failed)
        return ovc_message_set(env->msg, OVERCAST_OUT_OF_MEMORY, "reading %s: out of memory",
                               path);
    file->text = t.data;
    file->owned = t.data;
    file->from_override = true;
    return OVERCAST_OK;
}

static overcast_status load_file(const ovc_shader_env *env, const char *name, ovc_file *file)
{
    memset(file, 0, sizeof *file);
    if (env->override_dir) {
        overcast_status s = read_override(env, name, file);
        if (s != OVERCAST_OK || file->text)
            return s;
    }
    /* The tools' tables first, then the library's (a chain is short: a cycle-free list). */
    for (const ovc_shader_table *t = env->extra; t; t = t->next)
        for (size_t i = 0; i < t->count; i++)
            if (strcmp(t->files[i].name, name) == 0) {
                file->text = t->files[i].source;
                return OVERCAST_OK;
            }
    for (size_t i = 0; i < ovc_library_shaders.count; i++)
        if (strcmp(ovc_library_shaders.files[i].name, name) == 0) {
            file->text = ovc_library_shaders.files[i].source;
            return OVERCAST_OK;
        }
    return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                           "shader file \"%s\" not found (embedded%s%s)", name,
                           env->override_dir ? " or in shader_dir " : "",
                           env->override_dir ? env->override_dir : "");
}

/* ---- assembly ------------------------------------------------------------------------------ */

typedef struct ovc_assembly {
    const ovc_shader_env *env;
    ovc_text out;
    ovc_text lines;            /* ovc_line_origin per line of `out` */
    char names[OVC_MAX_PIECES][OVC_MAX_NAME];
    size_t count;
    const char *stack[OVC_MAX_DEPTH];
    size_t depth;
} ovc_assembly;

/* Parses an include directive. Returns 1 with the name when `line` is one, 0 when it is no
 * include at all, -1 when it starts like an include but is malformed. */
static int parse_include(const char *line, size_t len, char *name, size_t name_size)
{
    const char *p = line, *end = line + len;
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    if (p == end || *p != '#')
        return 0;
    p++;
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    if ((size_t)(end - p) < 7 || strncmp(p, "include", 7) != 0)
        return 0;
    p += 7;
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    if (p == end || *p != '"')
        return -1;
    const char *q = ++p;
    while (q < end && *q != '"')
        q++;
    if (q == end || q == p || (size_t)(q - p) >= name_size)
        return -1;
    /* A path below the shader root: no absolute paths, no "..", no empty components. */
    if (*p == '/' || q[-1] == '/')
        return -1;
    for (const char *c = p; c < q; c++) {
        if (!(isalnum((unsigned char)*c) || *c == '_' || *c == '-' || *c == '.' || *c == '/'))
            return -1;
        if (*c == '/' && c[1] == '/')
            return -1;
        if (*c == '.' && c + 1 < q && c[1] == '.')
            return -1;
    }
    memcpy(name, p, (size_t)(q - p));
    name[q - p] = '\0';
    for (const char *c = q + 1; c < end; c++) {
        if (c + 1 < end && c[0] == '/' && c[1] == '/')
            break;
        if (*c != ' ' && *c != '\t' && *c != '\r')
            return -1;
    }
    return 1;
}

static size_t piece_index(const ovc_assembly *a, const char *name)
{
    for (size_t i = 0; i < a->count; i++)
        if (strcmp(a->names[i], name) == 0)
            return i;
    return SIZE_MAX;
}

static overcast_status splice(ovc_assembly *a, const char *name)
{
    const ovc_shader_env *env = a->env;
    if (a->depth == OVC_MAX_DEPTH || a->count == OVC_MAX_PIECES)
        return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                               "%s: includes nest deeper than %d or name more than %d files",
                               name, OVC_MAX_DEPTH, OVC_MAX_PIECES);
    ovc_file file;
    overcast_status s = load_file(env, name, &file);
    if (s != OVERCAST_OK)
        return s;
    size_t index = a->count++;
    snprintf(a->names[index], OVC_MAX_NAME, "%s", name);
    a->stack[a->depth++] = a->names[index];

    const char *p = file.text;
    int line_no = 1;
    while (*p && s == OVERCAST_OK) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        char child[OVC_MAX_NAME];
        int inc = parse_include(p, len, child, sizeof child);
        if (inc < 0) {
            s = ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                                "%s:%d: malformed #include (expected #include \"file.glsl\")",
                                name, line_no);
        } else if (inc > 0) {
            bool on_stack = false;
            for (size_t i = 0; i < a->depth; i++)
                on_stack = on_stack || strcmp(a->stack[i], child) == 0;
            if (on_stack) {
                s = ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                                    "%s:%d: #include \"%s\" is a cycle", name, line_no, child);
            } else if (piece_index(a, child) == SIZE_MAX) {
                s = splice(a, child);
                if (s != OVERCAST_OK && env->msg && !strstr(env->msg->text, name)) {
                    char inner[sizeof env->msg->text];
                    snprintf(inner, sizeof inner, "%s", env->msg->text);
                    ovc_message_set(env->msg, s, "%s:%d: %s", name, line_no, inner);
                }
            }
        } else {
            text_append(&a->out, p, len);
            text_append(&a->out, "\n", 1);
            ovc_line_origin origin = {(uint16_t)index, (uint32_t)line_no};
            text_append(&a->lines, (const char *)&origin, sizeof origin);
        }
        p = eol ? eol + 1 : p + len;
        line_no++;
    }
    a->depth--;
    ovc_free(env->allocator, file.owned);
    return s;
}

static const char *prelude(bool gles)
{
    if (gles)
        return "#version 310 es\n"
               "#define OVC_GLES 1\n"
               "precision highp float;\n"
               "precision highp int;\n"
               "precision highp sampler2D;\n"
               "precision highp sampler3D;\n"
               "precision highp image2D;\n"
               "precision highp image3D;\n";
    return "#version 430 core\n"
           "#define OVC_GLES 0\n";
}

/* Assembles `entry`; on success the caller owns (*out)->out.data, (*out)->lines.data and *out. */
static overcast_status assemble(const ovc_shader_env *env, const char *entry, ovc_assembly **out)
{
    *out = NULL;
    ovc_stage stage;
    if (!ovc_shader_entry_stage(entry, &stage))
        return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                               "\"%s\" is not an entry shader (*.comp.glsl, *.vert.glsl, "
                               "*.frag.glsl)", entry);
    static const char *const stage_define[] = {
        "#define OVC_STAGE_COMPUTE 1\n", "#define OVC_STAGE_VERTEX 1\n",
        "#define OVC_STAGE_FRAGMENT 1\n"};
    ovc_assembly *a = ovc_calloc(env->allocator, 1, sizeof *a);
    if (!a)
        return ovc_message_set(env->msg, OVERCAST_OUT_OF_MEMORY, "assembling %s: out of memory",
                               entry);
    a->env = env;
    a->out.allocator = env->allocator;
    a->lines.allocator = env->allocator;
    const char *pre[3] = {prelude(env->gles), stage_define[stage],
                          env->defines ? env->defines : ""};
    for (int k = 0; k < 3; k++) {
        text_append(&a->out, pre[k], strlen(pre[k]));
        for (const char *c = pre[k]; *c; c++) {
            ovc_line_origin origin = {OVC_PRELUDE_PIECE, 0};
            if (*c == '\n')
                text_append(&a->lines, (const char *)&origin, sizeof origin);
        }
    }
    /* The constants C shares (gl/interface.h), a piece of its own so that a log names it. */
    size_t piece = a->count++;
    snprintf(a->names[piece], OVC_MAX_NAME, "%s", ovc_interface_prelude.name);
    uint32_t line_no = 1;
    for (const char *c = ovc_interface_prelude.source; *c; c++) {
        text_append(&a->out, c, 1);
        if (*c == '\n') {
            ovc_line_origin origin = {(uint16_t)piece, line_no++};
            text_append(&a->lines, (const char *)&origin, sizeof origin);
        }
    }
    overcast_status s = splice(a, entry);
    if (s == OVERCAST_OK && (a->out.failed || a->lines.failed))
        s = ovc_message_set(env->msg, OVERCAST_OUT_OF_MEMORY, "assembling %s: out of memory",
                            entry);
    if (s != OVERCAST_OK) {
        ovc_free(env->allocator, a->out.data);
        ovc_free(env->allocator, a->lines.data);
        ovc_free(env->allocator, a);
        return s;
    }
    *out = a;
    return OVERCAST_OK;
}

overcast_status ovc_shader_assemble(const ovc_shader_env *env, const char *entry,
                                    char **out_source)
{
    *out_source = NULL;
    ovc_assembly *a;
    overcast_status s = assemble(env, entry, &a);
    if (s == OVERCAST_OK) {
        *out_source = a->out.data;
        ovc_free(env->allocator, a->lines.data);
        ovc_free(env->allocator, a);
    }
    return s;
}

/* ---- logs ---------------------------------------------------------------------------------- */

char *ovc_shader_log_remap(const overcast_allocator *al, const char *log,
                           const char (*names)[OVC_SHADER_NAME_MAX], size_t name_count,
                           const ovc_line_origin *lines, size_t line_count)
{
    ovc_text t = {al, NULL, 0, 0, false};
    const char *p = log;
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) + 1 : strlen(p);
        /* The location is the first "0:L" or "0(L)" in the line's head (after an optional
         * "ERROR: " style tag): source string 0, as the program has one string. */
        bool done = false;
        size_t head = len < 48 ? len : 48;
        for (size_t i = 0; i + 2 < head && !done; i++) {
            if (p[i] != '0' || (i > 0 && isalnum((unsigned char)p[i - 1])))
                continue;
            char open = p[i + 1];
            if (open != ':' && open != '(')
                continue;
            size_t m = i + 2;
            unsigned long line = 0;
            size_t digits = 0;
            while (m < len && isdigit((unsigned char)p[m]) && line < 100000000) {
                line = line * 10 + (unsigned long)(p[m++] - '0');
                digits++;
            }
            if (!digits || line == 0 || line > line_count ||
                (open == '(' && (m >= len || p[m] != ')')))
                continue;
            if (open == '(')
                m++;
            ovc_line_origin o = lines[line - 1];
            text_append(&t, p, i);
            if (o.piece == OVC_PRELUDE_PIECE || o.piece >= name_count)
                text_printf(&t, "(prelude):%lu", line);
            else
                text_printf(&t, "%s:%lu", names[o.piece], (unsigned long)o.line);
            text_append(&t, p + m, len - m);
            done = true;
        }
        if (!done)
            text_append(&t, p, len);
        p += len;
    }
    if (!t.data && !t.failed)
        text_append(&t, "", 0);
    if (t.failed) {
        ovc_free(al, t.data);
        return NULL;
    }
    return t.data;
}

/* ---- compile and link ---------------------------------------------------------------------- */

static const GLenum gl_stage[] = {GL_COMPUTE_SHADER, GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};

static char *info_log(const ovc_shader_env *env, GLuint object, bool program)
{
    GLint len = 0;
    if (program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1)
        return NULL;
    char *log = ovc_alloc(env->allocator, (size_t)len + 1);
    if (!log)
        return NULL;
    GLsizei got = 0;
    if (program)
        glGetProgramInfoLog(object, len, &got, log);
    else
        glGetShaderInfoLog(object, len, &got, log);
    log[got > 0 ? got : 0] = '\0';
    return log;
}

static overcast_status compile_one(const ovc_shader_env *env, const char *entry, GLuint *out)
{
    ovc_stage stage = OVC_STAGE_COMPUTE;
    if (!ovc_shader_entry_stage(entry, &stage))
        return ovc_message_set(env->msg, OVERCAST_SHADER_ERROR,
                               "\"%s\" is not an entry shader", entry);
    ovc_assembly *a = NULL;
    overcast_status s = assemble(env, entry, &a);
    if (s != OVERCAST_OK) {
        ovc_log(env->log, env->log_user, OVERCAST_LOG_ERROR, "%s",
                env->msg ? env->msg->text : entry);
        return s;
    }
    GLuint shader = glCreateShader(gl_stage[stage]);
    const GLchar *src = a->out.data;
    glShaderSource(shader, 1, &src, NULL);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char *raw = info_log(env, shader, false);
    char *log = NULL;
    if (raw)
        log = ovc_shader_log_remap(env->allocator, raw, (const char (*)[OVC_MAX_NAME])a->names,
                                   a->count, (const ovc_line_origin *)a->lines.data,
                                   a->lines.size / sizeof(ovc_line_origin));
    const char *shown = log ? log : (raw ? raw : "");
    if (!ok) {
        ovc_log(env->log, env->log_user, OVERCAST_LOG_ERROR, "%s failed to compile:\n%s", entry,
                shown);
        /* The message keeps the first error line, which names file:line. */
        const char *first = shown;
        size_t n = strcspn(first, "\n");
        s = ovc_message_set(env->msg, OVERCAST_SHADER_ERROR, "%s failed to compile: %.*s",
                            entry, (int)(n < 400 ? n : 400), first);
        glDeleteShader(shader);
        shader = 0;
    } else if (*shown) {
        ovc_log(env->log, env->log_user, OVERCAST_LOG_WARNING, "%s compiled with warnings:\n%s",
                entry, shown);
    }
    ovc_free(env->allocator, log);
    ovc_free(env->allocator, raw);
    ovc_free(env->allocator, a->out.data);
    ovc_free(env->allocator, a->lines.data);
    ovc_free(env->allocator, a);
    *out = shader;
    return s;
}

overcast_status ovc_program_build(const ovc_shader_env *env, const char *first,
                                  const char *second, GLuint *out_program)
{
    *out_program = 0;
    GLuint shaders[2] = {0, 0};
    const char *entries[2] = {first, second};
    size_t count = second ? 2 : 1;
    overcast_status s = OVERCAST_OK;
    for (size_t i = 0; i < count && s == OVERCAST_OK; i++)
        s = compile_one(env, entries[i], &shaders[i]);
    if (s != OVERCAST_OK) {
        for (size_t i = 0; i < count; i++)
            if (shaders[i])
                glDeleteShader(shaders[i]);
        return s;
    }
    GLuint program = glCreateProgram();
    for (size_t i = 0; i < count; i++)
        glAttachShader(program, shaders[i]);
    glLinkProgram(program);
    for (size_t i = 0; i < count; i++) {
        glDetachShader(program, shaders[i]);
        glDeleteShader(shaders[i]);
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    char *raw = info_log(env, program, true);
    if (!ok) {
        ovc_log(env->log, env->log_user, OVERCAST_LOG_ERROR, "linking %s%s%s failed:\n%s", first,
                second ? " + " : "", second ? second : "", raw ? raw : "");
        s = ovc_message_set(env->msg, OVERCAST_SHADER_ERROR, "linking %s%s%s failed: %.300s",
                            first, second ? " + " : "", second ? second : "",
                            raw ? raw : "(no log)");
        glDeleteProgram(program);
        program = 0;
    } else if (raw && *raw) {
        ovc_log(env->log, env->log_user, OVERCAST_LOG_WARNING, "linking %s: %s", first, raw);
    }
    ovc_free(env->allocator, raw);
    *out_program = program;
    return s;
}
