/*
 * test_interface.c - the C/GLSL interface as the driver sees it, on OpenGL 4.3 core and
 * OpenGL ES 3.1, in every program the library, the tracer and the tests build:
 *  - every std140 block (OvcFrame, OvcLayers, OvcRender, OvcTemporal) has, member for member,
 *    the offsets of its C mirror, and the C mirror's size; a member GL reports that the table
 *    below does not name fails (std140 blocks keep every member active, so GL lists them all);
 *  - every uniform block sits at the binding gl/interface.h gives it;
 *  - every sampler uses the unit interface.h gives its kind, and no two programs put samplers
 *    of different types on one unit.
 */
#include "check.h"
#include "composite/composite.h"
#include "frame/frame.h"
#include "model/model.h"
#include "render/render.h"
#include "temporal/temporal.h"
#include "test_env.h"
#include "test_gl.h"

#include <stdio.h>

typedef struct member {
    const char *name;   /* as GL names it: "OvcFrame.viewport", "ovc_layer[2].dome" */
    size_t offset;
} member;

#define M(block, c_type, field) {block "." #field, offsetof(c_type, field)}
#define L(i, field) {"ovc_layer[" #i "]." #field, \
                     (i) * sizeof(ovc_layer_block) + offsetof(ovc_layer_block, field)}
#define LAYER(i) L(i, base_m), L(i, top_m), L(i, inv_thickness), L(i, coverage), L(i, row_lo), \
    L(i, row_hi), L(i, extinction), L(i, threshold), L(i, wind_offset_m), L(i, edge),        \
    L(i, wind_dir), L(i, skew_m), L(i, map_drift_m), L(i, map_texel_m), L(i, map_half_m),    \
    L(i, map_layer), L(i, dome), L(i, albedo), L(i, uniform_slab)
#define T(j, field) {"OvcTemporal.frames[" #j "]." #field, \
                     (j) * sizeof(ovc_taa_frame_block) + offsetof(ovc_taa_frame_block, field)}
#define FRAME(j) T(j, projection), T(j, to_eye_row0), T(j, seconds_ago), T(j, to_eye_row1), \
    T(j, in_window), T(j, to_eye_row2), T(j, same_view), T(j, camera_delta_m), T(j, pad0), \
    T(j, block_offset), T(j, pad1), T(j, pad2)

static const member frame_members[] = {
    M("OvcFrame", ovc_frame_block, inv_projection), M("OvcFrame", ovc_frame_block, camera_to_anchor),
    M("OvcFrame", ovc_frame_block, anchor_to_ecef), M("OvcFrame", ovc_frame_block, viewport),
    M("OvcFrame", ovc_frame_block, planet_up), M("OvcFrame", ovc_frame_block, camera_height_m),
    M("OvcFrame", ovc_frame_block, noise_origin_m), M("OvcFrame", ovc_frame_block, planet_radius_m),
    M("OvcFrame", ovc_frame_block, map_origin_m), M("OvcFrame", ovc_frame_block, pad0),
    M("OvcFrame", ovc_frame_block, camera_anchor_m), M("OvcFrame", ovc_frame_block, pad1),
};

#define WG(g, field) {"ovc_wgen[" #g "]." #field, offsetof(ovc_layers_block, wgen) + \
                     (g) * sizeof(ovc_wmap_gen_block) + offsetof(ovc_wmap_gen_block, field)}
#define WGEN(g) WG(g, to_map), WG(g, anchor_in_map_m), WG(g, radius_m), WG(g, window_min_m), \
    WG(g, inv_extent), WG(g, weight), WG(g, layer0)
#define LB(name, field) {name, offsetof(ovc_layers_block, field)}
static const member layers_members[] = {
    LAYER(0), LAYER(1), LAYER(2), LAYER(3), {"ovc_layer_count", offsetof(ovc_layers_block, count)},
    LB("ovc_weather_mapped", weather_mapped), LB("ovc_wmap_texel_m", wmap_texel_m),
    WGEN(0), WGEN(1), LB("ovc_calibration", calibration),
    LB("ovc_row_extinction", row_extinction), LB("ovc_row_dome", row_dome),
};

#define R(field) M("OvcRender", ovc_render_block, field)
static const member render_members[] = {
    R(sun_dir), R(sun_visible), R(sun_irradiance), R(ground_albedo), R(ambient_sky), R(phase_g),
    R(phase_params), R(octave_a), R(octave_b), R(octave_c), R(octave_count), R(max_distance_m),
    R(steps), R(light_steps), R(light_step_m), R(target_size), R(light_step_growth),
    R(step_growth_m), R(depth_kind), R(log_depth_c), R(log_depth_far_m), R(phase_kind),
    R(taa_rooks), R(taa_segment), R(taa_window), R(taa_noise_phase), R(ms_model), R(interleave),
    R(block_offset), R(lod_distance_m), R(pad1),
};

#define TB(field) M("OvcTemporal", ovc_temporal_block, field)
static const member temporal_members[] = {
    FRAME(0), FRAME(1), FRAME(2), FRAME(3), FRAME(4), FRAME(5), FRAME(6), FRAME(7),
    FRAME(8), FRAME(9), FRAME(10), FRAME(11), FRAME(12), FRAME(13), FRAME(14), FRAME(15),
    FRAME(16), FRAME(17), FRAME(18), FRAME(19), FRAME(20), FRAME(21), FRAME(22), FRAME(23),
    FRAME(24), FRAME(25), FRAME(26), FRAME(27), FRAME(28), FRAME(29), FRAME(30), FRAME(31),
    TB(size_px), TB(clip_gamma), TB(window), TB(current_layer), TB(mode), TB(interleave),
    TB(all_same_view),
    TB(wind_speed_mps), TB(visits), TB(pad0), TB(pad1), TB(pad2),
};
_Static_assert(OVC_TAA_MAX_FRAMES == 32, "temporal_members lists 32 frames");
_Static_assert(OVC_MAX_LAYERS == 4, "layers_members lists 4 layers");

typedef struct block_spec {
    const char *name;
    int binding;
    size_t size;
    const member *members;
    size_t count;
} block_spec;

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))
static const block_spec blocks[] = {
    {"OvcFrame", OVC_UBO_FRAME, sizeof(ovc_frame_block), frame_members, COUNT(frame_members)},
    {"OvcLayers", OVC_UBO_LAYERS, sizeof(ovc_layers_block), layers_members,
     COUNT(layers_members)},
    {"OvcRender", OVC_UBO_RENDER, sizeof(ovc_render_block), render_members,
     COUNT(render_members)},
    {"OvcTemporal", OVC_UBO_TEMPORAL, sizeof(ovc_temporal_block), temporal_members,
     COUNT(temporal_members)},
};

/* GL reports array members by their first element ("x[0]") and arrays of structs member by
 * member; the table names arrays without the index. */
static const member *find_member(const block_spec *b, const char *gl_name)
{
    char name[128];
    snprintf(name, sizeof name, "%s", gl_name);
    size_t n = strlen(name);
    if (n > 3 && strcmp(name + n - 3, "[0]") == 0)
        name[n - 3] = '\0';
    for (size_t i = 0; i < b->count; i++)
        if (strcmp(b->members[i].name, name) == 0)
            return &b->members[i];
    return NULL;
}

typedef struct totals {
    int blocks, members, samplers;
    GLenum unit_type[OVC_UNIT_COUNT];   /* the sampler type seen on each unit, 0 none yet */
    char unit_user[OVC_UNIT_COUNT][80];
} totals;

static void check_blocks(GLuint program, const char *entry, totals *t)
{
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &count);
    for (GLint k = 0; k < count; k++) {
        char name[64];
        glGetActiveUniformBlockName(program, (GLuint)k, sizeof name, NULL, name);
        const block_spec *b = NULL;
        for (size_t i = 0; i < COUNT(blocks); i++)
            if (strcmp(blocks[i].name, name) == 0)
                b = &blocks[i];
        if (!b) {
            printf("FAIL %s: block %s has no C mirror in this test\n", entry, name);
            CHECK(b != NULL);
            continue;
        }
        GLint size = 0, binding = -1, active = 0;
        glGetActiveUniformBlockiv(program, (GLuint)k, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        glGetActiveUniformBlockiv(program, (GLuint)k, GL_UNIFORM_BLOCK_BINDING, &binding);
        glGetActiveUniformBlockiv(program, (GLuint)k, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
        CHECK_EQ_INT(size, b->size);
        CHECK_EQ_INT(binding, b->binding);
        GLint indices[1024];
        CHECK(active <= 1024);
        glGetActiveUniformBlockiv(program, (GLuint)k, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES,
                                  indices);
        int matched = 0;
        for (GLint m = 0; m < active && m < 1024; m++) {
            GLuint index = (GLuint)indices[m];
            char member_name[128];
            GLint array_size = 0;
            GLenum type = 0;
            glGetActiveUniform(program, index, sizeof member_name, NULL, &array_size, &type,
                               member_name);
            GLint offset = -1;
            glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
            const member *c = find_member(b, member_name);
            if (!c || (size_t)offset != c->offset)
                printf("FAIL %s: %s at GL offset %d, C offset %ld\n", entry, member_name, offset,
                       c ? (long)c->offset : -1L);
            CHECK(c != NULL);
            if (c) {
                CHECK_EQ_INT(offset, c->offset);
                matched++;
            }
        }
        /* Every member of the C table is one GL lists. */
        CHECK_EQ_INT(matched, b->count);
        t->blocks++;
        t->members += matched;
    }
}

static GLenum target_of_sampler(GLenum type)
{
    switch (type) {
    case GL_SAMPLER_3D: return GL_TEXTURE_3D;
    case GL_SAMPLER_2D_ARRAY: return GL_TEXTURE_2D_ARRAY;
    case GL_SAMPLER_2D: return GL_TEXTURE_2D;
    default: return 0;
    }
}

static void check_samplers(GLuint program, const char *entry, totals *t)
{
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    for (GLint k = 0; k < count; k++) {
        GLuint index = (GLuint)k;
        GLint type = 0, block = -1;
        glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_TYPE, &type);
        glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
        GLenum target = target_of_sampler((GLenum)type);
        if (block != -1 || !target)
            continue;
        char name[64];
        GLint array_size = 0;
        GLenum gl_type = 0;
        glGetActiveUniform(program, index, sizeof name, NULL, &array_size, &gl_type, name);
        GLint unit = -1;
        glGetUniformiv(program, glGetUniformLocation(program, name), &unit);
        CHECK(unit >= 0 && unit < OVC_UNIT_COUNT);
        if (unit < 0 || unit >= OVC_UNIT_COUNT)
            continue;
        if (target != ovc_gl_unit_target(unit))
            printf("FAIL %s: %s on unit %d is a 0x%x, interface.h gives the unit 0x%x\n", entry,
                   name, unit, target, ovc_gl_unit_target(unit));
        CHECK_EQ_INT(target, ovc_gl_unit_target(unit));
        if (t->unit_type[unit] && t->unit_type[unit] != (GLenum)type)
            printf("FAIL %s: %s puts another sampler type on unit %d than %s\n", entry, name,
                   unit, t->unit_user[unit]);
        CHECK(!t->unit_type[unit] || t->unit_type[unit] == (GLenum)type);
        t->unit_type[unit] = (GLenum)type;
        snprintf(t->unit_user[unit], sizeof t->unit_user[unit], "%s %s", entry, name);
        t->samplers++;
    }
}

static void run_on(hgl_api api, int major, int minor)
{
    hgl_context *ctx = test_gl_context(api, major, minor);
    if (!ctx)
        return;
    overcast_allocator a = ovc_allocator_resolve(NULL);
    overcast_message msg = {{0}};
    ovc_shader_env env = test_shader_env(&a, api == HGL_GLES, &msg);
    totals t;
    memset(&t, 0, sizeof t);
    int programs = 0;
    const ovc_shader_table *tables[4] = {&ovc_library_shaders, &ovc_truth_shaders,
                                         &ovc_test_shaders, NULL};
    for (int k = 0; tables[k]; k++)
        for (size_t i = 0; i < tables[k]->count; i++) {
            const char *entry = tables[k]->files[i].name;
            ovc_stage stage;
            if (!ovc_shader_entry_stage(entry, &stage) || stage == OVC_STAGE_FRAGMENT)
                continue;
            char second[OVC_SHADER_NAME_MAX] = "";
            if (stage == OVC_STAGE_VERTEX) /* x.vert.glsl pairs with x.frag.glsl */
                snprintf(second, sizeof second, "%.*s.frag.glsl", (int)(strlen(entry) - 10),
                         entry);
            /* Both variants of a program that reads the density (render.h). */
            for (int v = 0; v < 2; v++) {
                ovc_shader_env variant = env;
                variant.defines = v ? OVC_WEATHER_MAPPED_DEFINE : NULL;
                GLuint program = 0;
                overcast_status s = ovc_program_build(&variant, entry,
                                                       second[0] ? second : NULL, &program);
                CHECK_EQ_INT(s, OVERCAST_OK);
                if (s != OVERCAST_OK) {
                    printf("%s%s: %s\n", entry, v ? " (mapped weather)" : "", msg.text);
                    continue;
                }
                check_blocks(program, entry, &t);
                check_samplers(program, entry, &t);
                glDeleteProgram(program);
                programs++;
            }
        }
    printf("%s: %d programs, %d uniform blocks (%d members) at their C offsets and bindings, "
           "%d samplers on their units\n", api == HGL_GLES ? "GLES 3.1" : "GL 4.3", programs,
           t.blocks, t.members, t.samplers);
    CHECK(programs >= 30); /* the 16 entry programs, each in both variants */
    CHECK(t.blocks >= 30); /* nearly all with frame and layers blocks */
    CHECK_EQ_INT(glGetError(), GL_NO_ERROR);
    hgl_destroy(ctx);
}

int main(void)
{
    run_on(HGL_GL_CORE, 4, 3);
    run_on(HGL_GLES, 3, 1);
    return check_summary("test_interface");
}
