/*
 * test_temporal.c - the temporal anti-aliasing (module/src/temporal/temporal.c) on Mesa llvmpipe:
 *  - a still view's result is the exact mean of the last N jittered frames;
 *  - its error against a high-sample render falls as N grows (N = 1, 2, 4, 8, 16);
 *  - on a scripted flight (250 m/s through cumulus, a 30 deg/s turn, a climb through a layer)
 *    reprojection beats the plain sliding window and no TAA against per-frame converged
 *    renders;
 *  - after convergence a still view flickers far less than without TAA;
 *  - a camera cut leaves no trace of the previous view.
 * Images are small (64 x 36 at render scale 1) so the suite stays fast on a CPU rasteriser.
 */
#include "check.h"
#include "sky/sky.h"
#include "test_gl.h"
#include "test_scene.h"

#include <stdlib.h>

#define DEG (3.14159265358979323846 / 180.0)
enum { W = 64, H = 36, PIXELS = W * H };

typedef struct pose {
    double lat, lon, height, heading, pitch, roll, time_s;
} pose;

static overcast_view view_of_size(pose p, int w, int h)
{
    overcast_view v = support_view_at(p.lat, p.lon, p.height, p.heading, p.pitch, w, h, 60.0);
    v.roll_deg = p.roll;
    v.time_s = p.time_s;
    return v;
}

static overcast_view view_of(pose p)
{
    return view_of_size(p, W, H);
}

/* A cumulus sky marching every texel (interleave 1) or one in b^2 (interleave b). */
static overcast_sky *make_sky_interleaved(int steps, int interleave)
{
    overcast_sky *sky = test_cumulus_sky(7);
    if (!sky)
        return NULL;
    overcast_lighting l;
    memset(&l, 0, sizeof l);
    l.steps = steps;
    l.light_steps = 4;
    l.render_scale = 1.0;
    l.march_interleave = interleave;
    CHECK_EQ_INT(overcast_set_lighting(sky, &l), OVERCAST_OK);
    return sky;
}

static overcast_sky *make_sky(int steps)
{
    return make_sky_interleaved(steps, 1);
}

static void set_taa(overcast_sky *sky, overcast_taa_mode mode, int window)
{
    overcast_temporal t;
    memset(&t, 0, sizeof t);
    t.mode = mode;
    t.window = window;
    CHECK_EQ_INT(overcast_set_temporal(sky, &t), OVERCAST_OK);
}

static void read_texture_size(GLuint texture, int layer, int w, int h, float *rgba)
{
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (layer < 0)
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    else
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, texture, 0, layer);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
}

static void read_texture(GLuint texture, int layer, float *rgba)
{
    read_texture_size(texture, layer, W, H, rgba);
}

/* Renders one frame (the cloud pass and the TAA, no composite); `result` gets the TAA's
 * output and `frame` (if not NULL) the frame's own jittered image (the window layer it
 * wrote). */
static void render(overcast_sky *sky, pose p, float *result, float *frame)
{
    overcast_view v = view_of(p);
    CHECK_EQ_INT(overcast_render_clouds(sky, &v), OVERCAST_OK);
    unsigned radiance = 0;
    CHECK_EQ_INT(overcast_get_cloud_textures(sky, &radiance, NULL, NULL, NULL), OVERCAST_OK);
    read_texture(radiance, -1, result);
    if (frame) {
        const ovc_temporal *t = &sky->temporal;
        read_texture(t->ring, (int)((t->frame - 1) % (uint64_t)t->layers), frame);
    }
}

static double luminance(const float *c)
{
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

/* Root mean square difference of the RGB radiance and the transmittance. */
static double rms(const float *a, const float *b)
{
    double sum = 0.0;
    for (int i = 0; i < PIXELS * 4; i++)
        sum += (double)(a[i] - b[i]) * (double)(a[i] - b[i]);
    return sqrt(sum / (PIXELS * 4));
}

static const pose field = {47.45, -122.31, 900.0, 115.0, 12.0, 0.0, 0.0};

/* A still view: after n frames the result is the mean of the frames in the window. */
static void test_exact_mean(overcast_sky *sky)
{
    const int n = 8;
    set_taa(sky, OVERCAST_TAA_UNIFIED, n);
    overcast_reset_history(sky);
    float *frames = malloc((size_t)12 * PIXELS * 4 * sizeof(float));
    float *out = malloc(PIXELS * 4 * sizeof(float));
    double worst_3 = 0.0, worst_8 = 0.0, worst_12 = 0.0, scale = 0.0;
    for (int k = 0; k < 12; k++) {
        render(sky, field, out, frames + (size_t)k * PIXELS * 4);
        if (k != 2 && k != 7 && k != 11)
            continue;
        int first = k + 1 > n ? k + 1 - n : 0;
        double worst = 0.0;
        for (int i = 0; i < PIXELS * 4; i++) {
            double mean = 0.0;
            for (int j = first; j <= k; j++)
                mean += frames[(size_t)j * PIXELS * 4 + i];
            mean /= k + 1 - first;
            worst = fmax(worst, fabs(out[i] - mean) / fmax(fabs(mean), 1e-3));
            scale = fmax(scale, fabs(mean));
        }
        *(k == 2 ? &worst_3 : k == 7 ? &worst_8 : &worst_12) = worst;
    }
    /* The mean of at most 16 half floats, summed in float and stored as a half float:
     * within one ulp of the half float, 2^-10 = 9.8e-4 relative (llvmpipe's float-to-half
     * store truncates; 1e-3 allowed). */
    printf("exact mean: result vs the mean of the window's frames, worst relative difference "
           "after 3 frames %.2g, 8 %.2g, 12 (window 8) %.2g\n", worst_3, worst_8, worst_12);
    CHECK_NEAR(worst_3, 0.0, 1e-3);
    CHECK_NEAR(worst_8, 0.0, 1e-3);
    CHECK_NEAR(worst_12, 0.0, 1e-3);
    /* And the frames do differ (the jitter is real). */
    CHECK(rms(frames, frames + PIXELS * 4) > 1e-4);
    free(frames);
    free(out);
}

/* The error against a high-sample render falls as the window grows. */
static void test_convergence(overcast_sky *sky, overcast_sky *fine)
{
    float *ref = calloc(PIXELS * 4, sizeof(float)), *out = malloc(PIXELS * 4 * sizeof(float));
    float *big = malloc((size_t)4 * PIXELS * 4 * sizeof(float));
    /* Reference: 8x the primary steps, twice the resolution (box-filtered 2x2 after), the
     * 16-frame window: 64 sub-pixel positions per pixel and 16 x 256 step positions, none of
     * them shared with the renders it judges. */
    set_taa(fine, OVERCAST_TAA_UNIFIED, 16);
    overcast_reset_history(fine);
    overcast_view v = view_of_size(field, 2 * W, 2 * H);
    unsigned radiance = 0;
    for (int k = 0; k < 16; k++)
        CHECK_EQ_INT(overcast_render_clouds(fine, &v), OVERCAST_OK);
    CHECK_EQ_INT(overcast_get_cloud_textures(fine, &radiance, NULL, NULL, NULL), OVERCAST_OK);
    read_texture_size(radiance, -1, 2 * W, 2 * H, big);
    for (int y = 0; y < 2 * H; y++)
        for (int x = 0; x < 2 * W; x++)
            for (int c = 0; c < 4; c++)
                ref[4 * ((y / 2) * W + x / 2) + c] += 0.25f * big[4 * (y * 2 * W + x) + c];
    free(big);
    const int ns[5] = {1, 2, 4, 8, 16};
    double err[5];
    for (int i = 0; i < 5; i++) {
        set_taa(sky, OVERCAST_TAA_UNIFIED, ns[i]);
        overcast_reset_history(sky);
        for (int k = 0; k < ns[i]; k++)
            render(sky, field, out, NULL);
        err[i] = rms(out, ref);
    }
    printf("convergence: RMS error against 8x steps at 2x2 supersampling over 16 frames, "
           "window N = 1: %.5f, "
           "2: %.5f, 4: %.5f, 8: %.5f, 16: %.5f (N = 1 / N = 16 = %.2f)\n", err[0], err[1],
           err[2], err[3], err[4], err[0] / err[4]);
    for (int i = 1; i < 5; i++)
        CHECK(err[i] < err[i - 1]);
    CHECK(err[0] >= 3.0 * err[4]);
    free(ref);
    free(out);
}

/* The scripted flight at 20 Hz: level at 250 m/s into the cumulus layer, a 30 deg/s turn,
 * then a climb at 250 m/s, 30 deg nose up, through the layer's base. */
enum { FLIGHT = 36 };
static pose flight_pose(int k)
{
    const double dt = 0.05, v = 250.0;
    pose p = field;
    p.height = 1400.0;
    p.pitch = 0.0;
    double heading = 115.0, north = 0.0, east = 0.0;
    for (int i = 0; i < k; i++) {
        int leg = i < 12 ? 0 : i < 24 ? 1 : 2;
        double pitch = leg == 2 ? 30.0 : 0.0;
        if (leg == 1)
            heading += 30.0 * dt;
        north += v * dt * cos(pitch * DEG) * cos(heading * DEG);
        east += v * dt * cos(pitch * DEG) * sin(heading * DEG);
        p.height += v * dt * sin(pitch * DEG);
        p.pitch = pitch;
        p.roll = leg == 1 ? 25.0 : 0.0;
    }
    p.heading = heading;
    p.lat += north / 6371000.0 / DEG;
    p.lon += east / (6371000.0 * cos(p.lat * DEG)) / DEG;
    p.time_s = k * dt;
    return p;
}

/* The flight's per-frame converged renders: each pose alone, 16 frames of the 16-frame
 * window (FLIGHT images; the caller frees them). */
static float *flight_references(overcast_sky *ref_sky)
{
    float *ref = malloc((size_t)FLIGHT * PIXELS * 4 * sizeof(float));
    set_taa(ref_sky, OVERCAST_TAA_UNIFIED, 16);
    for (int k = 0; k < FLIGHT; k++) {
        overcast_reset_history(ref_sky);
        for (int j = 0; j < 16; j++)
            render(ref_sky, flight_pose(k), ref + (size_t)k * PIXELS * 4, NULL);
    }
    return ref;
}

static void test_flight(overcast_sky *sky, overcast_sky *ref_sky)
{
    float *ref = flight_references(ref_sky);
    float *out = malloc(PIXELS * 4 * sizeof(float));
    const overcast_taa_mode modes[3] = {OVERCAST_TAA_UNIFIED, OVERCAST_TAA_SLIDING_WINDOW,
                                        OVERCAST_TAA_OFF};
    const char *names[3] = {"reprojection", "sliding window", "no TAA"};
    double err[3];
    for (int m = 0; m < 3; m++) {
        set_taa(sky, modes[m], 8);
        overcast_reset_history(sky);
        for (int j = 0; j < 8; j++) /* converged before take-off */
            render(sky, flight_pose(0), out, NULL);
        double sum = 0.0;
        for (int k = 1; k < FLIGHT; k++) {
            render(sky, flight_pose(k), out, NULL);
            sum += rms(out, ref + (size_t)k * PIXELS * 4);
        }
        err[m] = sum / (FLIGHT - 1);
    }
    printf("flight (%d frames at 20 Hz: 250 m/s, 30 deg/s turn, climb through the base): mean "
           "RMS error against converged renders: %s %.5f, %s %.5f, %s %.5f\n", FLIGHT,
           names[0], err[0], names[1], err[1], names[2], err[2]);
    CHECK(err[0] < err[1]);
    CHECK(err[0] < err[2]);
    free(ref);
    free(out);
}

/* Stopping and starting are seamless: a camera creeping at 0.5 m/s (the image barely changes,
 * but every frame counts as moved) alternates with a still one; the result's frame-to-frame
 * change at the switches stays within 3x the change in steady creeping or stillness (a pop
 * back to one frame's noise would be about N = 8 times it). */
static void test_switch(overcast_sky *sky)
{
    set_taa(sky, OVERCAST_TAA_UNIFIED, 8);
    overcast_reset_history(sky);
    float *a = calloc(PIXELS * 4, sizeof(float)), *b = calloc(PIXELS * 4, sizeof(float));
    double change[40] = {0};
    pose p = field;
    for (int k = 0; k < 40; k++) {
        bool moving = (k / 10) % 2 == 1; /* still 0-9, creep 10-19, still 20-29, creep 30-39 */
        if (moving)
            p.lat += 0.025 / 6371000.0 / DEG;
        p.time_s = k * 0.05;
        render(sky, p, b, NULL);
        double d = 0.0, level = 0.0;
        for (int i = 0; i < PIXELS; i++) {
            d += fabs(luminance(b + 4 * i) - luminance(a + 4 * i));
            level += luminance(b + 4 * i);
        }
        change[k] = d / level;
        float *t = a;
        a = b;
        b = t;
    }
    double steady = 0.0;
    for (int k = 14; k < 20; k++)
        steady = fmax(steady, fmax(change[k], change[k + 10]));
    double switches = fmax(fmax(change[10], change[11]), fmax(change[20], change[21]));
    switches = fmax(switches, fmax(change[30], change[31]));
    printf("switch: frame-to-frame change at start/stop %.4f %.4f / %.4f %.4f / %.4f %.4f, "
           "steady creeping or still at most %.4f\n", change[10], change[11], change[20],
           change[21], change[30], change[31], steady);
    CHECK(switches <= 3.0 * steady);
    free(a);
    free(b);
}

/* Wind: a still camera under a 150 m/s cross wind at 5 Hz (30 m per frame; the window's
 * oldest frame is 7 texels off at 2 km). Reprojection follows the drift; the plain window
 * smears it. Error against per-frame converged renders at the same instant. */
static void test_wind(overcast_sky *sky, overcast_sky *ref_sky)
{
    overcast_layer cu = {OVERCAST_CLOUD_CUMULUS, 0.5, 1500.0, 1800.0, 150.0, 25.0, 0.0, 0.0, 0};
    CHECK_EQ_INT(overcast_set_layers(sky, &cu, 1), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_layers(ref_sky, &cu, 1), OVERCAST_OK);
    enum { FRAMES = 16 };
    float *ref = malloc((size_t)FRAMES * PIXELS * 4 * sizeof(float));
    float *out = malloc(PIXELS * 4 * sizeof(float));
    set_taa(ref_sky, OVERCAST_TAA_UNIFIED, 16);
    for (int k = 0; k < FRAMES; k++) {
        pose p = field;
        p.time_s = 0.2 * k;
        overcast_reset_history(ref_sky);
        for (int j = 0; j < 16; j++)
            render(ref_sky, p, ref + (size_t)k * PIXELS * 4, NULL);
    }
    double err[2];
    for (int m = 0; m < 2; m++) {
        set_taa(sky, m == 0 ? OVERCAST_TAA_UNIFIED : OVERCAST_TAA_SLIDING_WINDOW, 8);
        overcast_reset_history(sky);
        double sum = 0.0;
        for (int k = 0; k < FRAMES; k++) {
            pose p = field;
            p.time_s = 0.2 * k;
            render(sky, p, out, NULL);
            if (k >= 8)
                sum += rms(out, ref + (size_t)k * PIXELS * 4);
        }
        err[m] = sum / (FRAMES - 8);
    }
    printf("wind (150 m/s across the view, still camera, 5 Hz): mean RMS error against "
           "converged renders, reprojection %.5f, sliding window %.5f\n", err[0], err[1]);
    CHECK(err[0] < err[1]);
    cu.wind_speed_mps = 0.0;
    CHECK_EQ_INT(overcast_set_layers(sky, &cu, 1), OVERCAST_OK);
    CHECK_EQ_INT(overcast_set_layers(ref_sky, &cu, 1), OVERCAST_OK);
    free(ref);
    free(out);
}

/* Mean |frame-to-frame change| of luminance over 8 frames after 24 still frames, divided by
 * the mean luminance. */
static double flicker(overcast_sky *sky, overcast_taa_mode mode)
{
    set_taa(sky, mode, 8);
    overcast_reset_history(sky);
    float *a = malloc(PIXELS * 4 * sizeof(float)), *b = malloc(PIXELS * 4 * sizeof(float));
    for (int k = 0; k < 24; k++)
        render(sky, field, a, NULL);
    double change = 0.0, level = 0.0;
    for (int k = 0; k < 8; k++) {
        render(sky, field, b, NULL);
        for (int i = 0; i < PIXELS; i++) {
            change += fabs(luminance(b + 4 * i) - luminance(a + 4 * i));
            level += luminance(b + 4 * i);
        }
        float *t = a;
        a = b;
        b = t;
    }
    free(a);
    free(b);
    return change / level;
}

static void test_flicker(overcast_sky *sky)
{
    double on = flicker(sky, OVERCAST_TAA_UNIFIED), off = flicker(sky, OVERCAST_TAA_OFF);
    printf("flicker: mean |frame-to-frame luminance change| / mean luminance, still view after "
           "convergence: TAA %.4f, no TAA %.4f (%.1fx)\n", on, off, off / on);
    /* 1 %: below the eye's contrast threshold for a changing patch (Weber fraction of about
     * 2 % at these luminances), so converged clouds do not shimmer. */
    CHECK(on < 0.01);
    CHECK(off > 3.0 * on);
}

/* A cut (a 5 km jump, a 90 deg turn, or overcast_reset_history) shows only the new frame. */
static void test_cut(overcast_sky *sky)
{
    set_taa(sky, OVERCAST_TAA_UNIFIED, 8);
    float *out = malloc(PIXELS * 4 * sizeof(float)), *frame = malloc(PIXELS * 4 * sizeof(float));
    pose elsewhere = field;
    elsewhere.lat += 5000.0 / 6371000.0 / DEG;
    pose turned = field;
    turned.heading += 90.0;
    const pose *targets[3] = {&elsewhere, &turned, &field};
    const char *what[3] = {"5 km jump", "90 deg turn", "reset_history"};
    for (int c = 0; c < 3; c++) {
        for (int k = 0; k < 10; k++)
            render(sky, field, out, NULL);
        uint64_t cuts = sky->temporal.cuts;
        if (c == 2)
            overcast_reset_history(sky);
        render(sky, *targets[c], out, frame);
        double diff = rms(out, frame);
        printf("cut (%s): first frame after it vs its own jittered frame: RMS %.3g\n", what[c],
               diff);
        CHECK_EQ_INT((int)(sky->temporal.cuts - cuts), 1);
        CHECK_NEAR(diff, 0.0, 1e-7); /* RGBA16F frame read back as float, averaged alone */
    }
    free(out);
    free(frame);
}

/* Reduced-rate marching, a still view: each frame marches one texel of every b x b block
 * (the one its offset names); every texel of the result is then the mean of the samples of
 * its own visits so far, and after b^2 frames every texel has been marched. The frames'
 * samples are read from the ring (this frame's layer) after each frame. */
static void test_interleave_mean(int b, int visits)
{
    overcast_sky *sky = make_sky_interleaved(32, b);
    if (!sky)
        return;
    set_taa(sky, OVERCAST_TAA_UNIFIED, 8);
    overcast_reset_history(sky);
    const int sw = (W + b - 1) / b, sh = (H + b - 1) / b, frames = visits * b * b;
    float *out = malloc(PIXELS * 4 * sizeof(float));
    float *ring = malloc((size_t)sw * sh * 4 * sizeof(float));
    double *sum = calloc(PIXELS * 4, sizeof(double));
    int *count = calloc(PIXELS, sizeof(int));
    const ovc_temporal *t = &sky->temporal;
    double worst_first = 0.0, worst = 0.0;
    for (int k = 0; k < frames; k++) {
        render(sky, field, out, NULL);
        CHECK_EQ_INT(t->layers, 1); /* the ring holds this frame alone */
        read_texture_size(t->ring, 0, sw, sh, ring);
        const int ox = t->frames[0].offset[0], oy = t->frames[0].offset[1];
        for (int y = oy; y < H; y += b)
            for (int x = ox; x < W; x += b) {
                count[y * W + x]++;
                for (int c = 0; c < 4; c++)
                    sum[4 * (y * W + x) + c] += ring[4 * ((y / b) * sw + x / b) + c];
            }
        double *w = k == 0 ? &worst_first : &worst; /* after the first frame, and the last */
        for (int i = 0; i < PIXELS && (k == 0 || k == frames - 1); i++)
            for (int c = 0; c < 4 && count[i]; c++) {
                double m = sum[4 * i + c] / count[i];
                *w = fmax(*w, fabs(out[4 * i + c] - m) / fmax(fabs(m), 1e-3));
            }
    }
    int unmarched = 0, fewer = 0;
    for (int i = 0; i < PIXELS; i++) {
        unmarched += count[i] == 0;
        fewer += count[i] != visits;
    }
    printf("interleave %d (1/%d of the texels per frame), %d frames: the first frame's own "
           "texels worst relative difference %.2g; after %d visits each texel vs the mean of "
           "its visits, worst relative %.2g; texels never marched %d, with another count %d\n",
           b, b * b, frames, worst_first, visits, worst, unmarched, fewer);
    CHECK_NEAR(worst_first, 0.0, 1e-3); /* half float to half float: as test_exact_mean */
    /* The running mean H += (C - H) / n is stored as a half float after every visit: within
     * one ulp (2^-10) per visit, visits ulps in all (4 visits: 3.9e-3; 5e-3 allowed). */
    CHECK_NEAR(worst, 0.0, 1.25e-3 * visits);
    CHECK_EQ_INT(unmarched, 0);
    CHECK_EQ_INT(fewer, 0);
    free(out);
    free(ring);
    free(sum);
    free(count);
    overcast_destroy(sky);
}

/* Reduced-rate marching on the scripted flight: error against the per-frame converged
 * renders (every texel, 16 frames), with reprojection, next to every-texel marching with
 * and without the TAA. */
static void test_interleave_flight(overcast_sky *ref_sky)
{
    float *ref = flight_references(ref_sky);
    float *out = malloc(PIXELS * 4 * sizeof(float));
    const int bs[4] = {1, 1, 2, 4}, windows[4] = {1, 8, 8, 8}; /* visits per texel */
    double err[4], still[4];
    for (int m = 0; m < 4; m++) {
        overcast_sky *sky = make_sky_interleaved(32, bs[m]);
        if (!sky)
            return;
        set_taa(sky, m == 0 ? OVERCAST_TAA_OFF : OVERCAST_TAA_UNIFIED, windows[m]);
        for (int j = 0; j < 8 * bs[m] * bs[m]; j++) /* converged before take-off */
            render(sky, flight_pose(0), out, NULL);
        still[m] = rms(out, ref);
        double sum = 0.0;
        for (int k = 1; k < FLIGHT; k++) {
            render(sky, flight_pose(k), out, NULL);
            sum += rms(out, ref + (size_t)k * PIXELS * 4);
        }
        err[m] = sum / (FLIGHT - 1);
        overcast_destroy(sky);
    }
    printf("flight with reduced-rate marching: mean RMS error against converged renders: every "
           "texel without TAA %.5f, with it %.5f; 1/4 of the texels per frame %.5f, 1/16 %.5f "
           "(before take-off, still: %.5f, %.5f, %.5f, %.5f)\n", err[0], err[1], err[2], err[3],
           still[0], still[1], still[2], still[3]);
    /* Marching 1/4 of the texels, the reconstruction is closer to the converged image than
     * marching every texel with no history; marching 1/16 it is as close (within 10 %: this
     * fast flight, 12.5 m and up to 1.5 deg per frame, leaves each texel about one visit's
     * worth of history, i.e. one frame's noise) at 1/16 of the march. */
    CHECK(err[2] < err[0]);
    CHECK(err[3] < 1.1 * err[0]);
    free(ref);
    free(out);
}

/* A sky without cloud (every layer of coverage 0): the result is the clear sky at once,
 * later frames skip both passes (the TAA's frame count stands still), and clouds coming back
 * show at once. Interleave 4, so a stale history would show. */
static void test_clear_skip(void)
{
    overcast_sky *sky = make_sky_interleaved(32, 4);
    if (!sky)
        return;
    float *out = malloc(PIXELS * 4 * sizeof(float));
    for (int k = 0; k < 20; k++)
        render(sky, field, out, NULL);
    overcast_layer layer;
    CHECK_EQ_INT(overcast_get_layers(sky, &layer, 1), 1);
    double cover = layer.coverage;
    layer.coverage = 0.0;
    CHECK_EQ_INT(overcast_set_layers(sky, &layer, 1), OVERCAST_OK);
    render(sky, field, out, NULL);
    uint64_t frame = sky->temporal.frame;
    render(sky, field, out, NULL);
    render(sky, field, out, NULL);
    int not_clear = 0;
    for (int i = 0; i < PIXELS; i++)
        not_clear += out[4 * i + 3] != 1.0f || out[4 * i] != 0.0f;
    CHECK_EQ_INT(not_clear, 0);
    CHECK(sky->temporal.frame == frame); /* the passes were skipped */
    overcast_stats st;
    CHECK_EQ_INT(overcast_get_stats(sky, &st), OVERCAST_OK);
    CHECK_EQ_INT((int)st.frames_skipped, 2);
    CHECK_EQ_INT((int)st.texels_marched, 0);
    layer.coverage = cover;
    CHECK_EQ_INT(overcast_set_layers(sky, &layer, 1), OVERCAST_OK);
    render(sky, field, out, NULL);
    int cloudy = 0;
    for (int i = 0; i < PIXELS; i++)
        cloudy += out[4 * i + 3] < 0.5f;
    printf("clear sky: %d texels not clear after it went clear (2 frames skipped); %d of %d "
           "texels cloudy on the first frame after the clouds came back\n", not_clear, cloudy,
           PIXELS);
    CHECK(cloudy > PIXELS / 20);
    /* A frame's statistics: 1/16 of the texels marched; the passes' GPU times (from the frame
     * before) are in and not negative on GL. */
    render(sky, field, out, NULL);
    CHECK_EQ_INT(overcast_get_stats(sky, &st), OVERCAST_OK);
    printf("stats: %ld of %ld texels marched, cloud pass %.3f ms, TAA %.3f ms, composite %.3f "
           "ms\n", st.texels_marched, st.texels, st.clouds_ms, st.taa_ms, st.composite_ms);
    CHECK_EQ_INT((int)st.texels, PIXELS);
    CHECK_EQ_INT((int)st.texels_marched, (W / 4) * (H / 4));
    CHECK(st.clouds_ms > 0.0 && st.taa_ms > 0.0 && st.composite_ms >= 0.0);
    CHECK_EQ_INT(overcast_get_stats(NULL, &st), OVERCAST_INVALID_ARGUMENT);
    free(out);
    overcast_destroy(sky);
}

static void test_bad_settings(overcast_sky *sky)
{
    overcast_temporal t;
    memset(&t, 0, sizeof t);
    t.window = 5;
    CHECK_EQ_INT(overcast_set_temporal(sky, &t), OVERCAST_OK);
    t.window = 33;
    CHECK_EQ_INT(overcast_set_temporal(sky, &t), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "temporal.window = 33: must be 1..32");
    t.window = 0;
    t.mode = (overcast_taa_mode)7;
    CHECK_EQ_INT(overcast_set_temporal(sky, &t), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "temporal.mode = 7");
    t.mode = OVERCAST_TAA_DEFAULT;
    t.clip_gamma = -1.0;
    CHECK_EQ_INT(overcast_set_temporal(sky, &t), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "temporal.clip_gamma = -1");
    /* Refused settings changed nothing. */
    CHECK_EQ_INT(sky->temporal.settings.window, 5);
    CHECK_EQ_INT(sky->temporal.settings.mode, OVERCAST_TAA_UNIFIED);
    CHECK_EQ_INT(overcast_set_temporal(NULL, &t), OVERCAST_INVALID_ARGUMENT);
    overcast_reset_history(NULL);
    CHECK_EQ_INT(overcast_set_temporal(sky, NULL), OVERCAST_OK);
}

/* The whole pipeline on OpenGL ES 3.1, composited into a host's RGBA8 framebuffer: still,
 * moving and cut frames leave no GL error and draw clouds. */
static void test_gles(void)
{
    hgl_context *ctx = test_gl_context(HGL_GLES, 3, 1);
    if (!ctx)
        return;
    overcast_sky *sky = make_sky(24);
    GLuint colour, fbo;
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, W, H);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    unsigned char *px = malloc(PIXELS * 4);
    overcast_view v = view_of(field);
    /* The surfaceless context has no default framebuffer: refused, no GL error left. */
    CHECK_EQ_INT(overcast_render(sky, &v), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(overcast_last_error(sky), "view.target_framebuffer = 0: incomplete");
    CHECK_EQ_INT(glGetError(), GL_NO_ERROR);
    long lit = 0;
    for (int k = 0; k < 6 && sky; k++) {
        v = view_of(k < 3 ? field : flight_pose(k));
        v.target_framebuffer = fbo;
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        CHECK_EQ_INT(overcast_render(sky, &v), OVERCAST_OK);
        CHECK_EQ_INT(glGetError(), GL_NO_ERROR);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
        for (int i = 0; i < PIXELS; i++)
            lit += px[4 * i] > 8;
    }
    printf("GLES: 6 frames (still, moving) composited, %ld of %d pixels lit by clouds\n", lit,
           6 * PIXELS);
    CHECK(lit > PIXELS / 2);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &colour);
    free(px);
    overcast_destroy(sky);
    hgl_destroy(ctx);
}

int main(void)
{
    hgl_context *ctx = test_gl_context(HGL_GL_CORE, 4, 3);
    if (!ctx)
        return check_summary("test_temporal");
    overcast_sky *sky = make_sky(32), *fine = make_sky(256);
    if (sky && fine) {
        test_bad_settings(sky);
        test_exact_mean(sky);
        test_cut(sky);
        test_flicker(sky);
        test_switch(sky);
        test_convergence(sky, fine);
        test_flight(sky, fine);
        test_wind(sky, fine);
        test_interleave_mean(2, 4);
        test_interleave_mean(4, 2);
        test_interleave_flight(fine);
        test_clear_skip();
    }
    overcast_destroy(sky);
    overcast_destroy(fine);
    hgl_destroy(ctx);
    test_gles();
    return check_summary("test_temporal");
}
