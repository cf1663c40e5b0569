/*
 * test_render.c - the cloud pass (shaders/clouds.comp.glsl) against closed forms on a
 * homogeneous slab (the uniform layer mode), no NaN or Inf over a grid of cameras, views,
 * suns and layers, the host's depth hiding clouds behind it, and the GL state contract of
 * overcast_render.
 */
#include "check.h"
#include "twins/optics.h"

#include <epoxy/gl.h>
#include <overcast.h>
#include "test_gl.h"

#include <stdio.h>
#include <stdlib.h>

#define DEG (3.14159265358979323846 / 180.0)
enum { SIZE = 33 }; /* odd: the centre pixel looks exactly along the view axis */

static overcast_view view_up(double height_m, double heading, double pitch)
{
    overcast_view v;
    memset(&v, 0, sizeof v);
    v.latitude_deg = 30.0;
    v.longitude_deg = 60.0;
    v.height_m = height_m;
    v.heading_deg = heading;
    v.pitch_deg = pitch;
    /* 2 deg field of view, near 1 m, far 1e5 m, GL depth: a cloud texel spans 0.12 deg, so
     * the TAA's sub-pixel jitter moves a ray by at most 0.06 deg off the pixel's centre, which
     * changes the slab's 1/mu by under 0.2 % at 35 deg elevation. */
    double f = 1.0 / tan(1.0 * DEG), n = 1.0, far = 1e5;
    v.projection[0] = (float)f;
    v.projection[5] = (float)f;
    v.projection[10] = (float)(-(far + n) / (far - n));
    v.projection[11] = -1.0f;
    v.projection[14] = (float)(-2.0 * far * n / (far - n));
    v.viewport[2] = SIZE;
    v.viewport[3] = SIZE;
    return v;
}

/* Reads the cloud textures of the last render: RGBA radiance/transmittance and distance. */
static void read_clouds(overcast_sky *sky, float *rgba, float *distance)
{
    unsigned radiance = 0, dist = 0;
    int w = 0, h = 0;
    CHECK_EQ_INT(overcast_get_cloud_textures(sky, &radiance, &dist, &w, &h), OVERCAST_OK);
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, radiance, 0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba);
    if (distance) {
        float *tmp = malloc((size_t)w * (size_t)h * 4 * sizeof(float));
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, dist, 0);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, tmp);
        for (int i = 0; i < w * h; i++)
            distance[i] = tmp[4 * i];
        free(tmp);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
}

/* Single scattering seen from below a slab of optical depth tau (albedo 1, sun irradiance 1):
 * L = p(u) mu_s / (mu_s - mu_v) (exp(-tau / mu_s) - exp(-tau / mu_v)). */
static double slab_single(double tau, double mu_v, double mu_s, double p)
{
    if (fabs(mu_s - mu_v) < 1e-9)
        return p * tau / mu_v * exp(-tau / mu_v);
    return p * mu_s / (mu_s - mu_v) * (exp(-tau / mu_s) - exp(-tau / mu_v));
}

/* The same slab with Wrenninge's octaves, by quadrature along the view path (double, 1e5
 * midpoints: exact to 1e-9 relative for these smooth integrands). */
static double slab_octaves(double sigma, double thickness, double mu_v, double mu_s, double u,
                           double g, int n, double a, double b, double c)
{
    const int steps = 100000;
    double length = thickness / mu_v, ds = length / steps, sum = 0.0;
    for (int k = 0; k < steps; k++) {
        double s = (k + 0.5) * ds, z = s * mu_v;
        double tau_sun = sigma * (thickness - z) / mu_s;
        sum += exp(-sigma * s) * ovc_octaves_hg(sigma, tau_sun, u, g, n, a, b, c) * ds;
    }
    return sum;
}

/* The same slab under the local-slab models (multiple.glsl), by quadrature of the C twin's
 * light along the view path (1e4 midpoints; the integrand is smooth: 1e-7 relative), sky
 * radiance `sky` above, ground albedo `ground` below. */
static double slab_two_stream(int series, double sigma, double thickness, double mu_v,
                              double mu_s, double u, double g, double sky, double ground)
{
    const int steps = 10000;
    double length = thickness / mu_v, ds = length / steps, sum = 0.0;
    for (int k = 0; k < steps; k++) {
        double s = (k + 0.5) * ds, z = s * mu_v;
        double above = sigma * (thickness - z), below = sigma * z;
        double light = ovc_ms_light(series, u, -mu_v, mu_s, above / mu_s, above, below, 1.0, g,
                                    ovc_phase_hg(u, g), ground, 1.0, sky);
        sum += exp(-sigma * s) * sigma * light * ds;
    }
    return sum;
}

static overcast_sky *make_sky(void)
{
    overcast_desc d = {0};
    overcast_sky *sky = NULL;
    CHECK_EQ_INT(overcast_create(&d, &sky), OVERCAST_OK);
    return sky;
}

/* A slab 1000..1200 m, sigma 0.01 /m (tau 2), albedo 1; camera on the ground. */
static const overcast_layer slab = {OVERCAST_CLOUD_STRATUS, 1.0, 1000.0, 200.0, 0.0, 0.0,
                                    0.01, 1.0, 0};

static overcast_lighting slab_lighting(overcast_phase phase, int octaves)
{
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.phase = phase;
    l.g = 0.5;
    l.octaves = octaves;
    l.multiple_scattering = OVERCAST_MS_OCTAVES; /* the closed forms below are the octaves' */
    /* No sky light and a black ground: zeros meant as zeros. */
    l.given = OVERCAST_LIGHTING_GIVEN_AMBIENT_SKY | OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO;
    l.steps = 512;
    l.light_steps = 1;         /* the slab's own optical depth toward the sun is in closed form */
    l.render_scale = 1.0;
    return l;
}

/* The slab tests' nine view/sun pairs: view and sun elevations, degrees. */
static const double slab_pitches[3] = {90.0, 60.0, 35.0};
static const double slab_suns[3] = {90.0, 60.0, 40.0};

/* Renders the view `pitch_deg` up with the sun `sun_deg` up, 30 deg of azimuth aside (in the
 * view's vertical plane), each view alone (no TAA across views); returns the centre pixel in
 * c[4] and the cosines: mu_v, mu_s of the view and the sun with the vertical, u between them. */
static void render_centre(overcast_sky *sky, float *rgba, double pitch_deg, double sun_deg,
                          float c[4], double *mu_v, double *mu_s, double *u)
{
    CHECK_EQ_INT(overcast_set_sun(sky, 30.0, sun_deg), OVERCAST_OK);
    overcast_view v = view_up(0.0, 0.0, pitch_deg);
    overcast_reset_history(sky);
    CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
    read_clouds(sky, rgba, NULL);
    memcpy(c, rgba + 4 * (SIZE / 2 * SIZE + SIZE / 2), 4 * sizeof(float));
    *mu_v = sin(pitch_deg * DEG);
    *mu_s = sin(sun_deg * DEG);
    double dv[3] = {0.0, cos(pitch_deg * DEG), *mu_v};
    double ds[3] = {sin(30.0 * DEG) * cos(sun_deg * DEG), cos(30.0 * DEG) * cos(sun_deg * DEG),
                    *mu_s};
    *u = dv[0] * ds[0] + dv[1] * ds[1] + dv[2] * ds[2];
}

static void test_slab(overcast_sky *sky)
{
    CHECK_EQ_INT(overcast_set_layers(sky, &slab, 1), OVERCAST_OK);
    float *rgba = malloc(SIZE * SIZE * 4 * sizeof(float));
    double worst_l = 0.0, worst_t = 0.0, worst_oct = 0.0;
    for (int oct = 0; oct < 2; oct++) {
        overcast_lighting l = slab_lighting(OVERCAST_PHASE_HG, oct ? 4 : 1);
        l.octave_extinction = 0.5;
        l.octave_contribution = 0.6;
        l.octave_eccentricity = 0.7;
        CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                float c[4];
                double mu_v, mu_s, u;
                render_centre(sky, rgba, slab_pitches[i], slab_suns[j], c, &mu_v, &mu_s, &u);
                double expect_t = exp(-2.0 / mu_v);
                double expect_l = oct ? slab_octaves(0.01, 200.0, mu_v, mu_s, u, 0.5, 4, 0.5, 0.6, 0.7)
                                      : slab_single(2.0, mu_v, mu_s, ovc_phase_hg(u, 0.5));
                double el = fabs(c[0] - expect_l) / expect_l, et = fabs(c[3] - expect_t) / expect_t;
                printf("%s view %2.0f deg, sun %2.0f deg: L %.6f (closed form %.6f, %+.2f%%), "
                       "T %.5f (%.5f)\n", oct ? "octaves 4" : "single   ", slab_pitches[i], slab_suns[j],
                       c[0], expect_l, 100.0 * (c[0] - expect_l) / expect_l, c[3], expect_t);
                if (oct)
                    worst_oct = fmax(worst_oct, el);
                else
                    worst_l = fmax(worst_l, el);
                worst_t = fmax(worst_t, et);
            }
    }
    printf("slab: worst relative error single scattering %.3g, octaves %.3g, transmittance %.3g\n",
           worst_l, worst_oct, worst_t);
    /* 1 % (the bound). What remains is the half-float output (5e-4), the curvature
     * of a 6.4e6 m sphere over a few hundred metres (1e-5) and the sampling of the light path
     * at 8 m through a boundary crossed mid-step (about 8 m / 2 of a 280 m path, a fraction of
     * that in tau). */
    CHECK_NEAR(worst_l, 0.0, 0.01);
    CHECK_NEAR(worst_oct, 0.0, 0.01);
    CHECK_NEAR(worst_t, 0.0, 0.01);
    free(rgba);
}

/* The march under the local-slab models against the C twin's light integrated along the view
 * (the depths above and below, the cosines and the sky and ground inputs the shader forms are
 * what this checks), the same nine view/sun pairs, a sky of radiance 0.1 and a ground of
 * albedo 0.3. 1 %, as above: the half floats (5e-4), the light path's sampling at a boundary,
 * and the float solver (5e-6, test_math_gpu). */
static void test_slab_two_stream(overcast_sky *sky)
{
    CHECK_EQ_INT(overcast_set_layers(sky, &slab, 1), OVERCAST_OK);
    float *rgba = malloc(SIZE * SIZE * 4 * sizeof(float));
    double worst[2] = {0.0, 0.0};
    for (int series = 0; series < 2; series++) {
        overcast_lighting l = slab_lighting(OVERCAST_PHASE_HG, 1);
        l.multiple_scattering = series ? OVERCAST_MS_TWO_STREAM_SERIES : OVERCAST_MS_TWO_STREAM;
        l.ambient_sky[0] = l.ambient_sky[1] = l.ambient_sky[2] = 0.1;
        l.ground_albedo = 0.3;
        CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                float c[4];
                double mu_v, mu_s, u;
                render_centre(sky, rgba, slab_pitches[i], slab_suns[j], c, &mu_v, &mu_s, &u);
                double expect = slab_two_stream(series, 0.01, 200.0, mu_v, mu_s, u, 0.5, 0.1, 0.3);
                double e = fabs(c[0] - expect) / expect;
                printf("%s view %2.0f deg, sun %2.0f deg: L %.6f (twin %.6f, %+.2f%%)\n",
                       series ? "two-stream series" : "two-stream       ", slab_pitches[i],
                       slab_suns[j],
                       c[0], expect, 100.0 * (c[0] - expect) / expect);
                worst[series] = fmax(worst[series], e);
            }
    }
    printf("slab: worst relative error two-stream %.3g, with the series %.3g\n", worst[0],
           worst[1]);
    CHECK_NEAR(worst[0], 0.0, 0.01);
    CHECK_NEAR(worst[1], 0.0, 0.01);
    free(rgba);
}

static void test_no_nan(overcast_sky *sky)
{
    const overcast_layer layers[3] = {
        {OVERCAST_CLOUD_STRATUS, 0.9, 300.0, 300.0, 5.0, 90.0, 0.0, 0.0, 0},
        {OVERCAST_CLOUD_CUMULUS, 0.5, 1200.0, 1800.0, 10.0, 270.0, 0.0, 0.0, 0},
        {OVERCAST_CLOUD_CIRRUS, 0.4, 9000.0, 600.0, 30.0, 250.0, 0.0, 0.0, 0},
    };
    CHECK_EQ_INT(overcast_set_layers(sky, layers, 3), OVERCAST_OK);
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.steps = 32;
    l.render_scale = 1.0;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    const double heights[] = {0.0, 450.0, 1600.0, 5000.0, 9300.0, 20000.0};
    const double pitches[] = {-90.0, -30.0, -2.0, 0.0, 2.0, 30.0, 90.0};
    const double suns[] = {-10.0, 0.0, 5.0, 45.0, 90.0};
    float *rgba = malloc(SIZE * SIZE * 4 * sizeof(float));
    float *dist = malloc(SIZE * SIZE * sizeof(float));
    int renders = 0, bad = 0, cloudy = 0;
    for (size_t a = 0; a < sizeof heights / sizeof heights[0]; a++)
        for (size_t p = 0; p < sizeof pitches / sizeof pitches[0]; p++)
            for (size_t s = 0; s < sizeof suns / sizeof suns[0]; s += 2) {
                overcast_set_sun(sky, 100.0 + 40.0 * (double)p, suns[(s + a) % 5]);
                overcast_view v = view_up(heights[a], 37.0 * (double)p, pitches[p]);
                CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
                read_clouds(sky, rgba, dist);
                renders++;
                for (int i = 0; i < SIZE * SIZE; i++) {
                    bool ok = isfinite(dist[i]) && dist[i] >= 0.0f;
                    for (int c = 0; c < 4; c++)
                        ok = ok && isfinite(rgba[4 * i + c]) && rgba[4 * i + c] >= 0.0f;
                    ok = ok && rgba[4 * i + 3] <= 1.0f;
                    bad += !ok;
                    cloudy += rgba[4 * i + 3] < 0.99f;
                }
            }
    printf("no-NaN grid: %d renders of %d pixels, %d pixels with clouds, %d invalid\n", renders,
           SIZE * SIZE, cloudy, bad);
    CHECK_EQ_INT(bad, 0);
    CHECK(cloudy > renders * SIZE * SIZE / 10);
    free(rgba);
    free(dist);
}

/* A host surface 500 m away hides the slab (1000..1200 m overhead); one 1100 m away cuts it
 * in half; none leaves it whole. The depth texture holds what the host's projection gives. */
static void test_host_depth(overcast_sky *sky)
{
    CHECK_EQ_INT(overcast_set_layers(sky, &slab, 1), OVERCAST_OK);
    overcast_lighting l = slab_lighting(OVERCAST_PHASE_ISOTROPIC, 1);
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    overcast_view v = view_up(0.0, 0.0, 90.0);
    float *depth = malloc(SIZE * SIZE * sizeof(float));
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            /* Left third: 500 m; middle: 1100 m; right: the far plane (cleared to 1). */
            double w = x < SIZE / 3 ? 500.0 : (x < 2 * SIZE / 3 ? 1100.0 : -1.0);
            double ndc = w > 0 ? (v.projection[10] * -w + v.projection[14]) / w : 1.0;
            depth[y * SIZE + x] = (float)(0.5 * ndc + 0.5);
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, SIZE, SIZE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, SIZE, SIZE, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glBindTexture(GL_TEXTURE_2D, 0);
    v.depth_texture = tex;
    v.depth = OVERCAST_DEPTH_GL;
    CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
    float *rgba = malloc(SIZE * SIZE * 4 * sizeof(float));
    read_clouds(sky, rgba, NULL);
    const int row = SIZE / 2;
    float t_near = rgba[4 * (row * SIZE + 2) + 3];
    float t_mid = rgba[4 * (row * SIZE + SIZE / 2) + 3];
    float t_far = rgba[4 * (row * SIZE + SIZE - 3) + 3];
    /* The middle column's ray is vertical to within 0.3 deg: 100 m of slab, tau 1. */
    printf("host depth: T behind a surface at 500 m %.5f (1), at 1100 m %.5f (%.5f), none "
           "%.5f (%.5f)\n", t_near, t_mid, exp(-1.0), t_far, exp(-2.0));
    CHECK_NEAR(t_near, 1.0, 1e-3);
    CHECK_NEAR(t_mid, exp(-1.0), 0.01);
    CHECK_NEAR(t_far, exp(-2.0), 0.01);
    /* A texture name GL does not know is refused. */
    v.depth_texture = 987654;
    CHECK_EQ_INT(overcast_render(sky, &v), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "view.depth_texture = 987654");
    glDeleteTextures(1, &tex);
    free(depth);
    free(rgba);
}

/* overcast_render composites into the host's framebuffer and leaves every binding as it was. */
static void test_render_state(overcast_sky *sky)
{
    GLuint colour, fbo, tex, prog_dummy = 0;
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, SIZE, SIZE);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    glClearColor(0.2f, 0.3f, 0.4f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(1, &tex);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    glViewport(1, 2, 3, 4);
    /* Single-value state by name; the viewport (four values) on its own. */
    GLint before[11], after[11], viewport_before[4], viewport_after[4];
    const GLenum names[11] = {GL_CURRENT_PROGRAM, GL_ACTIVE_TEXTURE, GL_TEXTURE_BINDING_2D,
                              GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING,
                              GL_VERTEX_ARRAY_BINDING, GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB,
                              GL_UNIFORM_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_BINDING,
                              GL_DEPTH_FUNC};
    for (int i = 0; i < 11; i++)
        glGetIntegerv(names[i], &before[i]);
    glGetIntegerv(GL_VIEWPORT, viewport_before);
    GLboolean depth_before = glIsEnabled(GL_DEPTH_TEST), blend_before = glIsEnabled(GL_BLEND);
    CHECK_EQ_INT(overcast_set_layers(sky, &slab, 1), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_lighting(sky, NULL), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_sun(sky, 200.0, 25.0), OVERCAST_OK); /* far from the view */
    overcast_view v = view_up(0.0, 0.0, 90.0);
    v.target_framebuffer = fbo;
    CHECK_EQ_INT(overcast_render(sky, &v), OVERCAST_OK);
    for (int i = 0; i < 11; i++) {
        glGetIntegerv(names[i], &after[i]);
        CHECK_EQ_INT(after[i], before[i]);
    }
    glGetIntegerv(GL_VIEWPORT, viewport_after);
    for (int i = 0; i < 4; i++)
        CHECK_EQ_INT(viewport_after[i], viewport_before[i]);
    CHECK_EQ_INT(viewport_after[2], 3); /* the host's glViewport(1, 2, 3, 4) */
    CHECK_EQ_INT(glIsEnabled(GL_DEPTH_TEST), depth_before);
    CHECK_EQ_INT(glIsEnabled(GL_BLEND), blend_before);
    /* The composite: host colour times T plus the clouds' light; alpha untouched. */
    float px[4];
    glReadPixels(SIZE / 2, SIZE / 2, 1, 1, GL_RGBA, GL_FLOAT, px);
    static float rgba[SIZE * SIZE * 4];
    read_clouds(sky, rgba, NULL);
    int w = 0, h = 0;
    overcast_get_cloud_textures(sky, NULL, NULL, &w, &h);
    const float *c = rgba + 4 * ((h / 2) * w + w / 2);
    const float host[4] = {0.2f, 0.3f, 0.4f, 0.5f};
    printf("composite: host (0.2, 0.3, 0.4, 0.5) under the slab (L %.4f, T %.4f) became "
           "(%.4f, %.4f, %.4f, %.4f)\n", c[0], c[3], px[0], px[1], px[2], px[3]);
    /* out = L + host T, colour only; 2 %: the half-resolution texture is upsampled bilinearly
     * and the slab's light varies slowly across the view (half floats add 1e-3). */
    for (int k = 0; k < 3; k++)
        CHECK_NEAR(px[k], c[k] + host[k] * c[3], 0.02 * (c[k] + host[k] * c[3]));
    CHECK_NEAR(px[3], 0.5, 1e-3);
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)before[3]);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &colour);
    glDeleteTextures(1, &tex);
    (void)prog_dummy;
}

static void test_bad_lighting(overcast_sky *sky)
{
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.octaves = 40;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "lighting.octaves = 40: must be 1..16");
    l.octaves = 0;
    l.phase = (overcast_phase)9;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "lighting.phase = 9");
    l.phase = OVERCAST_PHASE_DEFAULT;
    l.droplet_diameter_um = 2.0;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "lighting.droplet_diameter_um = 2");
    CHECK_EQ_INT(overcast_get_cloud_textures(NULL, NULL, NULL, NULL, NULL), OVERCAST_INVALID_ARGUMENT);
}

/* Zero where zero is a value: a field with its `given` flag is used as it is, one without
 * takes the preset's; nothing negative stands for "none". */
static void test_explicit_zeros(overcast_sky *sky)
{
    overcast_lighting l, got;
    memset(&l, 0, sizeof l);
    l.phase = OVERCAST_PHASE_HG;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    CHECK_EQ_INT(overcast_get_lighting(sky, &got), OVERCAST_OK);
    CHECK_NEAR(got.g, 0.8, 0.0);             /* 0 without its flag: the preset's */
    CHECK_NEAR(got.ground_albedo, 0.15, 0.0);
    l.given = OVERCAST_LIGHTING_GIVEN_G | OVERCAST_LIGHTING_GIVEN_GROUND_ALBEDO;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    CHECK_EQ_INT(overcast_get_lighting(sky, &got), OVERCAST_OK);
    CHECK_NEAR(got.g, 0.0, 0.0);             /* isotropic HG, as asked */
    CHECK_NEAR(got.ground_albedo, 0.0, 0.0);
    /* What get_lighting reports sets again to the same. */
    overcast_lighting again;
    CHECK_EQ_INT(overcast_set_lighting(sky, &got), OVERCAST_OK);
    CHECK_EQ_INT(overcast_get_lighting(sky, &again), OVERCAST_OK);
    CHECK(memcmp(&got, &again, sizeof got) == 0);
    l.ambient_sky[0] = -1.0;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "lighting.ambient_sky[0] = -1: must be 0..1e+06");
    l.ambient_sky[0] = 0.0;
    l.given = 1u << 20;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "lighting.given = 0x100000");
    /* The presets without a sky. */
    overcast_lighting low;
    CHECK_EQ_INT(overcast_resolve_lighting(OVERCAST_QUALITY_LOW, NULL, &low, NULL), OVERCAST_OK);
    CHECK_EQ_INT(low.steps, 48);
    CHECK_EQ_INT(overcast_resolve_lighting((overcast_quality)9, NULL, &low, NULL),
                 OVERCAST_INVALID_ARGUMENT);

    /* A black slab (albedo 0, given): it scatters nothing and still attenuates. */
    overcast_layer black = slab;
    black.albedo = 0.0;
    black.given = OVERCAST_LAYER_GIVEN_ALBEDO;
    CHECK_EQ_INT(overcast_set_layers(sky, &black, 1), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_lighting(sky, NULL), OVERCAST_OK);
    overcast_view v = view_up(0.0, 0.0, 90.0);
    overcast_reset_history(sky);
    CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
    static float rgba[SIZE * SIZE * 4];
    read_clouds(sky, rgba, NULL);
    int w = 0, h = 0;
    overcast_get_cloud_textures(sky, NULL, NULL, &w, &h);
    const float *c = rgba + 4 * (h / 2 * w + w / 2);
    printf("black slab (albedo 0 given): L %.3g, T %.4f (exp(-2) = %.4f)\n", c[1], c[3],
           exp(-2.0));
    CHECK_NEAR(c[1], 0.0, 0.0);
    CHECK_NEAR(c[3], exp(-2.0), 0.01); /* RGBA16F and 512 jittered steps, as test_slab */
    black.given = 0;                   /* 0 without its flag: water droplets' 0.999 */
    CHECK_EQ_INT(overcast_set_layers(sky, &black, 1), OVERCAST_OK);
    CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
    read_clouds(sky, rgba, NULL);
    CHECK(c[1] > 0.01);
    black.given = 4;
    CHECK_EQ_INT(overcast_set_layers(sky, &black, 1), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "layers[0].given = 0x4");
}

int main(void)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_render");
    overcast_sky *sky = make_sky();
    if (sky) {
        CHECK_EQ_INT(overcast_get_cloud_textures(sky, NULL, NULL, NULL, NULL),
                     OVERCAST_INVALID_ARGUMENT);
        test_bad_lighting(sky);
        test_slab(sky);
        test_slab_two_stream(sky);
        test_host_depth(sky);
        test_no_nan(sky);
        test_render_state(sky);
        test_explicit_zeros(sky);
    }
    overcast_destroy(sky);
    hgl_destroy(ctx);
    return check_summary("test_render");
}
