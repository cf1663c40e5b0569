/*
 * render.c - the cloud pass: the quality presets and the lighting they fill, the OvcRender
 * block of a frame, and the march (render/clouds.comp.glsl) into a cloud target; see
 * render.h.
 */
#include "render/render.h"

#include "render/optics.h"

#include <math.h>
#include <string.h>

/* The quality presets' march, light and phase knobs (README "Presets"; chosen from the
 * benchmark's error-against-time chart). Multiple scattering: the local-slab two-stream
 * model with the forward series (render/multiple.glsl), which the slabs and the scenes of
 * the benchmark prefer to the octave sum (README "Ground truth"); nothing in it is fitted.
 * The octave knobs (a 0.5, b 0.65, c 0.5) act only under OVERCAST_MS_OCTAVES; b = 0.65 was
 * fitted to the tracer before its repair (README "Presets"). The scene's own inputs (sun,
 * ambient, ground) are not part of a preset. `seed` is the seed's public code (REFERENCE.md section 10): fixed
 * 50 m steps (36 across our 1800 m cumulus; no growth), at most 50 km, 10 light steps of
 * 19.6 m, octaves a 0.59, b 0.84, c 1, HG 0.59 blended with Draine 0.69 (alpha 27.11) at
 * Draine weight 1 - 0.943. */
typedef struct ovc_preset {
    int steps;
    double step_growth_m, max_distance_m;
    int light_steps;
    double light_step_m, light_step_growth;
    overcast_multiple_scattering ms;
    int octaves;
    double a, b, c;
    overcast_phase phase;
    double g, g2, lobe_weight, draine_alpha;
    double render_scale;
    int interleave;
    double max_texels;
    double lod_distance_m;
} ovc_preset;

static const ovc_preset presets[4] = {
    /* low */ {48, 6000.0, 300000.0, 6, 40.0, 1.8, OVERCAST_MS_TWO_STREAM_SERIES, 4, 0.5, 0.65,
               0.5, OVERCAST_PHASE_JENDERSIE_DEON, 0.8, -0.3, 0.25, 27.113694, 0.5, 2, 230400.0, 0.0},
    /* balanced */ {96, 8000.0, 300000.0, 12, 30.0, 1.4, OVERCAST_MS_TWO_STREAM_SERIES, 8, 0.5,
                    0.65, 0.5, OVERCAST_PHASE_JENDERSIE_DEON, 0.8, -0.3, 0.25, 27.113694, 1.0, 4, 921600.0, 0.0},
    /* high */ {192, 16000.0, 300000.0, 24, 20.0, 1.2, OVERCAST_MS_TWO_STREAM_SERIES, 8, 0.5, 0.65,
                0.5, OVERCAST_PHASE_JENDERSIE_DEON, 0.8, -0.3, 0.25, 27.113694, 1.0, 1, 0.0, 0.0},
    /* seed */ {36, 1e8, 50000.0, 10, 19.6, 1.0, OVERCAST_MS_OCTAVES, 8, 0.59, 0.84, 1.0,
                OVERCAST_PHASE_HG_DRAINE, 0.59, 0.69, 0.057, 27.11369, 1.0, 1, 0.0, 0.0},
};

_Static_assert(OVERCAST_MS_OCTAVES == OVC_MS_OCTAVES, "interface.h: OVC_MS_OCTAVES");
_Static_assert(OVERCAST_MS_TWO_STREAM == OVC_MS_TWO_STREAM, "interface.h: OVC_MS_TWO_STREAM");
_Static_assert(OVERCAST_MS_TWO_STREAM_SERIES == OVC_MS_TWO_STREAM_SERIES,
               "interface.h: OVC_MS_TWO_STREAM_SERIES");

static const ovc_preset *preset_of(overcast_quality quality)
{
    int q = quality == OVERCAST_QUALITY_LOW ? 0 : quality == OVERCAST_QUALITY_HIGH ? 2
          : quality == OVERCAST_QUALITY_SEED ? 3 : 1;
    return &presets[q];
}

/* A field is used as given when it is not zero or its bit is in `given`; else the default. */
#define GIVEN(bit, value) ((l.given & (bit)) || (value) != 0)

overcast_status ovc_lighting_resolve(overcast_quality quality, const overcast_lighting *in,
                                     overcast_lighting *out, overcast_message *msg)
{
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    if (in)
        l = *in;
    const unsigned known = OVERCAST_LIGHTING_GIVEN_G | OVERCAST_LIGHTING_GIVEN_G2 |
                           OVERCAST_LIGHTING_GIVEN_LOBE_WEIGHT |
                           OVERCAST_LIGHTING_GIVEN_DRAINE_ALPHA |
                           OVERCAST_LIGHTING_GIVEN_OCTAVE_EXTINCTION |
                           OVERCAST_LIGHTING_GIVEN_OCTAVE_CONTRIBUTION |
                           OVERCAST_LIGHTING_GIVEN_OCTAVE_ECCENTRICITY |
                           OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE |
                           OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY |
                           OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO |
                           OVERCAST_LIGHTING_GIVEN_MAX_CLOUD_TEXELS |
                           OVERCAST_LIGHTING_GIVEN_LOD_DISTANCE;
    if (l.given & ~known)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "lighting.given = 0x%x: bits 0x%x are no "
                               "OVERCAST_LIGHTING_GIVEN_* flag", l.given, l.given & ~known);
    if ((int)l.phase < OVERCAST_PHASE_DEFAULT || (int)l.phase > OVERCAST_PHASE_HG_DRAINE)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "lighting.phase = %d: not an overcast_phase", (int)l.phase);
    if ((int)l.multiple_scattering < OVERCAST_MS_DEFAULT ||
        (int)l.multiple_scattering > OVERCAST_MS_TWO_STREAM_SERIES)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "lighting.multiple_scattering = %d: not an "
                               "overcast_multiple_scattering", (int)l.multiple_scattering);
    const ovc_preset *p = preset_of(quality);
    if (l.phase == OVERCAST_PHASE_DEFAULT)
        l.phase = p->phase;
    if (l.multiple_scattering == OVERCAST_MS_DEFAULT)
        l.multiple_scattering = p->ms;
#define DEFAULT(field, value) if (l.field == 0) l.field = (value)
#define DEFAULT_UNLESS_GIVEN(bit, field, value) if (!GIVEN(bit, l.field)) l.field = (value)
    DEFAULT(droplet_diameter_um, 20.0);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_G, g, p->g);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_G2, g2, p->g2);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_LOBE_WEIGHT, lobe_weight, p->lobe_weight);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_DRAINE_ALPHA, draine_alpha, p->draine_alpha);
    DEFAULT(octaves, p->octaves);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_OCTAVE_EXTINCTION, octave_extinction, p->a);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_OCTAVE_CONTRIBUTION, octave_contribution, p->b);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_OCTAVE_ECCENTRICITY, octave_eccentricity, p->c);
    DEFAULT_UNLESS_GIVEN(OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO, ground_albedo, 0.15);
    DEFAULT(steps, p->steps);
    DEFAULT(step_growth_m, p->step_growth_m);
    DEFAULT(light_steps, p->light_steps);
    DEFAULT(light_step_m, p->light_step_m);
    DEFAULT(light_step_growth, p->light_step_growth);
    DEFAULT(max_distance_m, p->max_distance_m);
    DEFAULT(render_scale, p->render_scale);
    DEFAULT(march_interleave, p->interleave);
    if (!(l.given & OVERCAST_LIGHTING_GIVEN_MAX_CLOUD_TEXELS) && l.max_cloud_texels == 0)
        l.max_cloud_texels = p->max_texels;
    if (!(l.given & OVERCAST_LIGHTING_GIVEN_LOD_DISTANCE) && l.lod_distance_m == 0)
        l.lod_distance_m = p->lod_distance_m;
#undef DEFAULT
#undef DEFAULT_UNLESS_GIVEN
    const double *sun = l.sun_irradiance, *sky = l.ambient_sky;
    if (!GIVEN(OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE, sun[0] || sun[1] || sun[2]))
        l.sun_irradiance[0] = l.sun_irradiance[1] = l.sun_irradiance[2] = 1.0;
    if (!GIVEN(OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY, sky[0] || sky[1] || sky[2])) {
        l.ambient_sky[0] = 0.05;
        l.ambient_sky[1] = 0.07;
        l.ambient_sky[2] = 0.11;
    }
#define RANGE(field, lo, hi)                                                                  \
    if (!((double)l.field >= (lo) && (double)l.field <= (hi)))                                \
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,                                \
                               "lighting." #field " = %g: must be %g..%g", (double)l.field,   \
                               (double)(lo), (double)(hi));
    RANGE(droplet_diameter_um, 5.0, 50.0)
    RANGE(g, -0.99, 0.99)
    RANGE(g2, -0.99, 0.99)
    RANGE(lobe_weight, 0.0, 1.0)
    RANGE(draine_alpha, 0.0, 100.0)
    RANGE(octaves, 1, 16)
    RANGE(octave_extinction, 0.0, 1.0)
    RANGE(octave_contribution, 0.0, 1.0)
    RANGE(octave_eccentricity, 0.0, 1.0)
    RANGE(sun_irradiance[0], 0.0, 1e6)
    RANGE(sun_irradiance[1], 0.0, 1e6)
    RANGE(sun_irradiance[2], 0.0, 1e6)
    RANGE(ambient_sky[0], 0.0, 1e6)
    RANGE(ambient_sky[1], 0.0, 1e6)
    RANGE(ambient_sky[2], 0.0, 1e6)
    RANGE(ground_albedo, 0.0, 1.0)
    RANGE(steps, 4, 2048)
    RANGE(light_steps, 1, OVC_MAX_LIGHT_STEPS)
    RANGE(light_step_m, 1.0, 10000.0)
    RANGE(light_step_growth, 1.0, 4.0)
    RANGE(step_growth_m, 100.0, 1e8)
    RANGE(max_distance_m, 100.0, 2e6)
    RANGE(render_scale, 0.1, 1.0)
    RANGE(max_cloud_texels, 0.0, 67108864.0)
    RANGE(lod_distance_m, 0.0, 1e7)
#undef RANGE
    if (l.march_interleave != 1 && l.march_interleave != 2 && l.march_interleave != 4)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "lighting.march_interleave = %d: must be 1, 2 or 4",
                               l.march_interleave);
    l.given = known; /* every field now holds what is meant, 0 included */
    *out = l;
    return OVERCAST_OK;
}
#undef GIVEN

overcast_status ovc_render_create(ovc_render *r, const ovc_shader_env *env,
                                  overcast_quality quality)
{
    memset(r, 0, sizeof *r);
    r->quality = quality;
    ovc_lighting_resolve(quality, NULL, &r->lighting, NULL);
    overcast_status s = OVERCAST_OK;
    for (int v = 0; v < 2 && s == OVERCAST_OK; v++) {
        ovc_shader_env variant = *env;
        variant.defines = v ? OVC_WEATHER_MAPPED_DEFINE : NULL;
        s = ovc_program_build(&variant, "render/clouds.comp.glsl", NULL, &r->clouds_program[v]);
    }
    if (s != OVERCAST_OK) {
        if (r->clouds_program[0])
            glDeleteProgram(r->clouds_program[0]);
        r->clouds_program[0] = 0;
        return s; /* the loader has put the reason in env->msg and the log */
    }
    glGenSamplers(1, &r->depth_sampler);
    glSamplerParameteri(r->depth_sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(r->depth_sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(r->depth_sampler, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    return OVERCAST_OK;
}

void ovc_render_destroy(ovc_render *r)
{
    for (int v = 0; v < 2; v++)
        if (r->clouds_program[v])
            glDeleteProgram(r->clouds_program[v]);
    if (r->depth_sampler)
        glDeleteSamplers(1, &r->depth_sampler);
    memset(r, 0, sizeof *r);
}

void ovc_render_target_size(const ovc_render *r, const int viewport[4], int *width,
                            int *height)
{
    /* The render scale, lowered where the target would hold more than max_cloud_texels. */
    double scale = r->lighting.render_scale, cap = r->lighting.max_cloud_texels;
    double texels = (double)viewport[2] * viewport[3] * scale * scale;
    if (cap > 0.0 && texels > cap)
        scale *= sqrt(cap / texels);
    int w = (int)lrint(viewport[2] * scale);
    int h = (int)lrint(viewport[3] * scale);
    *width = w < 1 ? 1 : w;
    *height = h < 1 ? 1 : h;
}

overcast_status ovc_render_check_depth(const overcast_view *view, overcast_message *msg)
{
    if ((int)view->depth < OVERCAST_DEPTH_GL || (int)view->depth > OVERCAST_DEPTH_LOGARITHMIC)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "view.depth = %d: not an overcast_depth_kind", (int)view->depth);
    if (view->depth_texture && !glIsTexture(view->depth_texture))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "view.depth_texture = %u: not a GL texture", view->depth_texture);
    if (view->depth_texture && view->depth == OVERCAST_DEPTH_LOGARITHMIC &&
        !(view->log_depth_c > 0.0 && view->log_depth_far_m > 0.0 &&
          isfinite(view->log_depth_c * view->log_depth_far_m)))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "view.log_depth_c = %g, view.log_depth_far_m = %g: both must be "
                               "positive for logarithmic depth",
                               view->log_depth_c, view->log_depth_far_m);
    return OVERCAST_OK;
}

/* The farthest a point of any layer can be seen from the camera: along the ray that grazes
 * the planet, the distance to the horizon plus the distance from there out to the highest
 * layer's top, sqrt((R + h)^2 - R^2) + sqrt((R + H)^2 - R^2) on the anchor sphere. A camera
 * below the planet's sphere (h < 0) counts as on it. Huge without layers. */
static double horizon_distance(const ovc_frame *f, const ovc_render_inputs *in)
{
    if (in->layer_count == 0)
        return 1e30;
    double top = fmax(in->top_m, 0.0);
    double r = f->planet_radius_m, h = fmax(f->height_above_sphere_m, 0.0);
    return sqrt(h * (2.0 * r + h)) + sqrt(top * (2.0 * r + top));
}

void ovc_render_block_fill(const ovc_render *r, const ovc_frame *f,
                           const ovc_render_inputs *in, ovc_render_block *out)
{
    const overcast_lighting *l = &r->lighting;
    memset(out, 0, sizeof *out);
    for (int i = 0; i < 3; i++)
        out->sun_dir[i] = (float)in->sun_dir[i];
    /* Below the horizon (beyond the sun's radius) the sun lights nothing directly. */
    out->sun_visible = in->sun_elevation_deg > -0.27 ? 1 : 0;
    for (int i = 0; i < 3; i++) {
        out->sun_irradiance[i] = (float)l->sun_irradiance[i];
        out->ambient_sky[i] = (float)l->ambient_sky[i];
    }
    out->ground_albedo = (float)l->ground_albedo;
    switch (l->phase) {
    case OVERCAST_PHASE_ISOTROPIC: out->phase_kind = OVC_PHASE_ISOTROPIC; break;
    case OVERCAST_PHASE_HG: out->phase_kind = OVC_PHASE_HG; break;
    case OVERCAST_PHASE_TWO_LOBE_HG: out->phase_kind = OVC_PHASE_TWO_LOBE_HG; break;
    case OVERCAST_PHASE_DEFAULT:
    case OVERCAST_PHASE_JENDERSIE_DEON:
    case OVERCAST_PHASE_HG_DRAINE:
    default: out->phase_kind = OVC_PHASE_HG_DRAINE; break;
    }
    if (l->phase == OVERCAST_PHASE_HG_DRAINE) {
        out->phase_params[0] = (float)l->g;
        out->phase_params[1] = (float)l->g2;
        out->phase_params[2] = (float)l->draine_alpha;
        out->phase_params[3] = (float)l->lobe_weight;
    } else if (out->phase_kind == OVC_PHASE_HG_DRAINE) {
        ovc_jd_params p = ovc_jd_fit(l->droplet_diameter_um);
        out->phase_params[0] = (float)p.g_hg;
        out->phase_params[1] = (float)p.g_d;
        out->phase_params[2] = (float)p.alpha;
        out->phase_params[3] = (float)p.w;
    } else {
        out->phase_params[0] = (float)l->g;
        out->phase_params[1] = (float)l->g2;
        out->phase_params[2] = (float)l->lobe_weight;
    }
    out->phase_g = (float)ovc_phase_mean_cosine(out->phase_kind, out->phase_params);
    out->ms_model = (int32_t)l->multiple_scattering; /* resolved: never DEFAULT */
    out->octave_a = (float)l->octave_extinction;
    out->octave_b = (float)l->octave_contribution;
    out->octave_c = (float)l->octave_eccentricity;
    out->octave_count = l->octaves;
    out->max_distance_m = (float)fmin(l->max_distance_m, horizon_distance(f, in));
    out->steps = l->steps;
    out->light_steps = l->light_steps;
    out->light_step_m = (float)l->light_step_m;
    out->target_size[0] = (float)in->width;
    out->target_size[1] = (float)in->height;
    out->light_step_growth = (float)l->light_step_growth;
    out->step_growth_m = (float)l->step_growth_m;
    const overcast_view *v = in->view;
    out->depth_kind = v->depth_texture ? (int32_t)v->depth : OVC_DEPTH_NONE;
    out->log_depth_c = (float)v->log_depth_c;
    out->log_depth_far_m = (float)v->log_depth_far_m;
    out->taa_rooks[0] = in->jitter.rooks[0];
    out->taa_rooks[1] = in->jitter.rooks[1];
    out->taa_segment = in->jitter.segment;
    out->taa_window = in->jitter.window;
    out->taa_noise_phase[0] = in->jitter.noise_phase[0];
    out->taa_noise_phase[1] = in->jitter.noise_phase[1];
    out->lod_distance_m = (float)l->lod_distance_m;
    out->interleave = in->jitter.interleave;
    out->block_offset[0] = in->jitter.offset[0];
    out->block_offset[1] = in->jitter.offset[1];
}

void ovc_render_prepare(ovc_render *r, const ovc_frame *f, const ovc_render_inputs *in)
{
    ovc_render_block_fill(r, f, in, &r->block);
    r->mapped = in->weather_mapped ? 1 : 0;
}

void ovc_render_clouds(const ovc_render *r, GLuint depth_texture, GLuint radiance_ring,
                       GLuint distance_ring, int layer)
{
    ovc_gl_bind_unit(OVC_UNIT_HOST_DEPTH, 0, depth_texture);
    glBindSampler(OVC_UNIT_HOST_DEPTH, r->depth_sampler);
    glUseProgram(r->clouds_program[r->mapped]);
    glBindImageTexture(OVC_IMAGE_CLOUD_RADIANCE, radiance_ring, 0, GL_FALSE, layer,
                       GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(OVC_IMAGE_CLOUD_DISTANCE, distance_ring, 0, GL_FALSE, layer,
                       GL_WRITE_ONLY, GL_R32F);
    /* One texel of every b x b block: the ring layer is the target's size over b. */
    GLuint b = (GLuint)r->block.interleave;
    GLuint w = ((GLuint)r->block.target_size[0] + b - 1) / b;
    GLuint h = ((GLuint)r->block.target_size[1] + b - 1) / b;
    glDispatchCompute((w + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE,
                      (h + OVC_GROUP_SIDE - 1) / OVC_GROUP_SIDE, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void ovc_render_scope(ovc_gl_scope *scope)
{
    scope->groups |= OVC_GL_PROGRAM;
    scope->units |= 1u << OVC_UNIT_HOST_DEPTH;
    scope->images |= 1u << OVC_IMAGE_CLOUD_RADIANCE | 1u << OVC_IMAGE_CLOUD_DISTANCE;
    scope->uniform_buffers |= 1u << OVC_UBO_RENDER;
}
