/*
 * overcast_truth.h - the ground truth: a progressive volumetric path tracer of a sky's cloud
 * field (truth/shaders/reference.comp.glsl) with true multiple scattering, for the benchmark,
 * the tests, and hosts that want to judge a setting against the truth. It is a library of
 * its own (overcast::truth, built with the project, not installed), not part of libovercast:
 * a host needs none of it to draw clouds, and it is slow (seconds per image on a GPU,
 * minutes on a CPU rasteriser). It traces the sky's own model, sun and lighting, so it links
 * the library's internals: link overcast::truth instead of overcast::overcast, never both.
 *
 * The method and its validation are in README.md ("Ground truth").
 */
#ifndef OVERCAST_TRUTH_H
#define OVERCAST_TRUTH_H

#include "overcast.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A traced image. */
typedef struct overcast_truth_image {
    int width, height;   /* the view's viewport */
    int samples;         /* paths per pixel */
    float *rgbt;         /* width x height x 4, rows from the bottom: mean radiance (RGB,
                            relative to a sun of irradiance 1), mean transmittance of the eye
                            ray (A) */
    float *std_error;    /* width x height: standard error of the mean luminance */
    long paths_cut;      /* pixels whose paths were still unfinished when the dispatch cap
                            (a guard against a hang) stopped the trace: must be 0 */
    long dispatches;     /* how many dispatches the trace took */
} overcast_truth_image;

/* Traces `samples` paths per pixel (1..2^20) of `view` at its full viewport resolution, with
 * the sky's layers, sun and lighting; `seed` picks the random sequence (the same seed gives
 * the same image). Paths persist between dispatches, each dispatch advancing every pixel's
 * path by at most a few thousand steps, so no driver's loop limit cuts a walk, however long;
 * no bounce cap either (Russian roulette only). Moves the
 * sky's anchor as a render of the view would; does not touch the TAA. Leaves the host's GL
 * state as it was. Free the image with overcast_truth_release.
 * Returns OVERCAST_OK, OVERCAST_INVALID_ARGUMENT (samples out of range, a bad view: named),
 * OVERCAST_OUT_OF_MEMORY, OVERCAST_SHADER_ERROR, OVERCAST_GL_ERROR (the results could not be
 * read back); on failure *out holds no memory. */
overcast_status overcast_truth_render(overcast_sky *sky, const overcast_view *view, int samples,
                                      uint32_t seed, overcast_truth_image *out);

/* overcast_truth_render with the paths ended after `max_order` scattering events (0: never,
 * the truth): 1 leaves the single-scattered light alone (the sun's next event at the first
 * collision, or at the first ground bounce), for decomposing an error into single and
 * multiple scattering. A truncated trace is no truth; the benchmark's --decompose uses it.
 * Returns what overcast_truth_render does, and OVERCAST_INVALID_ARGUMENT for max_order < 0. */
overcast_status overcast_truth_render_orders(overcast_sky *sky, const overcast_view *view,
                                             int samples, uint32_t seed, int max_order,
                                             overcast_truth_image *out);

/* Frees an image (with the sky's allocator) and zeroes it. */
void overcast_truth_release(overcast_sky *sky, overcast_truth_image *image);

#ifdef __cplusplus
}
#endif

#endif
