/*
 * model.c - the GPU resources of the cloud model: the three noise textures (noise.c), the
 * height-gradient table (clouds.c) as a texture, the coverage/type maps around the anchor
 * (weather_map.comp.glsl) and the layers' uniform block (layers.glsl).
 *
 * Winds are defined in one East-North-Up frame, the anchor of the first frame the sky draws:
 * the cloud field then moves rigidly with time (the noise coordinate of a point at time t is
 * fold(x) - v t, the same in every channel and after any re-centre). Far from that frame the
 * wind's direction drifts from the local one by the angle between the two frames' axes
 * (0.9 deg per 100 km).
 */
#include "model/model.h"

#include "gl/glstate.h"
#include "model/clouds.h"
#include "model/noise.h"

#include <math.h>
#include <string.h>

const float ovc_row_extinction[OVC_PROFILE_ROWS] = {0.04f, 0.05f, 0.06f, 0.08f,
                                                     0.03f, 0.04f, 0.06f, 0.006f};
/* How strongly each profile row heaps into domes (density.glsl): cumuliform rows rise toward
 * their cores, sheets stay flat-topped. */
static const float row_dome[OVC_PROFILE_ROWS] = {0.1f, 0.5f, 1.0f, 0.8f, 0.0f, 0.5f, 0.0f, 0.3f};

/* The coverage maps are remade once the wind has carried them this far (m). */
#define OVC_MAP_DRIFT_M 32000.0

/* Tops lean downwind by this many metres per 10 m/s of wind. */
#define OVC_SKEW_M_PER_MPS 50.0

const ovc_calibration ovc_coverage_calibration = {
    /* Printed by build/tests/test_sky_fraction --calibrate. */
    {0.0000f, 0.1126f, 0.1717f, 0.2305f, 0.2888f, 0.3474f, 0.4060f, 0.4655f, 0.5249f, 0.5824f,
     0.6429f, 0.7042f, 0.7673f, 0.8297f, 0.8918f, 0.9587f, 1.0000f},
    {0.0000f, 0.1742f, 0.2324f, 0.2914f, 0.3498f, 0.4087f, 0.4678f, 0.5273f, 0.5860f, 0.6441f,
     0.7046f, 0.7658f, 0.8293f, 0.8915f, 0.9536f, 0.9851f, 1.0000f},
};

const ovc_calibration ovc_coverage_identity = {
    {0.0f, 0.0625f, 0.125f, 0.1875f, 0.25f, 0.3125f, 0.375f, 0.4375f, 0.5f, 0.5625f, 0.625f,
     0.6875f, 0.75f, 0.8125f, 0.875f, 0.9375f, 1.0f},
    {0.0f, 0.0625f, 0.125f, 0.1875f, 0.25f, 0.3125f, 0.375f, 0.4375f, 0.5f, 0.5625f, 0.625f,
     0.6875f, 0.75f, 0.8125f, 0.875f, 0.9375f, 1.0f},
};

float ovc_coverage_threshold(const ovc_calibration *table, double coverage, float row_hi)
{
    const float *g = (*table)[row_hi >= 6.5f ? 1 : 0];
    double x = fmin(fmax(coverage, 0.0), 1.0) * OVC_CALIBRATION_STEPS;
    int k = (int)floor(x);
    if (k >= OVC_CALIBRATION_STEPS)
        return 1.0f - g[OVC_CALIBRATION_STEPS];
    double t = x - k;
    return (float)(1.0 - (g[k] + t * (g[k + 1] - g[k])));
}

float ovc_coverage_kappa(float u, double coverage, float theta)
{
    if (coverage <= 0.0)
        return 0.0f;
    if (coverage >= 1.0)
        return 1.0f;
    float k = (u - theta) / OVC_COVERAGE_EDGE;
    return k < 0.0f ? 0.0f : (k > 1.0f ? 1.0f : k);
}

static overcast_status profile_texture(ovc_core *core, GLuint *out)
{
    float table[OVC_PROFILE_ROWS * OVC_PROFILE_SAMPLES];
    ovc_profile_table(table);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    GLuint t = 0;
    glGenTextures(1, &t);
    ovc_gl_bind_unit(OVC_UNIT_PROFILE, 0, t);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_R16F, OVC_PROFILE_SAMPLES, OVC_PROFILE_ROWS);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, OVC_PROFILE_SAMPLES, OVC_PROFILE_ROWS, GL_RED,
                    GL_FLOAT, table);
    /* Linear in both axes: heights interpolate, and so do rows (a continuous type map blends
     * neighbouring cloud types). */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    GLint immutable = GL_FALSE;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    if (!immutable) {
        glDeleteTextures(1, &t);
        return ovc_fail(core, OVERCAST_GL_ERROR,
                        "the height-profile texture (R16F %dx%d) could not be created",
                        OVC_PROFILE_SAMPLES, OVC_PROFILE_ROWS);
    }
    *out = t;
    return OVERCAST_OK;
}

/* A linear RGBA16F 2D-array texture of side x side x layers at `unit`, wrapping by `wrap`;
 * `what` names it in the failure. */
static overcast_status array_texture(ovc_core *core, int unit, int side, int layers, GLint wrap,
                                     const char *what, GLuint *out)
{
    GLuint t = 0;
    glGenTextures(1, &t);
    ovc_gl_bind_unit(unit, 0, t);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA16F, side, side, layers);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, wrap);
    GLint immutable = GL_FALSE;
    glGetTexParameteriv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    if (!immutable) {
        glDeleteTextures(1, &t);
        return ovc_fail(core, OVERCAST_GL_ERROR, "%s (RGBA16F %dx%dx%d) could not be created",
                        what, side, side, layers);
    }
    *out = t;
    return OVERCAST_OK;
}

/* The coverage/type maps: beyond the map's 256 km (seen from high up: the horizon from 10 km
 * is 360 km away) the field continues mirrored, without seams, instead of the edge texels
 * smearing into stripes. */
static overcast_status maps_texture(ovc_core *core, GLuint *out)
{
    return array_texture(core, OVC_UNIT_MAPS, OVC_MAP_SIZE, OVC_MAX_LAYERS, GL_MIRRORED_REPEAT,
                         "the coverage maps", out);
}

_Static_assert(OVC_MAPS_CELLS * OVC_MAPS_CELL == OVC_MAP_SIZE, "interface.h: map cells");

/* The maps' max-coverage cells (maps_max.comp.glsl), read with texelFetch. */
static overcast_status maps_max_texture(ovc_core *core, GLuint *out)
{
    return array_texture(core, OVC_UNIT_MAPS_MAX, OVC_MAPS_CELLS, OVC_MAX_LAYERS,
                         GL_MIRRORED_REPEAT, "the coverage cells", out);
}

/* The weather map: two generations of OVC_WMAP_LAYERS layers, repeating (the window is
 * toroidal). */
static overcast_status weather_map_texture(ovc_core *core, GLuint *out)
{
    return array_texture(core, OVC_UNIT_WEATHER_MAP, OVC_WMAP_SIZE, 2 * OVC_WMAP_LAYERS,
                         GL_REPEAT, "the weather map", out);
}

/* The maps program's uniforms, looked up once. */
enum {
    U_ANCHOR_MAP_ORIGIN, U_ANCHOR_TO_ECEF, U_RADIUS, U_TEXEL_M, U_SIZE, U_SEED, U_SIGMA,
    U_WIND_OFFSET, U_LAYER, U_COUNT
};
static const char *const weather_uniform_names[U_COUNT] = {
    "u_anchor_map_origin", "u_anchor_to_ecef", "u_radius", "u_texel_m", "u_size", "u_seed",
    "u_sigma", "u_wind_offset", "u_layer"};
_Static_assert(U_COUNT <= sizeof(((ovc_model *)0)->weather_uniforms) / sizeof(GLint),
               "weather_uniforms holds every uniform of the maps program");

overcast_status ovc_model_create(ovc_model *m, ovc_core *core, const ovc_shader_env *env,
                                 uint32_t seed)
{
    memset(m, 0, sizeof *m);
    m->seed = seed;
    m->calibration = &ovc_coverage_calibration;
    ovc_wmap_init(&m->wmap, &core->allocator);
    /* The cheap steps first, so a failure (a shader, memory) costs no noise generation. */
    overcast_status s =
        ovc_program_build(env, "model/weather_map.comp.glsl", NULL, &m->weather_program);
    for (int i = 0; s == OVERCAST_OK && i < U_COUNT; i++)
        m->weather_uniforms[i] = glGetUniformLocation(m->weather_program,
                                                      weather_uniform_names[i]);
    if (s == OVERCAST_OK)
        s = ovc_program_build(env, "model/maps_max.comp.glsl", NULL, &m->maps_max_program);
    if (s == OVERCAST_OK)
        m->maps_max_layer = glGetUniformLocation(m->maps_max_program, "u_layer");
    ovc_gl_scope scope = {0};
    scope.units = 1u << OVC_UNIT_PROFILE | 1u << OVC_UNIT_MAPS | 1u << OVC_UNIT_MAPS_MAX;
    scope.uniform_buffers = 1u << OVC_UBO_LAYERS;
    scope.groups = OVC_GL_PIXELS;
    ovc_gl_guard guard;
    ovc_gl_guard_begin(&guard, &scope, env->policy, env->gles);
    if (s == OVERCAST_OK)
        s = profile_texture(core, &m->profile);
    if (s == OVERCAST_OK)
        s = maps_texture(core, &m->maps);
    if (s == OVERCAST_OK)
        s = maps_max_texture(core, &m->maps_max);
    ovc_gl_guard_end(&guard);
    ovc_noise noise;
    if (s == OVERCAST_OK)
        s = ovc_noise_create(env, seed, &noise);
    if (s != OVERCAST_OK) {
        ovc_model_destroy(m);
        return s;
    }
    m->noise_base = noise.base;
    m->noise_detail = noise.detail;
    m->noise_curl = noise.curl;
    return OVERCAST_OK;
}

void ovc_model_destroy(ovc_model *m)
{
    GLuint textures[7] = {m->noise_base, m->noise_detail, m->noise_curl, m->profile, m->maps,
                          m->weather_map, m->maps_max};
    ovc_wmap_destroy(&m->wmap);
    if (m->maps_max_program)
        glDeleteProgram(m->maps_max_program);
    for (int i = 0; i < 7; i++)
        if (textures[i])
            glDeleteTextures(1, &textures[i]);
    if (m->weather_program)
        glDeleteProgram(m->weather_program);
    memset(m, 0, sizeof *m);
}

/* The unit vector the layer's wind blows toward, in ECEF (the wind is defined in the ENU frame
 * of the first anchor, so it stays one straight drift as the anchor moves). */
static void layer_wind_dir(const ovc_model *m, const overcast_layer *l, double dir[3])
{
    /* Downwind: the wind blows from wind_from_deg, toward the opposite azimuth. */
    double to = (l->wind_from_deg + 180.0) * OVC_PI / 180.0;
    double enu[3] = {sin(to), cos(to), 0.0};
    dir[0] = dir[1] = dir[2] = 0.0;
    if (m->wind_frame_set)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                dir[r] += m->wind_to_ecef[3 * r + c] * enu[c];
}

/* The layer's albedo: as given, or water droplets' 0.999 (they absorb almost nothing). */
static double layer_albedo(const overcast_layer *l)
{
    return (l->given & OVERCAST_LAYER_GIVEN_ALBEDO) || l->albedo > 0.0 ? l->albedo : 0.999;
}

/* The parts of the block every path shares: the calibration and the rows' tables. */
static void block_tables(const ovc_model *m, ovc_layers_block *out)
{
    for (int t = 0; t < 2; t++)
        for (int k = 0; k <= OVC_CALIBRATION_STEPS; k++)
            out->calibration[20 * t + k] = (*m->calibration)[t][k];
    for (int r = 0; r < OVC_PROFILE_ROWS; r++) {
        out->row_extinction[r] = ovc_row_extinction[r];
        out->row_dome[r] = row_dome[r];
    }
    out->wmap_texel_m = (float)OVC_WMAP_TEXEL_M;
}

/* Winds and the procedural maps' drift of block layer b from layer l (NULL: still air). */
static void block_wind(const ovc_model *m, const overcast_layer *l, const ovc_anchor *anchor,
                       const ovc_frame *f, ovc_layer_block *b)
{
    double dir[3] = {0.0, 0.0, 0.0}, speed = l ? l->wind_speed_mps : 0.0;
    if (l)
        layer_wind_dir(m, l, dir);
    /* The maps' drift since they were made, in the anchor's tangent plane (east, north):
     * the coverage moves with the wind like the noise does. */
    const double *a = anchor->enu.enu_to_ecef;
    double drift = speed * (f->time_s - m->maps_time_s);
    for (int c = 0; c < 2; c++)
        b->map_drift_m[c] = (float)(drift * (a[c] * dir[0] + a[3 + c] * dir[1] +
                                             a[6 + c] * dir[2]));
    for (int k = 0; k < 3; k++) {
        b->wind_offset_m[k] = (float)ovc_fold(speed * f->time_s * dir[k], OVC_NOISE_PERIOD_M);
        b->wind_dir[k] = (float)dir[k];
    }
    b->skew_m = (float)(OVC_SKEW_M_PER_MPS * speed / 10.0);
    b->map_texel_m = (float)OVC_MAP_TEXEL_M;
    b->map_half_m = (float)(0.5 * OVC_MAP_SIZE * OVC_MAP_TEXEL_M);
    b->edge = OVC_COVERAGE_EDGE;
}

/* The weather map's generations as the block carries them. */
static void block_generations(const ovc_model *m, const ovc_anchor *anchor,
                              ovc_layers_block *out)
{
    double weight[2];
    ovc_wmap_weights(&m->wmap, weight);
    for (int g = 0; g < 2; g++) {
        const ovc_wmap_gen *gen = &m->wmap.gen[g];
        ovc_wmap_gen_block *b = &out->wgen[g];
        b->weight = (float)weight[g];
        b->layer0 = g * OVC_WMAP_LAYERS;
        if (!(weight[g] > 0.0))
            continue;
        /* to_map = M^T A (A: anchor ENU -> ECEF, M: map ENU -> ECEF); the anchor origin in
         * the map frame M^T (o_a - o_m); std140 columns. */
        const double *A = anchor->enu.enu_to_ecef, *M = gen->frame.enu_to_ecef;
        for (int c = 0; c < 3; c++)
            for (int r = 0; r < 3; r++) {
                double v = 0.0;
                for (int k = 0; k < 3; k++)
                    v += M[3 * k + r] * A[3 * k + c];
                b->to_map[c][r] = (float)v;
            }
        for (int r = 0; r < 3; r++) {
            double v = 0.0;
            for (int k = 0; k < 3; k++)
                v += M[3 * k + r] * (anchor->enu.origin_ecef_m[k] - gen->frame.origin_ecef_m[k]);
            b->anchor_in_map_m[r] = (float)v;
        }
        b->radius_m = (float)gen->radius_m;
        b->window_min_m[0] = (float)((double)gen->i0 * OVC_WMAP_TEXEL_M);
        b->window_min_m[1] = (float)((double)gen->j0 * OVC_WMAP_TEXEL_M);
        b->inv_extent = (float)(1.0 / (OVC_WMAP_SIZE * OVC_WMAP_TEXEL_M));
    }
}

void ovc_layers_block_fill(const ovc_model *m, const ovc_weather *weather,
                           const ovc_anchor *anchor, const ovc_frame *f, ovc_layers_block *out)
{
    memset(out, 0, sizeof *out);
    block_tables(m, out);
    const ovc_weather_state *st = weather->state;
    if (m->mapped) {
        /* Every slot with cloud in the map, its envelope as its shell. */
        out->weather_mapped = 1;
        block_generations(m, anchor, out);
        int n = 0;
        for (int k = 0; k < OVC_WEATHER_SLOTS; k++) {
            double base, top;
            if (!ovc_wmap_envelope(&m->wmap, k, &base, &top))
                continue;
            const overcast_layer *l = k < st->layer_count ? &st->layers[k] : NULL;
            ovc_layer_block *b = &out->layer[n++];
            b->base_m = (float)base;
            b->top_m = (float)top;
            b->inv_thickness = (float)(1.0 / (top - base));
            block_wind(m, l, anchor, f, b);
            b->map_layer = k;
            b->albedo = (float)(l ? layer_albedo(l) : 0.999);
        }
        out->count = n;
        return;
    }
    int n = 0;
    for (int i = 0; i < st->layer_count; i++) {
        const overcast_layer *l = &st->layers[i];
        float lo, hi;
        if (!ovc_cloud_type_rows(l->type, &lo, &hi))
            continue;
        ovc_layer_block *b = &out->layer[n];
        b->base_m = (float)l->base_m;
        b->top_m = (float)(l->base_m + l->thickness_m);
        b->inv_thickness = (float)(1.0 / l->thickness_m);
        b->coverage = (float)l->coverage;
        b->row_lo = lo;
        b->row_hi = hi;
        b->extinction = l->extinction_per_m > 0.0 ? (float)l->extinction_per_m
                                                  : ovc_row_extinction[(int)lrintf(hi)];
        b->threshold = ovc_coverage_threshold(m->calibration, l->coverage, hi);
        block_wind(m, l, anchor, f, b);
        b->map_layer = n;
        b->dome = row_dome[(int)lrintf(hi)];
        b->albedo = (float)layer_albedo(l);
        b->uniform_slab = l->extinction_per_m > 0.0 ? 1 : 0;
        n++;
    }
    out->count = n;
}

static void make_maps(ovc_model *m, const ovc_weather *weather, const ovc_anchor *a,
                      const ovc_layers_block *block)
{
    const GLint *u = m->weather_uniforms;
    float origin[3], rot[9];
    for (int i = 0; i < 3; i++)
        origin[i] = (float)ovc_fold(a->enu.origin_ecef_m[i], OVC_MAP_PERIOD_M);
    for (int r = 0; r < 3; r++) /* column-major for glUniformMatrix3fv */
        for (int c = 0; c < 3; c++)
            rot[3 * c + r] = (float)a->enu.enu_to_ecef[3 * r + c];
    glUseProgram(m->weather_program);
    glUniform3fv(u[U_ANCHOR_MAP_ORIGIN], 1, origin);
    glUniformMatrix3fv(u[U_ANCHOR_TO_ECEF], 1, GL_FALSE, rot);
    glUniform1f(u[U_RADIUS], (float)a->sphere_radius_m);
    glUniform1f(u[U_TEXEL_M], (float)OVC_MAP_TEXEL_M);
    glUniform1i(u[U_SIZE], OVC_MAP_SIZE);
    glUniform1ui(u[U_SEED], m->seed);
    glUniform1f(u[U_SIGMA], (float)OVC_COVERAGE_FIELD_SIGMA);
    glBindImageTexture(OVC_IMAGE_MAPS, m->maps, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    /* One map per block layer, in its map_layer: the layers as set, or with mapped weather
     * every slot (slot k's clouds drift with layer k's wind). */
    const ovc_weather_state *st = weather->state;
    int n = 0;
    for (int i = 0; i < (m->mapped ? OVC_WEATHER_SLOTS : st->layer_count); i++) {
        const overcast_layer *l = i < st->layer_count ? &st->layers[i] : NULL;
        float lo, hi;
        if (!m->mapped && (n >= block->count || !ovc_cloud_type_rows(l->type, &lo, &hi)))
            continue; /* the block skips layers without a type, and so do the maps */
        /* The field advected by the wind until now: F(m - v t), folded like m. */
        double dir[3] = {0.0, 0.0, 0.0}, speed = l ? l->wind_speed_mps : 0.0;
        float offset[3];
        if (l)
            layer_wind_dir(m, l, dir);
        for (int k = 0; k < 3; k++)
            offset[k] = (float)ovc_fold(speed * m->maps_time_s * dir[k], OVC_MAP_PERIOD_M);
        glUniform3fv(u[U_WIND_OFFSET], 1, offset);
        glUniform1i(u[U_LAYER], m->mapped ? i : n);
        n++;
        glDispatchCompute(OVC_MAP_SIZE / OVC_GROUP_SIDE, OVC_MAP_SIZE / OVC_GROUP_SIDE, 1);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    /* Each layer's max-coverage cells, from the maps just made. */
    glUseProgram(m->maps_max_program);
    ovc_gl_bind_unit(OVC_UNIT_MAPS, 0, m->maps);
    glBindImageTexture(OVC_IMAGE_MAPS, m->maps_max, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    for (int k = 0; k < n; k++) {
        glUniform1i(m->maps_max_layer, k);
        glDispatchCompute(OVC_MAPS_CELLS / OVC_GROUP_SIDE, OVC_MAPS_CELLS / OVC_GROUP_SIDE, 1);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

/* Uploads what the weather map changed this frame (creating its texture the first time). */
static void upload_weather_map(ovc_model *m, ovc_core *core)
{
    const ovc_wmap *w = &m->wmap;
    bool any = w->upload_all[0] || w->upload_all[1] || w->upload_count > 0;
    if (!any)
        return;
    if (!m->weather_map && weather_map_texture(core, &m->weather_map) != OVERCAST_OK)
        return;
    ovc_gl_bind_unit(OVC_UNIT_WEATHER_MAP, 0, m->weather_map);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, OVC_WMAP_SIZE);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, OVC_WMAP_SIZE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    for (int g = 0; g < 2; g++)
        if (w->upload_all[g])
            glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, g * OVC_WMAP_LAYERS, OVC_WMAP_SIZE,
                            OVC_WMAP_SIZE, OVC_WMAP_LAYERS, GL_RGBA, GL_FLOAT, w->gen[g].texels);
    for (int k = 0; k < w->upload_count; k++) {
        const ovc_wmap_upload *u = &w->uploads[k];
        if (w->upload_all[u->gen])
            continue;
        int x = u->column ? u->line : u->first, y = u->column ? u->first : u->line;
        int width = u->column ? 1 : u->count, height = u->column ? u->count : 1;
        const float *first = &w->gen[u->gen].texels[((size_t)y * OVC_WMAP_SIZE + (size_t)x) * 4];
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, x, y, u->gen * OVC_WMAP_LAYERS, width, height,
                        OVC_WMAP_LAYERS, GL_RGBA, GL_FLOAT, first);
    }
}

bool ovc_model_update(ovc_model *m, ovc_core *core, const ovc_weather *weather,
                      const ovc_anchor *anchor, const ovc_frame *f)
{
    if (!m->wind_frame_set) {
        memcpy(m->wind_to_ecef, anchor->enu.enu_to_ecef, sizeof m->wind_to_ecef);
        m->wind_frame_set = true;
    }
    /* The weather map, once per view time (channels of one frame share it) or weather. */
    bool changed = false;
    if (ovc_weather_state_mapped(weather->state) || ovc_wmap_active(&m->wmap)) {
        if (!m->wmap_updated || f->time_s != m->wmap_time_s ||
            weather->version != m->wmap_version) {
            ovc_wmap_camera cam = {{f->camera_ecef[0], f->camera_ecef[1], f->camera_ecef[2]},
                                   f->latitude_deg, f->longitude_deg, f->height_m, f->time_s};
            if (ovc_wmap_update(&m->wmap, weather, &cam) != OVERCAST_OK)
                ovc_fail(core, OVERCAST_OUT_OF_MEMORY, "out of memory for the weather map "
                         "(%zu bytes of staging, %zu of tiles): drawing the global layers",
                         (size_t)2 * OVC_WMAP_LAYERS * OVC_WMAP_SIZE * OVC_WMAP_SIZE * 16,
                         (size_t)OVC_TILE_POOL * sizeof(ovc_tile));
            upload_weather_map(m, core);
            m->wmap_updated = true;
            m->wmap_time_s = f->time_s;
            m->wmap_version = weather->version;
            changed = m->wmap.changed;
        }
    }
    bool mapped = ovc_wmap_active(&m->wmap) && m->weather_map != 0;
    /* New maps at a re-centre, a weather change, a switch between layers and slots, or once
     * a layer's wind has carried them OVC_MAP_DRIFT_M since they were made (they cover
     * +-128 km). */
    double drift = 0.0;
    for (int i = 0; i < weather->state->layer_count; i++)
        drift = fmax(drift, weather->state->layers[i].wind_speed_mps *
                                fabs(f->time_s - m->maps_time_s));
    bool remake = !m->maps_valid || m->maps_anchor != anchor->recentres ||
                  m->maps_version != weather->version || mapped != m->mapped ||
                  !(drift <= OVC_MAP_DRIFT_M);
    m->mapped = mapped;
    if (remake)
        m->maps_time_s = f->time_s;
    ovc_layers_block_fill(m, weather, anchor, f, &m->block);
    if (remake) {
        make_maps(m, weather, anchor, &m->block);
        m->maps_anchor = anchor->recentres;
        m->maps_version = weather->version;
        m->maps_valid = true;
    }
    return changed; /* the sky uploads the block with the frame's others (ovc_sky_upload) */
}

void ovc_model_bind(const ovc_model *m)
{
    ovc_gl_bind_unit(OVC_UNIT_NOISE_BASE, 0, m->noise_base);
    ovc_gl_bind_unit(OVC_UNIT_NOISE_DETAIL, 0, m->noise_detail);
    ovc_gl_bind_unit(OVC_UNIT_NOISE_CURL, 0, m->noise_curl);
    ovc_gl_bind_unit(OVC_UNIT_PROFILE, 0, m->profile);
    ovc_gl_bind_unit(OVC_UNIT_MAPS, 0, m->maps);
    ovc_gl_bind_unit(OVC_UNIT_WEATHER_MAP, 0, m->weather_map);
    ovc_gl_bind_unit(OVC_UNIT_MAPS_MAX, 0, m->maps_max);
}

void ovc_model_scope(const ovc_model *m, const ovc_weather *weather, ovc_gl_scope *scope)
{
    scope->groups |= OVC_GL_PROGRAM;
    scope->images |= 1u << OVC_IMAGE_MAPS;
    scope->uniform_buffers |= 1u << OVC_UBO_LAYERS;
    for (int u = OVC_UNIT_NOISE_BASE; u <= OVC_UNIT_MAPS; u++)
        scope->units |= 1u << u;
    scope->units |= 1u << OVC_UNIT_WEATHER_MAP | 1u << OVC_UNIT_MAPS_MAX;
    /* The weather map's uploads set the unpack state. */
    if (ovc_weather_state_mapped(weather->state) || ovc_wmap_active(&m->wmap))
        scope->groups |= OVC_GL_PIXELS;
}
