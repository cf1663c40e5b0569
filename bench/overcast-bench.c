/*
 * overcast-bench - speed against accuracy. For each standard scene it renders a path-traced
 * reference (shaders/reference.comp.glsl), then every real-time setting (the presets, and
 * one knob at a time swept from BALANCED: primary steps, light steps, octaves (under the
 * seed's octave model), the multiple-scattering model, phase
 * function, TAA window, render scale), timing each frame on the GPU (GL_TIME_ELAPSED
 * queries) and on the wall clock (glFinish), and measuring the converged result's error
 * against the reference. Writes results.csv, a gnuplot script and its chart (PNG and SVG):
 * error against time per scene, the Pareto front drawn, every preset labelled.
 * With --stability it renders the stress scenes instead (stability.csv). With --slabs it
 * renders the uniform-slab cases of tests/test_truth_slab.c with the presets and the tracer
 * (slabs.csv): how far the real-time light is from the truth from thin to thick. With
 * --decompose it splits each scene's light into single and multiple scattering, sky and
 * ground, for the reference and the renderer (decompose.csv).
 *
 * Errors (README "Ground truth"): with L the luminance of the clouds' radiance, T the eye
 * ray's transmittance, means over the image's pixels:
 *   relative luminance error  mean |L - L_ref| / mean L_ref
 *   transmittance error       mean |T - T_ref|
 *   log-luminance RMSE        sqrt(mean (ln(L + e) - ln(L_ref + e))^2), e = max(0.01 mean
 *                             L_ref, 1e-4)
 * all over the pixels farther than OVC_SUN_CONE_DEG = 10 deg from the sun: the reference
 * delta-scales the Jendersie-d'Eon phase's narrow forward lobe, which is 0.94 of the phase
 * function at 2 deg from the sun, 0.51 at 5 and 0.13 at 10 (README "Ground truth"), so the
 * reference's single-scattered light inside the cone is not the truth; outside it the lobe's
 * share, and so the reference's error, is at most 13 % of the single scattering there (and
 * 1.5 % at 45 deg). The cone also keeps out the renderer's cloud texels (2.5 deg at 48x27 and
 * half resolution) whose jittered rays reach the lobe,
 *   luminance ratio           mean L / mean L_ref: the bias of the light alone (the first
 *                             metric also counts edges misplaced by resolution)
 *   reference noise           mean (sqrt(2 / pi) sigma_ref) / mean L_ref: what the first
 *                             metric would read for a perfect renderer (the mean absolute
 *                             value of the reference's own noise); results within twice it
 *                             are at the reference's noise level, not the renderer's error.
 */
#define _POSIX_C_SOURCE 200809L
#include "headless_gl.h"
#include "overcast_geo.h"
#include "overcast_truth.h"
#include "view.h"

#include <epoxy/gl.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define DEG (3.14159265358979323846 / 180.0)

typedef struct scene {
    const char *name, *about;
    double lat, lon, alt, heading, pitch, sun_az, sun_el;
    overcast_layer layer;
} scene;

/* The standard scenes (README "Ground truth" lists them as demo options). */
static const scene scenes[] = {
    {"cumulus-noon", "cumulus field at noon from the ground", 47.45, -122.31, 100, 115, 25, 180,
     65, {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"cumulus-sunset", "the same at sunset, backlit", 47.45, -122.31, 100, 300, 6, 300, 4,
     {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"stratus-below", "overcast stratus from below", 47.45, -122.31, 50, 115, 25, 160, 40,
     {OVERCAST_CLOUD_STRATUS, 1.0, 400, 400, 0, 0, 0, 0, 0}},
    {"inside-cumulus", "flying inside a cumulus layer", 47.45, -122.31, 2200, 115, 0, 140, 40,
     {OVERCAST_CLOUD_CUMULUS, 0.7, 1500, 1800, 0, 0, 0, 0, 0}},
    {"above-10km", "looking down on a layer from 10 km", 47.45, -122.31, 10000, 115, -35, 160,
     45, {OVERCAST_CLOUD_STRATOCUMULUS, 0.6, 800, 700, 0, 0, 0, 0, 0}},
    {"horizon-2km", "horizon at grazing angles from 2 km", 47.45, -122.31, 2000, 115, -1, 200,
     30, {OVERCAST_CLOUD_STRATOCUMULUS, 0.6, 800, 700, 0, 0, 0, 0, 0}},
    {"cb-backlit", "cumulonimbus tower backlit", 47.45, -122.31, 300, 120, 12, 120, 18,
     {OVERCAST_CLOUD_CUMULONIMBUS, 0.3, 800, 9000, 0, 0, 0, 0, 0}},
};
enum { SCENES = sizeof scenes / sizeof scenes[0] };

/* The stress scenes: where each approximation fails (README "Stability"). */
static const scene stress[] = {
    {"octaves-thick-backlit", "octave approximation in a thick backlit cloud", 47.45, -122.31,
     300, 120, 12, 120, 18, {OVERCAST_CLOUD_CUMULONIMBUS, 0.6, 800, 9000, 0, 0, 0, 0, 0}},
    {"horizon-coarse", "coarse steps at the horizon", 47.45, -122.31, 2000, 115, -1, 200, 30,
     {OVERCAST_CLOUD_STRATOCUMULUS, 0.6, 800, 700, 0, 0, 0, 0, 0}},
    {"far-from-anchor", "float precision 9.9 km from the anchor", 47.45, -122.31, 1000, 115,
     10, 160, 40, {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"at-20km", "float precision at 20 km altitude", 47.45, -122.31, 20000, 115, -20, 160, 40,
     {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"sun-below", "sun 5 deg below the horizon", 47.45, -122.31, 100, 300, 10, 300, -5,
     {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"sun-grazing", "sun 1 deg up", 47.45, -122.31, 100, 300, 8, 300, 1,
     {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"sun-zenith", "sun 89 deg up", 47.45, -122.31, 100, 115, 25, 160, 89,
     {OVERCAST_CLOUD_CUMULUS, 0.45, 1500, 1800, 0, 0, 0, 0, 0}},
    {"coverage-0", "coverage 0", 47.45, -122.31, 100, 115, 25, 160, 40,
     {OVERCAST_CLOUD_CUMULUS, 0.0, 1500, 1800, 0, 0, 0, 0, 0}},
    {"coverage-1", "coverage 1", 47.45, -122.31, 100, 115, 25, 160, 40,
     {OVERCAST_CLOUD_CUMULUS, 1.0, 1500, 1800, 0, 0, 0, 0, 0}},
    {"dense-1-per-m", "extreme density: a uniform deck of 1 /m", 47.45, -122.31, 100, 115, 25,
     160, 40, {OVERCAST_CLOUD_STRATUS, 1.0, 400, 400, 0, 0, 1.0, 0.999, 0}},
    {"thin-1e-5-per-m", "extreme density: a uniform deck of 1e-5 /m", 47.45, -122.31, 100, 115,
     25, 160, 40, {OVERCAST_CLOUD_STRATUS, 1.0, 400, 400, 0, 0, 1e-5, 0.999, 0}},
};
enum { STRESS = sizeof stress / sizeof stress[0] };

typedef struct config {
    char name[48];
    const char *knob;           /* "preset" or the knob swept */
    overcast_quality quality;   /* the preset, or BALANCED for sweeps */
    overcast_lighting lighting; /* zero fields: the preset's */
    int window;                 /* TAA N */
} config;

typedef struct result {
    double gpu_ms, wall_ms, rel_error, t_error, log_rmse, noise;
    double lum_ratio;           /* mean L / mean L_ref: the lighting's bias, without the
                                   edges' misplacement that the first metric also counts */
    int invalid;
    bool pareto;
} result;

typedef struct options {
    const char *out;
    int width, height, samples;
    bool quick, stability, slabs, decompose, costs;
    const char *reference;      /* --reference: the slabs' tracer values from this CSV */
    const char *cache;          /* --reference-cache: traced scene references kept here */
    const char *only;           /* --scene: this scene alone */
} options;

static int make_configs(config *c, bool quick)
{
    int n = 0;
    const char *preset_names[4] = {"low", "balanced", "high", "seed"};
    for (int q = 0; q < 4; q++) {
        memset(&c[n], 0, sizeof c[n]);
        snprintf(c[n].name, sizeof c[n].name, "%s", preset_names[q]);
        c[n].knob = "preset";
        c[n].quality = (overcast_quality)(OVERCAST_QUALITY_LOW + q);
        c[n].window = 0; /* the default for the preset's march interleave */
        n++;
    }
    if (quick)
        return n;
#define SWEEP(knob_name, field, values, count, fmt)                                          \
    for (int i = 0; i < (count); i++) {                                                      \
        memset(&c[n], 0, sizeof c[n]);                                                       \
        c[n].knob = knob_name;                                                               \
        c[n].quality = OVERCAST_QUALITY_BALANCED;                                            \
        c[n].window = 0;                                                                     \
        c[n].lighting.field = values[i];                                                     \
        snprintf(c[n].name, sizeof c[n].name, knob_name "=" fmt, values[i]);                 \
        n++;                                                                                 \
    }
    const int steps[4] = {24, 48, 192, 384};
    const int light[4] = {2, 4, 10, 16};
    const int octaves[4] = {1, 2, 4, 8}; /* under the seed's octave model */
    const double scales[2] = {0.25, 1.0};
    SWEEP("steps", steps, steps, 4, "%d")
    SWEEP("light_steps", light_steps, light, 4, "%d")
    SWEEP("octaves", octaves, octaves, 4, "%d")
    for (int i = n - 4; i < n; i++)
        c[i].lighting.multiple_scattering = OVERCAST_MS_OCTAVES;
    SWEEP("render_scale", render_scale, scales, 2, "%.2f")
    const double lods[2] = {5000.0, 20000.0};
    SWEEP("lod_distance_m", lod_distance_m, lods, 2, "%.0f")
#undef SWEEP
    /* balanced as it was before the local-slab model: the octave sum, 6 light steps of 40 m
     * growing 2x: the time the presets are held to (README "Ground truth"). */
    memset(&c[n], 0, sizeof c[n]);
    c[n].knob = "multiple_scattering";
    c[n].quality = OVERCAST_QUALITY_BALANCED;
    c[n].window = 8;
    c[n].lighting.multiple_scattering = OVERCAST_MS_OCTAVES;
    c[n].lighting.render_scale = 0.5;
    c[n].lighting.march_interleave = 1;
    c[n].lighting.light_steps = 6;
    c[n].lighting.light_step_m = 40.0;
    c[n].lighting.light_step_growth = 2.0;
    snprintf(c[n].name, sizeof c[n].name, "balanced-before");
    n++;
    /* The render modes (issue 13): every texel of the full-resolution target, the quarter-
     * resolution target marched in full (balanced before reduced-rate marching), and 1/4 of
     * the full-resolution texels per frame (1/16: balanced itself). */
    const double mode_scale[3] = {1.0, 0.5, 1.0};
    const int mode_interleave[3] = {1, 1, 2}, mode_window[3] = {8, 8, 8};
    const char *mode_names[3] = {"every-pixel", "quarter-res", "interleave=2"};
    for (int i = 0; i < 3; i++) {
        memset(&c[n], 0, sizeof c[n]);
        c[n].knob = "render_mode";
        c[n].quality = OVERCAST_QUALITY_BALANCED;
        c[n].window = mode_window[i];
        c[n].lighting.render_scale = mode_scale[i];
        c[n].lighting.march_interleave = mode_interleave[i];
        snprintf(c[n].name, sizeof c[n].name, "%s", mode_names[i]);
        n++;
    }
    /* The multiple-scattering candidates besides the preset's (octaves: the sweep above). */
    memset(&c[n], 0, sizeof c[n]);
    c[n].knob = "multiple_scattering";
    c[n].quality = OVERCAST_QUALITY_BALANCED;
    c[n].window = 0;
    c[n].lighting.multiple_scattering = OVERCAST_MS_TWO_STREAM;
    snprintf(c[n].name, sizeof c[n].name, "ms=two-stream");
    n++;
    const overcast_phase phases[3] = {OVERCAST_PHASE_ISOTROPIC, OVERCAST_PHASE_HG,
                                      OVERCAST_PHASE_TWO_LOBE_HG};
    const char *phase_names[3] = {"isotropic", "hg", "two-lobe"};
    for (int i = 0; i < 3; i++) {
        memset(&c[n], 0, sizeof c[n]);
        c[n].knob = "phase";
        c[n].quality = OVERCAST_QUALITY_BALANCED;
        c[n].window = 0;
        c[n].lighting.phase = phases[i];
        snprintf(c[n].name, sizeof c[n].name, "phase=%s", phase_names[i]);
        n++;
    }
    const int windows[2] = {2, 4}; /* visits of each texel (balanced: 8) */
    for (int i = 0; i < 2; i++) {
        memset(&c[n], 0, sizeof c[n]);
        c[n].knob = "taa_window";
        c[n].quality = OVERCAST_QUALITY_BALANCED;
        c[n].window = windows[i];
        snprintf(c[n].name, sizeof c[n].name, "taa_window=%d", windows[i]);
        n++;
    }
    return n;
}

static overcast_view view_of(const scene *s, int w, int h)
{
    return support_view_at(s->lat, s->lon, s->alt, s->heading, s->pitch, w, h, 60.0);
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static double luminance(const float *c)
{
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

/* Reads the cloud result (RGBA16F, w x h at the render scale) and resamples it bilinearly
 * to the reference's W x H, as the composite does. */
static void read_result(overcast_sky *sky, int width, int height, float *out)
{
    unsigned tex = 0;
    int w = 0, h = 0;
    overcast_get_cloud_textures(sky, &tex, NULL, &w, &h);
    float *px = malloc((size_t)w * (size_t)h * 4 * sizeof(float));
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            double fx = (x + 0.5) * w / width - 0.5, fy = (y + 0.5) * h / height - 0.5;
            int x0 = (int)floor(fx), y0 = (int)floor(fy);
            double ax = fx - x0, ay = fy - y0;
            for (int c = 0; c < 4; c++) {
                double v = 0.0;
                for (int j = 0; j < 2; j++)
                    for (int i = 0; i < 2; i++) {
                        int xi = x0 + i < 0 ? 0 : (x0 + i >= w ? w - 1 : x0 + i);
                        int yj = y0 + j < 0 ? 0 : (y0 + j >= h ? h - 1 : y0 + j);
                        v += (i ? ax : 1 - ax) * (j ? ay : 1 - ay) * px[4 * (yj * w + xi) + c];
                    }
                out[4 * (y * width + x) + c] = (float)v;
            }
        }
    free(px);
}

/* The metrics leave out the pixels within this angle of the sun (the header says why). */
#define OVC_SUN_CONE_DEG 10.0

/* Marks the pixels of view v within OVC_SUN_CONE_DEG of the sun (mask[i] = 0 there, 1
 * elsewhere). */
static int sun_mask(const overcast_sky *sky, const overcast_view *v, unsigned char *mask)
{
    double az = 0.0, el = 0.0, origin[3], local[9], sun[3] = {0.0, 0.0, 0.0};
    overcast_get_sun(sky, &az, &el);
    /* The sun is set by hand, so every view sees it at (az, el) in its own horizon frame. */
    double a = az * (3.14159265358979323846 / 180.0), e = el * (3.14159265358979323846 / 180.0);
    double enu[3] = {cos(e) * sin(a), cos(e) * cos(a), sin(e)};
    ovc_geo_geodetic_to_ecef(v->latitude_deg, v->longitude_deg, 0.0, origin, local);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            sun[r] += local[3 * r + c] * enu[c];
    int kept = 0;
    for (int y = 0; y < v->viewport[3]; y++)
        for (int x = 0; x < v->viewport[2]; x++) {
            double d[3] = {0.0, 0.0, 0.0};
            overcast_view_pixel_direction(v, x + 0.5, y + 0.5, d, NULL);
            double cosine = d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2];
            mask[y * v->viewport[2] + x] = cosine < cos(OVC_SUN_CONE_DEG * DEG);
            kept += mask[y * v->viewport[2] + x];
        }
    return kept;
}

static void measure(const overcast_truth_image *ref, const unsigned char *mask, const float *img,
                    result *r)
{
    int n = 0;
    for (int i = 0; i < ref->width * ref->height; i++)
        n += mask[i];
    n = n > 0 ? n : 1;
    double mean_ref = 0.0, noise = 0.0;
    for (int i = 0; i < ref->width * ref->height; i++) {
        if (!mask[i])
            continue;
        mean_ref += luminance(ref->rgbt + 4 * i) / n;
        noise += sqrt(2.0 / 3.14159265358979) * ref->std_error[i] / n;
    }
    /* e: 1 % of the mean, and at least 1e-4 (a dark image's log error would otherwise read
     * its last float bits). */
    double e = fmax(0.01 * mean_ref, 1e-4), abs_err = 0.0, t_err = 0.0, log_sq = 0.0;
    double mean_img = 0.0;
    r->invalid = 0;
    for (int i = 0; i < ref->width * ref->height; i++) {
        for (int c = 0; c < 4; c++)
            r->invalid += !isfinite(img[4 * i + c]);
        if (!mask[i])
            continue;
        double l = luminance(img + 4 * i), lr = luminance(ref->rgbt + 4 * i);
        abs_err += fabs(l - lr) / n;
        mean_img += l / n;
        t_err += fabs(img[4 * i + 3] - ref->rgbt[4 * i + 3]) / n;
        log_sq += pow(log(fmax(l, 0.0) + e) - log(fmax(lr, 0.0) + e), 2.0) / n;
    }
    double scale = mean_ref > 1e-9 ? mean_ref : 1.0;
    r->rel_error = abs_err / scale;
    r->t_error = t_err;
    r->log_rmse = sqrt(log_sq);
    r->noise = noise / scale;
    r->lum_ratio = mean_img / scale;
}

/* The frames a still view takes to converge: the window's visits of every texel (0: 8),
 * each texel visited once every b^2 frames under march interleave b. */
static int window_frames(int window, int interleave)
{
    return (window ? window : 8) * interleave * interleave;
}

/* Renders config c of a scene: the TAA window's frames (a still view converges), timing each. */
static void run_config(overcast_sky *sky, const overcast_view *v, const config *c,
                       const overcast_truth_image *ref, const unsigned char *mask, result *r)
{
    overcast_lighting l;
    overcast_resolve_lighting(c->quality, &c->lighting, &l, NULL);
    overcast_set_lighting(sky, &l);
    overcast_temporal t;
    memset(&t, 0, sizeof t);
    t.window = c->window;
    overcast_set_temporal(sky, &t);
    overcast_reset_history(sky);
    /* GPU time from two timestamps around the frame (GL_TIME_ELAPSED reads 0 on llvmpipe,
     * whose compute dispatches run outside the query's span; timestamps bracket them). */
    GLuint query[2];
    glGenQueries(2, query);
    double gpu = 0.0, wall = 0.0;
    int frames = window_frames(c->window, l.march_interleave);
    frames = frames < 2 ? 2 : frames;
    overcast_render_clouds(sky, v); /* untimed: first-use costs (maps, textures) */
    overcast_reset_history(sky);
    for (int k = 0; k < frames; k++) {
        glFinish();
        double t0 = now_ms();
        glQueryCounter(query[0], GL_TIMESTAMP);
        overcast_render_clouds(sky, v);
        glQueryCounter(query[1], GL_TIMESTAMP);
        glFinish();
        wall += now_ms() - t0;
        GLuint64 a = 0, b = 0;
        glGetQueryObjectui64v(query[0], GL_QUERY_RESULT, &a);
        glGetQueryObjectui64v(query[1], GL_QUERY_RESULT, &b);
        gpu += (double)(b - a) * 1e-6;
    }
    glDeleteQueries(2, query);
    r->gpu_ms = gpu / frames;
    r->wall_ms = wall / frames;
    float *img = malloc((size_t)ref->width * (size_t)ref->height * 4 * sizeof(float));
    read_result(sky, ref->width, ref->height, img);
    measure(ref, mask, img, r);
    free(img);
}

/* Marks the configs no other config beats in both time and error. */
static void mark_pareto(result *r, int n)
{
    for (int i = 0; i < n; i++) {
        r[i].pareto = true;
        for (int j = 0; j < n; j++)
            if (j != i && r[j].gpu_ms <= r[i].gpu_ms && r[j].rel_error <= r[i].rel_error &&
                (r[j].gpu_ms < r[i].gpu_ms || r[j].rel_error < r[i].rel_error))
                r[i].pareto = false;
    }
}

static bool setup_scene(overcast_sky *sky, const scene *s)
{
    overcast_layer layer = s->layer;
    return overcast_set_layers(sky, &layer, 1) == OVERCAST_OK &&
           overcast_set_sun(sky, s->sun_az, s->sun_el) == OVERCAST_OK;
}

static int write_chart(const options *o, const char *renderer, int nconfig)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/chart.gp", o->out);
    FILE *g = fopen(path, "w");
    if (!g)
        return 1;
    fprintf(g, "# overcast-bench's chart: error against GPU time per scene (results.csv).\n"
               "set datafile separator ','\n"
               "set logscale xy\n"
               "set grid\n"
               "set key off\n"
               "set xlabel 'GPU ms per frame'\n"
               "set ylabel 'mean relative luminance error'\n");
    int cols = SCENES > 4 ? 4 : SCENES, rows = (SCENES + cols - 1) / cols;
    const char *terms[2][2] = {{"pngcairo size 1800,900 font ',9'", "png"},
                               {"svg size 1800,900 font ',9'", "svg"}};
    for (int t = 0; t < 2; t++) {
        fprintf(g, "set terminal %s\nset output '%s/chart.%s'\n", terms[t][0], o->out,
                terms[t][1]);
        fprintf(g, "set multiplot layout %d,%d title \"Overcast: error against time, %dx%d, "
                   "%d reference paths per pixel; %s\"\n", rows, cols, o->width, o->height,
                o->samples, renderer);
        for (int s = 0; s < SCENES; s++) {
            if (o->quick && s >= 2)
                break;
            fprintf(g,
                    "set title '%s'\n"
                    "plot '%s/results.csv' using (strcol(1) eq '%s' ? $11 : 1/0):13 with points "
                    "pt 7 ps 0.6 lc rgb '#7f7f7f', \\\n"
                    "  '%s/pareto-%s.csv' using 1:2 with lines lw 2 lc rgb '#1f77b4', \\\n"
                    "  '%s/results.csv' using (strcol(1) eq '%s' && strcol(3) eq 'preset' ? $11 "
                    ": 1/0):13:2 with labels point pt 5 ps 0.8 lc rgb '#d62728' offset 1,0.6 "
                    "left tc rgb '#d62728'\n",
                    scenes[s].name, o->out, scenes[s].name, o->out, scenes[s].name, o->out,
                    scenes[s].name);
        }
        fprintf(g, "unset multiplot\n");
    }
    fclose(g);
    (void)nconfig;
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "gnuplot '%s/chart.gp'", o->out);
    return system(cmd);
}

/* The mean luminance of a view's converged clouds under preset `quality` with the slab's
 * physics (`physics`: phase, g, sun, no sky, black ground) and its GPU ms per frame. */
static double slab_render(overcast_sky *sky, const overcast_view *v, overcast_quality quality,
                          const overcast_lighting *physics, double *gpu_ms)
{
    config c;
    memset(&c, 0, sizeof c);
    c.quality = quality;
    c.lighting = *physics;
    c.window = 0;
    overcast_truth_image blank;
    memset(&blank, 0, sizeof blank);
    blank.width = v->viewport[2];
    blank.height = v->viewport[3];
    int n = blank.width * blank.height;
    float *zero = calloc((size_t)n * 4, sizeof(float));
    float *se = calloc((size_t)n, sizeof(float));
    unsigned char *mask = malloc((size_t)n);
    memset(mask, 1, (size_t)n);
    blank.rgbt = zero;
    blank.std_error = se;
    result r;
    memset(&r, 0, sizeof r);
    run_config(sky, v, &c, &blank, mask, &r);
    float *img = malloc((size_t)n * 4 * sizeof(float));
    read_result(sky, blank.width, blank.height, img);
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += 0.2126 * img[4 * i] + 0.7152 * img[4 * i + 1] + 0.0722 * img[4 * i + 2];
    free(img);
    free(zero);
    free(se);
    free(mask);
    *gpu_ms = r.gpu_ms;
    return sum / n;
}

/* Opens o->out/name for writing, or says why not (NULL). */
static FILE *open_output(const options *o, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", o->out, name);
    FILE *f = fopen(path, "w");
    if (!f)
        fprintf(stderr, "overcast-bench: cannot write %s\n", path);
    return f;
}

/* ---- --costs: what a frame costs, against what it shows ---------------------------------- */

/* The median of n values (sorts them). */
static double median(double *v, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
            double t = v[j];
            v[j] = v[j - 1];
            v[j - 1] = t;
        }
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* GPU ms of one overcast_render_clouds (the cloud pass and the TAA), from two timestamps. */
static double timed_frame(overcast_sky *sky, const overcast_view *v, GLuint query[2])
{
    glFinish();
    glQueryCounter(query[0], GL_TIMESTAMP);
    overcast_render_clouds(sky, v);
    glQueryCounter(query[1], GL_TIMESTAMP);
    GLuint64 a = 0, b = 0;
    glGetQueryObjectui64v(query[0], GL_QUERY_RESULT, &a);
    glGetQueryObjectui64v(query[1], GL_QUERY_RESULT, &b);
    return (double)(b - a) * 1e-6;
}

/* A render mode of the cost curves: balanced with this render scale and interleave. */
typedef struct cost_mode {
    const char *name;
    double scale;
    int interleave;
} cost_mode;

static const cost_mode cost_modes[4] = {
    {"every-pixel", 1.0, 1}, {"quarter-res", 0.5, 1}, {"interleave=2", 1.0, 2},
    {"balanced", 1.0, 4}};

static void set_mode(overcast_sky *sky, const cost_mode *m)
{
    overcast_lighting in, l;
    memset(&in, 0, sizeof in);
    in.render_scale = m->scale;
    in.march_interleave = m->interleave;
    overcast_resolve_lighting(OVERCAST_QUALITY_BALANCED, &in, &l, NULL);
    overcast_set_lighting(sky, &l);
    overcast_set_temporal(sky, NULL);
    overcast_reset_history(sky);
}

/* What a frame costs: GPU ms in all, and of the cloud pass and the TAA. */
typedef struct cost {
    double ms, clouds_ms, taa_ms;
} cost;

/* The medians over `frames` frames of view v after two untimed ones (the passes from
 * overcast_get_stats, a frame behind). */
static cost frame_cost(overcast_sky *sky, const overcast_view *v, int frames)
{
    GLuint query[2];
    glGenQueries(2, query);
    overcast_render_clouds(sky, v);
    overcast_render_clouds(sky, v);
    double ms[64], clouds[64], taa[64];
    frames = frames > 64 ? 64 : frames;
    for (int k = 0; k < frames; k++) {
        ms[k] = timed_frame(sky, v, query);
        overcast_stats st;
        overcast_get_stats(sky, &st);
        clouds[k] = st.clouds_ms;
        taa[k] = st.taa_ms;
    }
    glDeleteQueries(2, query);
    cost c = {median(ms, frames), median(clouds, frames), median(taa, frames)};
    return c;
}

static void cost_row(FILE *csv, const char *curve, const char *mode, const char *label,
                     double x, int w, int h, cost c)
{
    fprintf(csv, "%s,%s,%s,%g,%d,%d,%.4f,%.4f,%.4f\n", curve, mode, label, x, w, h, c.ms,
            c.clouds_ms, c.taa_ms);
    printf("  %-10s %-13s %-22s %5dx%-4d %9.2f ms GPU (cloud pass %.2f, TAA %.2f)\n", curve,
           mode, label, w, h, c.ms, c.clouds_ms, c.taa_ms);
    fflush(csv);
}

/* The flight of the cost curves: 2000 km at 250 m/s, 10 Hz of simulated time, at 6 km over a
 * global weather grid of even statistics (a cumulus layer of coverage 0.45 from 1500 to
 * 3300 m everywhere), looking 20 deg down on it, so what the frames show changes, but not how
 * much of it there is. Every frame is prepared (the weather streams: tiles, weather map,
 * anchor); at every 5 km of the first and the last 200 km two frames are rendered and timed,
 * 80 at each end, over 40 places each. */
static int cost_flight(overcast_sky *sky, FILE *csv, double *ratio)
{
    enum { NI = 144, NJ = 73 };
    static float cover[NI * NJ];
    for (int i = 0; i < NI * NJ; i++)
        cover[i] = 0.45f;
    overcast_weather_grid g;
    memset(&g, 0, sizeof g);
    g.ni = NI;
    g.nj = NJ;
    g.lat_first_deg = 90.0;
    g.lat_last_deg = -90.0;
    g.lon_first_deg = 0.0;
    g.lon_last_deg = 357.5;
    g.layer_count = 1;
    g.layers[0].coverage = cover;
    g.layers[0].type = OVERCAST_CLOUD_CUMULUS;
    g.layers[0].role = OVERCAST_GRID_LOW;
    static float base[NI * NJ], top[NI * NJ];
    for (int i = 0; i < NI * NJ; i++) {
        base[i] = 1500.0f;
        top[i] = 3300.0f;
    }
    g.layers[0].base = base;
    g.layers[0].top = top;
    if (overcast_set_weather_grid(sky, &g) != OVERCAST_OK) {
        fprintf(stderr, "overcast-bench: --costs: weather grid: %s\n", overcast_last_error(sky));
        return 1;
    }
    set_mode(sky, &cost_modes[3]);
    const double lat0 = 47.45, lon0 = -122.31, azimuth = 100.0, speed = 250.0, dt = 0.1;
    const double length = 2.0e6, window = 2.0e5, every = 5.0e3, height = 6000.0;
    double start[80], end[80], cpu_start[4096], cpu_end[4096];
    int ns = 0, ne = 0, cs = 0, ce = 0;
    GLuint query[2];
    glGenQueries(2, query);
    double next = 0.0;
    for (long k = 0;; k++) {
        double s12 = speed * dt * (double)k;
        if (s12 > length)
            break;
        double lat, lon, azi;
        ovc_geo_geodesic_direct(lat0, lon0, azimuth, s12, &lat, &lon, &azi);
        overcast_view v = support_view_at(lat, lon, height, azi, -20.0, 160, 90, 60.0);
        v.time_s = dt * (double)k;
        overcast_set_observer(sky, lat, lon, height);
        bool in_start = s12 < window, in_end = s12 > length - window;
        if ((in_start || in_end) && s12 >= next) {
            next = s12 + every;
            double here[2];
            for (int f = 0; f < 2; f++) {
                double ms = here[f] = timed_frame(sky, &v, query);
                if (in_start && ns < 80)
                    start[ns++] = ms;
                else if (in_end && ne < 80)
                    end[ne++] = ms;
                v.time_s += 0.01;
            }
            char label[32];
            snprintf(label, sizeof label, "%.0f km", s12 * 1e-3);
            fprintf(csv, "flight,balanced,%s,%g,160,90,%.4f,,\n", label, s12 * 1e-3,
                    median(here, 2));
            continue;
        }
        double t0 = now_ms();
        overcast_prepare(sky, &v);
        double ms = now_ms() - t0;
        if (in_start && cs < 4096)
            cpu_start[cs++] = ms;
        else if (in_end && ce < 4096)
            cpu_end[ce++] = ms;
    }
    glDeleteQueries(2, query);
    double a = median(start, ns), b = median(end, ne);
    double ca = median(cpu_start, cs), cb = median(cpu_end, ce);
    *ratio = b / a;
    fprintf(csv, "flight-median,balanced,first 200 km,100,160,90,%.4f,,\n", a);
    fprintf(csv, "flight-median,balanced,last 200 km,1900,160,90,%.4f,,\n", b);
    printf("  flight     2000 km at 250 m/s over even weather: GPU ms per frame, median of %d "
           "frames over the first 200 km %.3f, of %d over the last %.3f: end/start %.3f; CPU "
           "ms per prepared frame (weather streaming) %.4f and %.4f (%.3f)\n", ns, a, ne, b,
           b / a, ca, cb, cb / ca);
    overcast_set_weather_grid(sky, NULL);
    return 0;
}

/* --costs: costs.csv (GPU ms per frame, cloud pass and TAA, by curve), memory.csv (balanced at
 * 1920x1080 by resource), costs.gp and its chart. */
static int run_costs(overcast_sky *sky, const options *o)
{
    FILE *csv = open_output(o, "costs.csv");
    if (!csv)
        return 1;
    fprintf(csv, "curve,mode,label,x,width,height,gpu_ms,clouds_ms,taa_ms\n");
    const scene *noon = &scenes[0];
    overcast_layer layer = noon->layer;
    overcast_set_layers(sky, &layer, 1);
    overcast_set_sun(sky, noon->sun_az, noon->sun_el);
    const int frames = 8;
    /* Resolution: 160x90 to 1280x720 in every mode (under balanced's texel cap). */
    const int sizes[4][2] = {{160, 90}, {320, 180}, {640, 360}, {1280, 720}};
    double at[4][4];
    for (int m = 0; m < 4; m++)
        for (int i = 0; i < 4; i++) {
            overcast_view v = view_of(noon, sizes[i][0], sizes[i][1]);
            set_mode(sky, &cost_modes[m]);
            cost c = frame_cost(sky, &v, frames);
            at[m][i] = c.ms;
            char label[32];
            snprintf(label, sizeof label, "%dx%d", sizes[i][0], sizes[i][1]);
            cost_row(csv, "resolution", cost_modes[m].name, label,
                     (double)sizes[i][0] * sizes[i][1], sizes[i][0], sizes[i][1], c);
        }
    /* Coverage 0 to 1 at 320x180, every mode: the clear sky against the overcast one. */
    const double covers[6] = {0.0, 0.1, 0.25, 0.5, 0.75, 1.0};
    double clear[4], overcast[4];
    for (int m = 0; m < 4; m++)
        for (int i = 0; i < 6; i++) {
            overcast_layer at_cover = noon->layer;
            at_cover.coverage = covers[i];
            overcast_set_layers(sky, &at_cover, 1);
            overcast_view v = view_of(noon, 320, 180);
            set_mode(sky, &cost_modes[m]);
            cost c = frame_cost(sky, &v, frames);
            if (i == 0)
                clear[m] = c.ms;
            if (i == 5)
                overcast[m] = c.ms;
            char label[32];
            snprintf(label, sizeof label, "coverage %.2f", covers[i]);
            cost_row(csv, "coverage", cost_modes[m].name, label, covers[i], 320, 180, c);
        }
    overcast_set_layers(sky, &layer, 1);
    /* Observer altitude at the horizon, and the view up, level and down at two heights, in
     * balanced. */
    const double alts[7] = {100.0, 1000.0, 2000.0, 3500.0, 5000.0, 10000.0, 15000.0};
    for (int i = 0; i < 7; i++) {
        overcast_view v = support_view_at(noon->lat, noon->lon, alts[i], noon->heading, 0.0, 320,
                                          180, 60.0);
        set_mode(sky, &cost_modes[3]);
        char label[32];
        snprintf(label, sizeof label, "%.0f m level", alts[i]);
        cost_row(csv, "altitude", "balanced", label, alts[i], 320, 180,
                 frame_cost(sky, &v, frames));
    }
    const double pitches[3] = {60.0, 0.0, -60.0};
    const char *looks[3] = {"up", "horizon", "down"};
    const double heights[2] = {100.0, 5000.0};
    for (int h = 0; h < 2; h++)
        for (int i = 0; i < 3; i++) {
            overcast_view v = support_view_at(noon->lat, noon->lon, heights[h], noon->heading,
                                              pitches[i], 320, 180, 60.0);
            set_mode(sky, &cost_modes[3]);
            char label[32];
            snprintf(label, sizeof label, "%s from %.0f m", looks[i], heights[h]);
            cost_row(csv, "view", "balanced", label, pitches[i], 320, 180,
                     frame_cost(sky, &v, frames));
        }
    /* Distance flown. */
    double flight_ratio = 0.0;
    int status = cost_flight(sky, csv, &flight_ratio);
    overcast_set_layers(sky, &layer, 1);
    fclose(csv);

    /* Memory of balanced (and low) at 1920x1080, by resource. */
    FILE *mem = open_output(o, "memory.csv");
    if (!mem)
        return 1;
    fprintf(mem, "preset,width,height,noise,maps,weather_map,taa_window,cloud_textures,other,"
                 "total\n");
    const overcast_quality presets[2] = {OVERCAST_QUALITY_BALANCED, OVERCAST_QUALITY_LOW};
    const char *names[2] = {"balanced", "low"};
    double balanced_mb = 0.0;
    for (int p = 0; p < 2; p++) {
        overcast_lighting l;
        overcast_resolve_lighting(presets[p], NULL, &l, NULL);
        overcast_set_lighting(sky, &l);
        overcast_set_temporal(sky, NULL);
        overcast_view v = view_of(noon, 1920, 1080);
        overcast_render_clouds(sky, &v);
        overcast_memory m;
        overcast_get_memory(sky, &m);
        const double mb = 1.0 / (1024.0 * 1024.0);
        fprintf(mem, "%s,1920,1080,%zu,%zu,%zu,%zu,%zu,%zu,%zu\n", names[p], m.noise_bytes,
                m.maps_bytes, m.weather_map_bytes, m.taa_window_bytes, m.cloud_textures_bytes,
                m.other_bytes, m.total_bytes);
        printf("  memory %-8s at 1920x1080: noise %.2f MB, maps %.2f, weather map %.2f, TAA "
               "window %.2f, cloud textures %.2f, other %.2f: total %.2f MB\n", names[p],
               (double)m.noise_bytes * mb, (double)m.maps_bytes * mb,
               (double)m.weather_map_bytes * mb, (double)m.taa_window_bytes * mb,
               (double)m.cloud_textures_bytes * mb, (double)m.other_bytes * mb,
               (double)m.total_bytes * mb);
        if (p == 0)
            balanced_mb = (double)m.total_bytes * mb;
    }
    fclose(mem);

    printf("summary (ratios within this run):\n");
    printf("  balanced / every-pixel at 320x180: %.3f (quarter-res %.3f, interleave=2 %.3f)\n",
           at[3][1] / at[0][1], at[1][1] / at[0][1], at[2][1] / at[0][1]);
    for (int m = 0; m < 4; m++)
        printf("  %-13s 4x the pixels: 160x90 -> 320x180 %.2fx, -> 640x360 %.2fx, -> 1280x720 "
               "%.2fx; clear / overcast %.3f\n", cost_modes[m].name, at[m][1] / at[m][0],
               at[m][2] / at[m][1], at[m][3] / at[m][2], clear[m] / overcast[m]);
    printf("  flight end / start (GPU, median): %.3f\n", flight_ratio);
    printf("  balanced GPU memory at 1920x1080: %.1f MB\n", balanced_mb);

    FILE *g = open_output(o, "costs.gp");
    if (!g)
        return 1;
    fprintf(g, "# overcast-bench --costs: GPU ms per frame against resolution and coverage "
               "(costs.csv).\n"
               "set datafile separator ','\nset grid\nset key top left\n"
               "set terminal pngcairo size 1400,500 font ',9'\nset output '%s/costs.png'\n"
               "set multiplot layout 1,2\n"
               "set logscale xy\nset xlabel 'pixels'\nset ylabel 'GPU ms per frame'\n"
               "set title 'resolution (cumulus, noon)'\n"
               "plot for [m in 'every-pixel quarter-res interleave=2 balanced'] '%s/costs.csv' "
               "using (strcol(1) eq 'resolution' && strcol(2) eq m ? $4 : 1/0):7 with "
               "linespoints title m\n"
               "unset logscale x\nset xlabel 'coverage'\n"
               "set title 'coverage, 320x180'\n"
               "plot for [m in 'every-pixel quarter-res interleave=2 balanced'] '%s/costs.csv' "
               "using (strcol(1) eq 'coverage' && strcol(2) eq m ? $4 : 1/0):7 with "
               "linespoints title m\n"
               "unset multiplot\n", o->out, o->out, o->out);
    fclose(g);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "gnuplot '%s/costs.gp'", o->out);
    if (system(cmd) != 0)
        status = 1;
    printf("overcast-bench: wrote %s/costs.csv, memory.csv, costs.png\n", o->out);
    return status;
}

/* A tracer value of an earlier slabs.csv (--reference): case i's mean, error and cut count. */
typedef struct slab_reference {
    double mean, se;
    long cut;
} slab_reference;

static int read_slab_reference(const char *path, slab_reference *ref, int count)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "overcast-bench: --reference %s: cannot read it\n", path);
        return 1;
    }
    char line[1024];
    int n = 0;
    if (!fgets(line, sizeof line, f) || strncmp(line, "tau,g,view,reference,", 21) != 0) {
        fprintf(stderr, "overcast-bench: --reference %s: not a slabs.csv\n", path);
        fclose(f);
        return 1;
    }
    while (n < count && fgets(line, sizeof line, f)) {
        char *c = line;
        for (int comma = 0; comma < 3 && c; comma++) /* past tau, g and the view */
            c = strchr(c, ',') ? strchr(c, ',') + 1 : NULL;
        if (!c || sscanf(c, "%lf,%lf,%ld", &ref[n].mean, &ref[n].se, &ref[n].cut) != 3 ||
            !(ref[n].mean > 0.0)) {
            fprintf(stderr, "overcast-bench: --reference %s: line %d unreadable\n", path, n + 2);
            fclose(f);
            return 1;
        }
        n++;
    }
    fclose(f);
    if (n != count) {
        fprintf(stderr, "overcast-bench: --reference %s: %d cases, expected %d\n", path, n,
                count);
        return 1;
    }
    return 0;
}

/* tests/test_truth_slab.c's slab below the camera: 1000 m at 1500 m, albedo 1, sun of
 * irradiance 1 at 45 deg, no sky light, a black ground; each preset's luminance over an 8x8
 * view of 1 deg against the tracer's (256 paths per pixel), and `balanced` under each
 * multiple-scattering model (octaves: the seed's, today's before the two-stream). */
static int run_slabs(overcast_sky *sky, const options *o)
{
    enum { CASES = 24, RENDERS = 6 };
    slab_reference given[CASES];
    if (o->reference && read_slab_reference(o->reference, given, CASES) != 0)
        return 1;
    FILE *csv = open_output(o, "slabs.csv");
    if (!csv)
        return 1;
    fprintf(csv, "tau,g,view,reference,reference_se,paths_cut,low,balanced,high,seed,"
                 "balanced_octaves,balanced_two_stream,low_ms,balanced_ms,high_ms,seed_ms,"
                 "balanced_octaves_ms,balanced_two_stream_ms\n");
    const double taus[4] = {2.0, 10.0, 25.0, 50.0}, gs[2] = {0.0, 0.85};
    const struct {
        const char *name;
        double pitch, az;
    } views[3] = {{"zenith", 90.0, 0.0}, {"30 up toward the sun", 30.0, 0.0},
                  {"30 up away from the sun", 30.0, 180.0}};
    const overcast_quality quality[RENDERS] = {
        OVERCAST_QUALITY_LOW,  OVERCAST_QUALITY_BALANCED, OVERCAST_QUALITY_HIGH,
        OVERCAST_QUALITY_SEED, OVERCAST_QUALITY_BALANCED, OVERCAST_QUALITY_BALANCED};
    const overcast_multiple_scattering model[RENDERS] = {
        OVERCAST_MS_DEFAULT, OVERCAST_MS_DEFAULT, OVERCAST_MS_DEFAULT,
        OVERCAST_MS_DEFAULT, OVERCAST_MS_OCTAVES, OVERCAST_MS_TWO_STREAM};
    int status = 0, index = 0;
    printf("slab (1000 m, albedo 1, sun 45 deg, no sky, black ground): preset / tracer\n");
    printf("%-5s %-5s %-24s %-18s %7s %9s %7s %7s %8s %8s\n", "tau", "g", "view", "tracer",
           "low", "balanced", "high", "seed", "octaves", "2-stream");
    for (int t = 0; t < 4; t++)
        for (int k = 0; k < 2; k++) {
            overcast_layer slab = {OVERCAST_CLOUD_STRATUS, 1.0, 1500.0, 1000.0, 0.0, 0.0,
                                   taus[t] / 1000.0, 1.0, OVERCAST_LAYER_GIVEN_ALBEDO};
            overcast_lighting physics;
            memset(&physics, 0, sizeof physics);
            physics.phase = gs[k] == 0.0 ? OVERCAST_PHASE_ISOTROPIC : OVERCAST_PHASE_HG;
            physics.g = gs[k];
            for (int c = 0; c < 3; c++)
                physics.sun_irradiance[c] = 1.0;
            physics.given = OVERCAST_LIGHTING_GIVEN_G | OVERCAST_LIGHTING_GIVEN_SUN_IRRADIANCE |
                            OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY |
                            OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO;
            if (overcast_set_layers(sky, &slab, 1) != OVERCAST_OK ||
                overcast_set_sun(sky, 180.0, 45.0) != OVERCAST_OK) {
                fprintf(stderr, "overcast-bench: slab: %s\n", overcast_last_error(sky));
                fclose(csv);
                return 1;
            }
            for (int v = 0; v < 3; v++, index++) {
                overcast_view view = support_view_at(47.0, 8.0, 2.0, 180.0 + views[v].az,
                                                     views[v].pitch, 8, 8, 1.0);
                double mean = 0.0, se = 0.0;
                long cut = 0;
                if (o->reference) {
                    mean = given[index].mean;
                    se = given[index].se;
                    cut = given[index].cut;
                } else {
                    overcast_set_lighting(sky, &physics); /* the tracer: this physics */
                    overcast_truth_image ref;
                    if (overcast_truth_render(sky, &view, o->samples, 11u + (uint32_t)v, &ref) !=
                        OVERCAST_OK) {
                        fprintf(stderr, "overcast-bench: slab reference: %s\n",
                                overcast_last_error(sky));
                        status = 1;
                        continue;
                    }
                    double var = 0.0;
                    int n = ref.width * ref.height;
                    for (int i = 0; i < n; i++) {
                        const float *p = ref.rgbt + 4 * i;
                        mean += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
                        var += (double)ref.std_error[i] * ref.std_error[i];
                    }
                    mean /= n;
                    se = sqrt(var) / n;
                    cut = ref.paths_cut;
                    overcast_truth_release(sky, &ref);
                }
                if (cut > 0)
                    status = 1;
                double got[RENDERS], ms[RENDERS];
                for (int q = 0; q < RENDERS; q++) {
                    overcast_lighting l = physics;
                    l.multiple_scattering = model[q];
                    got[q] = slab_render(sky, &view, quality[q], &l, &ms[q]) / mean;
                }
                printf("%-5.0f %-5.2f %-24s %.5f +- %.5f %7.3f %9.3f %7.3f %7.3f %8.3f %8.3f\n",
                       taus[t], gs[k], views[v].name, mean, se, got[0], got[1], got[2], got[3],
                       got[4], got[5]);
                fprintf(csv, "%.0f,%.2f,%s,%.6f,%.6f,%ld", taus[t], gs[k], views[v].name, mean,
                        se, cut);
                for (int q = 0; q < RENDERS; q++)
                    fprintf(csv, ",%.4f", got[q]);
                for (int q = 0; q < RENDERS; q++)
                    fprintf(csv, ",%.3f", ms[q]);
                fputc('\n', csv);
            }
        }
    fclose(csv);
    printf("overcast-bench: wrote %s/slabs.csv\n", o->out);
    return status;
}

/* --reference-cache: a scene's traced reference kept between runs, so that a change to the
 * renderer alone is charted in minutes. The file names the scene, size and paths; it knows
 * nothing of the tracer's code or the scene's definition: empty the folder when either
 * changes. Images read from it are the bench's own memory (cached = true). */
static void cache_path(char *path, size_t size, const char *dir, const char *name, int w,
                       int h, int samples)
{
    snprintf(path, size, "%s/%s-%dx%d-%d.ref", dir, name, w, h, samples);
}

static bool cache_read(const char *dir, const char *name, int w, int h, int samples,
                       overcast_truth_image *out)
{
    char path[1024];
    cache_path(path, sizeof path, dir, name, w, h, samples);
    FILE *f = fopen(path, "rb");
    if (!f)
        return false;
    char magic[8];
    int dims[3];
    long counts[2];
    size_t n = (size_t)w * (size_t)h;
    memset(out, 0, sizeof *out);
    bool ok = fread(magic, 1, 8, f) == 8 && memcmp(magic, "OVCREF1", 8) == 0 &&
              fread(dims, sizeof dims, 1, f) == 1 && dims[0] == w && dims[1] == h &&
              dims[2] == samples && fread(counts, sizeof counts, 1, f) == 1;
    if (ok) {
        out->rgbt = malloc(n * 4 * sizeof(float));
        out->std_error = malloc(n * sizeof(float));
        ok = out->rgbt && out->std_error && fread(out->rgbt, sizeof(float), n * 4, f) == n * 4 &&
             fread(out->std_error, sizeof(float), n, f) == n;
    }
    fclose(f);
    if (!ok) {
        free(out->rgbt);
        free(out->std_error);
        memset(out, 0, sizeof *out);
        fprintf(stderr, "overcast-bench: %s is no reference of this size: tracing again\n", path);
        return false;
    }
    out->width = w;
    out->height = h;
    out->samples = samples;
    out->paths_cut = counts[0];
    out->dispatches = counts[1];
    return true;
}

static void cache_write(const char *dir, const char *name, const overcast_truth_image *img)
{
    char path[1024];
    cache_path(path, sizeof path, dir, name, img->width, img->height, img->samples);
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "overcast-bench: cannot write %s\n", path);
        return;
    }
    int dims[3] = {img->width, img->height, img->samples};
    long counts[2] = {img->paths_cut, img->dispatches};
    size_t n = (size_t)img->width * (size_t)img->height;
    bool ok = fwrite("OVCREF1", 1, 8, f) == 8 && fwrite(dims, sizeof dims, 1, f) == 1 &&
              fwrite(counts, sizeof counts, 1, f) == 1 &&
              fwrite(img->rgbt, sizeof(float), n * 4, f) == n * 4 &&
              fwrite(img->std_error, sizeof(float), n, f) == n;
    if (fclose(f) != 0 || !ok) {
        fprintf(stderr, "overcast-bench: writing %s failed\n", path);
        remove(path);
    }
}

/* A reference: from --reference-cache where it holds one of this name, size and paths, else
 * traced (paths ended after max_order events, 0 for the truth) and kept there. *cached says
 * whose memory it is, for reference_release. */
static overcast_status reference_get(overcast_sky *sky, const overcast_view *v, const options *o,
                                     const char *name, int max_order, uint32_t seed,
                                     overcast_truth_image *ref, bool *cached)
{
    *cached = o->cache && cache_read(o->cache, name, v->viewport[2], v->viewport[3], o->samples,
                                     ref);
    if (*cached)
        return OVERCAST_OK;
    overcast_status s = overcast_truth_render_orders(sky, v, o->samples, seed, max_order, ref);
    if (s == OVERCAST_OK && o->cache)
        cache_write(o->cache, name, ref);
    return s;
}

static void reference_release(overcast_sky *sky, overcast_truth_image *ref, bool cached)
{
    if (cached) {
        free(ref->rgbt);
        free(ref->std_error);
    } else {
        overcast_truth_release(sky, ref);
    }
}

/* --decompose: where each scene's error is. The light is linear in its sources, so the
 * reference and the renderer are each traced or drawn four times per scene, with the scene's
 * own lighting and with parts of it switched off:
 *   full                    sun, sky and ground as the scene has them
 *   sun                     sun alone (no sky light, a black ground)
 *   single                  sun alone, single scattering only (the tracer's paths end after
 *                           one event, overcast_truth_render_orders; the renderer's octave
 *                           sum with one octave is exactly its single scattering)
 *   sky                     sky alone (no sun, a black ground)
 * all with HG 0.85 in place of the scenes' Jendersie-d'Eon phase: the tracer delta-scales
 * that one's narrow lobe, so its "single scattering" would hold the lobe's forward orders;
 * HG it traces exactly. Components: single scattering, multiple = sun - single, sky, and
 * ground = full - sun
 * - sky (light reflected by the ground, from sun and sky). Each is a mean luminance over the
 * image (the sun's cone included: decompose.csv's numbers are sums, not the chart's
 * masked errors). Rows: scene, component, reference, its standard error, the reference's
 * share of the full light, and balanced (the preset's model) and octaves (the seed's model
 * with balanced's march) over the reference. */
typedef struct light_variant {
    const char *name;
    bool sun, sky, ground;
    int max_order;
} light_variant;

/* The mean luminance of a traced variant (kept in --reference-cache as "<scene>-<variant>"). */
static double truth_mean(overcast_sky *sky, const overcast_view *v, const options *o,
                         const char *name, int max_order, double *se, bool *ok)
{
    overcast_truth_image ref;
    bool cached;
    if (reference_get(sky, v, o, name, max_order, 5u, &ref, &cached) != OVERCAST_OK) {
        fprintf(stderr, "overcast-bench: decompose reference: %s\n", overcast_last_error(sky));
        *ok = false;
        return 0.0;
    }
    int n = ref.width * ref.height;
    double mean = 0.0, var = 0.0;
    for (int i = 0; i < n; i++) {
        mean += luminance(ref.rgbt + 4 * i) / n;
        var += (double)ref.std_error[i] * ref.std_error[i];
    }
    if (ref.paths_cut > 0)
        *ok = false;
    *se = sqrt(var) / n;
    reference_release(sky, &ref, cached);
    return mean;
}

static int run_decompose(overcast_sky *sky, const options *o)
{
    FILE *csv = open_output(o, "decompose.csv");
    if (!csv)
        return 1;
    fprintf(csv, "scene,component,reference,reference_se,share,balanced,octaves\n");
    const light_variant variants[4] = {{"full", true, true, true, 0},
                                       {"sun", true, false, false, 0},
                                       {"single", true, false, false, 1},
                                       {"sky", false, true, false, 0}};
    int status = 0;
    printf("decompose (%dx%d, %d paths): component: reference share; balanced, octaves / "
           "reference\n", o->width, o->height, o->samples);
    for (int s = 0; s < SCENES; s++) {
        const scene *sc = &scenes[s];
        if (o->only && strcmp(o->only, sc->name) != 0)
            continue;
        overcast_view v = view_of(sc, o->width, o->height);
        if (!setup_scene(sky, sc)) {
            fprintf(stderr, "overcast-bench: scene %s: %s\n", sc->name, overcast_last_error(sky));
            status = 1;
            continue;
        }
        double ref[4], se[4], bal[4], oct[4];
        bool ok = true;
        for (int k = 0; k < 4; k++) {
            overcast_lighting l;
            overcast_lighting hg;
            memset(&hg, 0, sizeof hg);
            hg.phase = OVERCAST_PHASE_HG;
            hg.g = 0.85;
            overcast_resolve_lighting(OVERCAST_QUALITY_BALANCED, &hg, &l, NULL);
            if (!variants[k].sun)
                l.sun_irradiance[0] = l.sun_irradiance[1] = l.sun_irradiance[2] = 0.0;
            if (!variants[k].sky)
                l.ambient_sky[0] = l.ambient_sky[1] = l.ambient_sky[2] = 0.0;
            if (!variants[k].ground)
                l.ground_albedo = 0.0;
            overcast_set_lighting(sky, &l);
            char name[128];
            snprintf(name, sizeof name, "%s-decompose-%s", sc->name, variants[k].name);
            ref[k] = truth_mean(sky, &v, o, name, variants[k].max_order, &se[k], &ok);
            /* The renderer: balanced's own march, its model and the seed's octaves; single
             * scattering is the octave sum's first octave. */
            overcast_lighting r = l;
            double ms;
            if (variants[k].max_order == 1) {
                r.multiple_scattering = OVERCAST_MS_OCTAVES;
                r.octaves = 1;
                bal[k] = oct[k] = slab_render(sky, &v, OVERCAST_QUALITY_BALANCED, &r, &ms);
            } else {
                bal[k] = slab_render(sky, &v, OVERCAST_QUALITY_BALANCED, &r, &ms);
                r.multiple_scattering = OVERCAST_MS_OCTAVES;
                oct[k] = slab_render(sky, &v, OVERCAST_QUALITY_BALANCED, &r, &ms);
            }
        }
        if (!ok)
            status = 1;
        /* single, multiple, sky, ground */
        const char *names[4] = {"single", "multiple", "sky", "ground"};
        double parts[3][4] = {
            {ref[2], ref[1] - ref[2], ref[3], ref[0] - ref[1] - ref[3]},
            {bal[2], bal[1] - bal[2], bal[3], bal[0] - bal[1] - bal[3]},
            {oct[2], oct[1] - oct[2], oct[3], oct[0] - oct[1] - oct[3]}};
        double part_se[4] = {se[2], sqrt(se[1] * se[1] + se[2] * se[2]), se[3],
                             sqrt(se[0] * se[0] + se[1] * se[1] + se[3] * se[3])};
        printf("%s (full: reference %.5f +- %.5f, balanced %.3f, octaves %.3f of it)\n",
               sc->name, ref[0], se[0], bal[0] / ref[0], oct[0] / ref[0]);
        fprintf(csv, "%s,full,%.6f,%.6f,1.000,%.4f,%.4f\n", sc->name, ref[0], se[0],
                bal[0] / ref[0], oct[0] / ref[0]);
        for (int c = 0; c < 4; c++) {
            double r0 = parts[0][c];
            double share = ref[0] > 0.0 ? r0 / ref[0] : 0.0;
            double rb = fabs(r0) > 1e-12 ? parts[1][c] / r0 : 0.0;
            double ro = fabs(r0) > 1e-12 ? parts[2][c] / r0 : 0.0;
            printf("  %-9s reference %.5f +- %.5f (%5.1f %%)  balanced %7.3f  octaves %7.3f\n",
                   names[c], r0, part_se[c], 100.0 * share, rb, ro);
            fprintf(csv, "%s,%s,%.6f,%.6f,%.4f,%.4f,%.4f\n", sc->name, names[c], r0, part_se[c],
                    share, rb, ro);
        }
        fflush(csv);
    }
    fclose(csv);
    printf("overcast-bench: wrote %s/decompose.csv\n", o->out);
    return status;
}

static int usage(void)
{
    fputs("usage: overcast-bench [--quick] [--stability] [--slabs] [--decompose] [--costs]\n"
          "       [--out DIR]\n"
          "       [--size WxH] [--samples N] [--reference CSV] [--reference-cache DIR]\n"
          "       [--scene NAME] [--help]\n"
          "  --quick       two scenes, the presets, 32x18, 16 paths: seconds (the test suite)\n"
          "  --stability   the stress scenes with the balanced preset (stability.csv); with\n"
          "                --quick all of them at 32x18, 16 paths\n"
          "  --slabs       the uniform slabs (tau 2-50, isotropic and HG 0.85, three views):\n"
          "                each preset's radiance against the tracer's (slabs.csv)\n"
          "  --reference CSV  with --slabs: the tracer's values from an earlier slabs.csv\n"
          "                (same cases) instead of tracing them again\n"
          "  --reference-cache DIR  keep each scene's traced reference in DIR and reuse it\n"
          "                (same size and paths); empty DIR when the tracer or a scene changes\n"
          "  --scene NAME  that scene alone (results.csv then holds it alone; no chart)\n"
          "  --decompose   each scene's light split into single and multiple scattering, sky\n"
          "                and ground, reference against renderer (decompose.csv)\n"
          "  --costs       GPU time per frame of balanced against resolution, coverage,\n"
          "                altitude, view, render mode and 2000 km flown (costs.csv,\n"
          "                costs.png), and its GPU memory at 1920x1080 (memory.csv)\n"
          "  --out DIR     where results.csv, chart.png, chart.svg go (default bench-results)\n"
          "  --size WxH    image size (default 64x36)\n"
          "  --samples N   reference paths per pixel (default 256)\n", stderr);
    return 2;
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0); /* progress lines as they come, also into a log */
    options o = {"bench-results", 64, 36, 256, false, false, false, false, false, NULL, NULL, NULL};
    static const struct option long_options[] = {
        {"quick", no_argument, NULL, 'q'},    {"stability", no_argument, NULL, 's'},
        {"slabs", no_argument, NULL, 'b'},   {"reference", required_argument, NULL, 'r'},
        {"reference-cache", required_argument, NULL, 'c'},
        {"scene", required_argument, NULL, 'e'},
        {"decompose", no_argument, NULL, 'd'}, {"costs", no_argument, NULL, 'C'},
        {"out", required_argument, NULL, 'o'}, {"size", required_argument, NULL, 'z'},
        {"samples", required_argument, NULL, 'n'}, {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    opterr = 0;
    bool size_set = false, samples_set = false;
    for (int c; (c = getopt_long(argc, argv, "h", long_options, NULL)) != -1;) {
        char tail = 0;
        switch (c) {
        case 'q': o.quick = true; break;
        case 's': o.stability = true; break;
        case 'b': o.slabs = true; break;
        case 'r': o.reference = optarg; break;
        case 'c': o.cache = optarg; break;
        case 'e': o.only = optarg; break;
        case 'd': o.decompose = true; break;
        case 'C': o.costs = true; break;
        case 'o': o.out = optarg; break;
        case 'z':
            if (sscanf(optarg, "%dx%d%c", &o.width, &o.height, &tail) != 2 || o.width < 4 ||
                o.height < 4 || o.width > 4096 || o.height > 4096) {
                fprintf(stderr, "overcast-bench: --size \"%s\": expected WxH, 4..4096\n", optarg);
                return 2;
            }
            size_set = true;
            break;
        case 'n': {
            char *end = NULL;
            long n = strtol(optarg, &end, 10);
            if (end == optarg || *end || n < 1 || n > 65536) {
                fprintf(stderr, "overcast-bench: --samples \"%s\": expected 1..65536\n", optarg);
                return 2;
            }
            o.samples = (int)n;
            samples_set = true;
            break;
        }
        case 'h': usage(); return 0;
        default: return usage();
        }
    }
    if (optind < argc)
        return usage();
    /* --quick's own size and paths, unless given. */
    if (o.quick && !size_set) {
        o.width = 32;
        o.height = 18;
    }
    if (o.quick && !samples_set)
        o.samples = 16;
    if (o.cache && mkdir(o.cache, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "overcast-bench: cannot create %s: %s\n", o.cache, strerror(errno));
        return 1;
    }
    if (mkdir(o.out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "overcast-bench: cannot create %s: %s\n", o.out, strerror(errno));
        return 1;
    }
    char err[512] = "";
    hgl_context *ctx = hgl_create(HGL_GL_CORE, 4, 3, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "overcast-bench: no OpenGL 4.3 context: %s\n", err);
        return 1;
    }
    char renderer[256];
    snprintf(renderer, sizeof renderer, "%s, %s", hgl_renderer(ctx), hgl_version(ctx));
    for (char *p = renderer; *p; p++)
        if (*p == '\'' || *p == '"' || *p == ',')
            *p = *p == ',' ? ';' : ' ';
    printf("overcast-bench: %s\n", renderer);
    overcast_desc d;
    memset(&d, 0, sizeof d);
    d.seed = 7;
    overcast_sky *sky = NULL;
    if (overcast_create(&d, &sky) != OVERCAST_OK) {
        fprintf(stderr, "overcast-bench: overcast_create failed\n");
        hgl_destroy(ctx);
        return 1;
    }
    if (o.slabs || o.decompose || o.costs) {
        int status = o.slabs ? run_slabs(sky, &o) : o.decompose ? run_decompose(sky, &o)
                                                                : run_costs(sky, &o);
        overcast_destroy(sky);
        hgl_destroy(ctx);
        return status;
    }
    config configs[40];
    int nconfig = o.stability ? 1 : make_configs(configs, o.quick);
    if (o.stability) {
        memset(&configs[0], 0, sizeof configs[0]);
        snprintf(configs[0].name, sizeof configs[0].name, "balanced");
        configs[0].knob = "preset";
        configs[0].quality = OVERCAST_QUALITY_BALANCED;
        configs[0].window = 0;
    }
    const scene *list = o.stability ? stress : scenes;
    int nscene = o.stability ? STRESS : SCENES;
    if (o.quick && !o.stability)
        nscene = 2;
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.csv", o.out, o.stability ? "stability" : "results");
    FILE *csv = fopen(path, "w");
    if (!csv) {
        fprintf(stderr, "overcast-bench: cannot write %s\n", path);
        return 1;
    }
    fprintf(csv, "scene,config,knob,steps,light_steps,octaves,phase,taa_window,render_scale,"
                 "reference_paths,gpu_ms,wall_ms,rel_lum_error,transmittance_error,log_rmse,"
                 "reference_noise,invalid,pareto,lum_ratio,march_interleave,window_frames\n");
    int status = 0;
    bool found = !o.only;
    for (int s = 0; s < nscene; s++) {
        const scene *sc = &list[s];
        if (o.only && strcmp(o.only, sc->name) != 0)
            continue;
        found = true;
        overcast_view v = view_of(sc, o.width, o.height);
        if (!setup_scene(sky, sc)) {
            fprintf(stderr, "overcast-bench: scene %s: %s\n", sc->name, overcast_last_error(sky));
            status = 1;
            continue;
        }
        if (strcmp(sc->name, "far-from-anchor") == 0) {
            /* Anchor at the start, the camera 9.9 km away (re-centring happens at 10 km). */
            overcast_prepare(sky, &v);
            v.latitude_deg += 9900.0 / 111200.0;
        }
        /* The reference: the scene's own physics (BALANCED's phase, sun and ambient). */
        overcast_set_lighting(sky, NULL);
        double t0 = now_ms();
        overcast_truth_image ref;
        bool cached;
        if (reference_get(sky, &v, &o, sc->name, 0, 1u, &ref, &cached) != OVERCAST_OK) {
            fprintf(stderr, "overcast-bench: reference %s: %s\n", sc->name,
                    overcast_last_error(sky));
            status = 1;
            continue;
        }
        int ref_invalid = 0;
        for (int i = 0; i < ref.width * ref.height * 4; i++)
            ref_invalid += !isfinite(ref.rgbt[i]);
        printf("%s: reference %d paths per pixel %s %.1f s (%ld dispatches, %ld paths cut)%s\n",
               sc->name, o.samples, cached ? "from the cache in" : "in",
               (now_ms() - t0) * 1e-3, ref.dispatches, ref.paths_cut,
               ref_invalid ? " (INVALID VALUES)" : "");
        if (ref.paths_cut > 0)
            status = 1; /* a reference with cut paths is biased dark: the run fails */
        unsigned char *mask = malloc((size_t)o.width * (size_t)o.height);
        int kept = sun_mask(sky, &v, mask);
        if (kept < o.width * o.height)
            printf("  (%d pixels within %.0f deg of the sun left out)\n", o.width * o.height - kept,
                   OVC_SUN_CONE_DEG);
        result r[40];
        for (int c = 0; c < nconfig; c++)
            run_config(sky, &v, &configs[c], &ref, mask, &r[c]);
        free(mask);
        mark_pareto(r, nconfig);
        snprintf(path, sizeof path, "%s/pareto-%s.csv", o.out, sc->name);
        FILE *front = o.stability ? NULL : fopen(path, "w");
        /* The front, in time order, for the chart's line. */
        bool written[40] = {false};
        for (int pass = 0; front && pass < nconfig; pass++) {
            int best = -1;
            for (int c = 0; c < nconfig; c++)
                if (r[c].pareto && !written[c] && (best < 0 || r[c].gpu_ms < r[best].gpu_ms))
                    best = c;
            if (best < 0)
                break;
            fprintf(front, "%.4f,%.6f\n", r[best].gpu_ms, r[best].rel_error);
            written[best] = true;
        }
        if (front)
            fclose(front);
        for (int c = 0; c < nconfig; c++) {
            bool on_front = r[c].pareto;
            overcast_lighting l;
            overcast_resolve_lighting(configs[c].quality, &configs[c].lighting, &l, NULL);
            int frames = window_frames(configs[c].window, l.march_interleave);
            fprintf(csv, "%s,%s,%s,%d,%d,%d,%d,%d,%.2f,%d,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%d,%d,"
                         "%.4f,%d,%d\n",
                    sc->name, configs[c].name, configs[c].knob, l.steps, l.light_steps,
                    l.octaves, (int)l.phase, frames, l.render_scale, o.samples,
                    r[c].gpu_ms, r[c].wall_ms, r[c].rel_error, r[c].t_error, r[c].log_rmse,
                    r[c].noise, r[c].invalid + ref_invalid, on_front ? 1 : 0, r[c].lum_ratio,
                    l.march_interleave, frames);
            printf("  %-20s %8.2f ms GPU %8.2f ms wall  error %.4f (reference noise %.4f)  "
                   "T %.4f  log %.3f  L/L_ref %.3f%s%s\n", configs[c].name, r[c].gpu_ms,
                   r[c].wall_ms, r[c].rel_error, r[c].noise, r[c].t_error, r[c].log_rmse,
                   r[c].lum_ratio,
                   on_front ? "  [front]" : "", r[c].invalid ? "  INVALID" : "");
            if (r[c].invalid || ref_invalid)
                status = 1;
        }
        reference_release(sky, &ref, cached);
        fflush(csv);
    }
    fclose(csv);
    overcast_destroy(sky);
    hgl_destroy(ctx);
    if (!found) {
        fprintf(stderr, "overcast-bench: --scene %s: no such scene\n", o.only);
        return 2;
    }
    if (!o.stability && !o.only && write_chart(&o, renderer, nconfig) != 0) {
        fprintf(stderr, "overcast-bench: gnuplot failed\n");
        status = 1;
    }
    printf("overcast-bench: wrote %s/%s.csv%s\n", o.out, o.stability ? "stability" : "results",
           o.stability ? "" : ", chart.png, chart.svg");
    return status;
}
