/*
 * truth_interface.h - the numbers the tracer's C code (reference.c) and its GLSL
 * (truth/shaders/) share, written once; the build turns this file into the includable
 * "truth/interface.glsl" line for line, as it does gl/interface.h for the library. Only
 * comments, the include guard and `#define OVC_NAME literal` lines.
 */
#ifndef OVERCAST_TRUTH_INTERFACE_H
#define OVERCAST_TRUTH_INTERFACE_H

#define OVC_TRUTH_SSBO_ACCUM 0       /* vec4 per pixel: radiance sum, transmittance sum */
#define OVC_TRUTH_SSBO_MOMENTS 1     /* float per pixel: the luminance-squared sum */
#define OVC_TRUTH_SSBO_PATHS 2       /* OvcPath per pixel: the path in flight, between dispatches */
#define OVC_TRUTH_SSBO_ACTIVE 3      /* uint: pixels with work left after a dispatch */
#define OVC_TRUTH_PATH_BYTES 128    /* sizeof OvcPath (std430) */
#define OVC_TRUTH_STEPS 1024         /* tentative collisions a pixel's path takes per dispatch */

#endif
