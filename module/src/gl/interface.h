/*
 * interface.h - every number the library's C code and its GLSL share, written once.
 *
 * C includes this header; the build turns it into the shaders' prelude
 * (cmake/embed_shaders.cmake writes it line for line as the generated piece "interface.glsl",
 * which the loader puts after #version in every program, so a compile error in it names the
 * line of this file). So this file holds only comments, the include guard and lines of the
 * form `#define OVC_NAME value` whose value is a literal both languages read alike (an
 * integer, or a float with a decimal point). scripts/check-interface (the test
 * interface_once) fails when one of these numbers is written again elsewhere.
 */
#ifndef OVERCAST_INTERFACE_H
#define OVERCAST_INTERFACE_H

/* ---- uniform blocks (std140), binding points --------------------------------------------- */
#define OVC_UBO_FRAME 0          /* OvcFrame, lib/frame.glsl: the camera and the planet */
#define OVC_UBO_LAYERS 1         /* OvcLayers, model/layers.glsl: the cloud layers */
#define OVC_UBO_RENDER 2         /* OvcRender, render/lighting.glsl: light and march */
#define OVC_UBO_TEMPORAL 3       /* OvcTemporal, temporal/temporal.glsl: the TAA window */
#define OVC_UBO_COUNT 4

/* ---- texture units: each unit has one sampler type in every program ---------------------- */
#define OVC_UNIT_NOISE_BASE 0        /* sampler3D: 128^3 Perlin-Worley and Worley fBm */
#define OVC_UNIT_NOISE_DETAIL 1      /* sampler3D: 32^3 Worley fBm */
#define OVC_UNIT_NOISE_CURL 2        /* sampler2D: 128^2 curl vectors */
#define OVC_UNIT_PROFILE 3           /* sampler2D: the height-gradient table */
#define OVC_UNIT_MAPS 4              /* sampler2DArray: coverage and type maps, per layer */
#define OVC_UNIT_HOST_DEPTH 5        /* sampler2D: the host's depth texture */
#define OVC_UNIT_BLUE_NOISE 6        /* sampler2D: four channels of blue noise */
#define OVC_UNIT_TAA_RING 7          /* sampler2DArray: the TAA window's radiance */
#define OVC_UNIT_TAA_DISTANCE_RING 8 /* sampler2DArray: the TAA window's cloud distance */
#define OVC_UNIT_CLOUDS 9            /* sampler2D: the resolved clouds (the composite) */
#define OVC_UNIT_WEATHER_MAP 10      /* sampler2DArray: the geographic weather map, 2 generations */
#define OVC_UNIT_MAPS_MAX 11         /* sampler2DArray: the maps' coarse max-coverage cells */
#define OVC_UNIT_TAA_HISTORY 12      /* sampler2D: the reduced-rate TAA's history (last result) */
#define OVC_UNIT_TAA_COUNT 13        /* sampler2D: its visits per texel */
#define OVC_UNIT_COUNT 14

/* ---- image units (each program binds its own; values may repeat across programs) --------- */
#define OVC_IMAGE_CLOUD_RADIANCE 0   /* rgba16f image2D: the cloud pass's radiance */
#define OVC_IMAGE_CLOUD_DISTANCE 1   /* r32f image2D: the cloud pass's distance */
#define OVC_IMAGE_TAA_OUTPUT 0       /* rgba16f image2D: the resolved radiance */
#define OVC_IMAGE_TAA_DISTANCE 1     /* r32f image2D: this frame's distance */
#define OVC_IMAGE_NOISE 0            /* rgba8 image3D or image2D: a noise texture being made */
#define OVC_IMAGE_MAPS 0             /* rgba16f image2DArray: the maps (or their cells) being made */
#define OVC_IMAGE_DEBUG 0            /* rgba32f image2D: a debug slice */
#define OVC_IMAGE_TAA_HISTORY 2      /* rgba16f image2D: the reduced-rate TAA's new history */
#define OVC_IMAGE_TAA_COUNT 3        /* r32f image2D: its visits per texel */
#define OVC_IMAGE_COUNT 4

/* ---- sizes ----------------------------------------------------------------------------------- */
#define OVC_MAX_LAYERS 4             /* equals OVERCAST_MAX_LAYERS (checked in C) */
#define OVC_TAA_MAX_FRAMES 32        /* the largest TAA window */
#define OVC_MAX_LIGHT_STEPS 64       /* samples toward the sun, at most */
#define OVC_PROFILE_ROWS 8           /* rows of the height-gradient table */
#define OVC_PROFILE_SAMPLES 128      /* height samples per row */
#define OVC_BLUE_NOISE_SIDE 64       /* blue-noise tile, texels */
#define OVC_GROUP_SIDE 8             /* compute work groups of 2D passes: 8 x 8 */
#define OVC_NOISE_GROUP_SIDE 4       /* work groups of the 3D noise passes: 4 x 4 x 4 */
#define OVC_NOISE_BASE_SIZE 128      /* texels along each axis */
#define OVC_NOISE_DETAIL_SIZE 32
#define OVC_NOISE_CURL_SIZE 128
#define OVC_CALIBRATION_STEPS 16     /* the coverage calibration's steps (model.h) */
#define OVC_WMAP_GEN_LAYERS 5        /* weather map texture layers per generation */
#define OVC_MAP_SIZE 512             /* coverage/type map texels per side (model.h) */
#define OVC_MAPS_CELL 4              /* map texels per side of a max-coverage cell (2 km) */
#define OVC_MAPS_CELLS 128           /* cells per side: OVC_MAP_SIZE / OVC_MAPS_CELL */

/* ---- periods of the world-anchored coordinates, metres ------------------------------------- */
#define OVC_NOISE_PERIOD_M 8192.0    /* the base noise tile */
#define OVC_DETAIL_PERIOD_M 1024.0   /* the detail noise tile */
#define OVC_MAP_PERIOD_M 1048576.0   /* the procedural coverage/type field */

/* ---- codes ----------------------------------------------------------------------------------- */
/* Phase function kinds of render/phase.glsl phase_kind. */
#define OVC_PHASE_ISOTROPIC 0
#define OVC_PHASE_HG 1
#define OVC_PHASE_TWO_LOBE_HG 2
#define OVC_PHASE_HG_DRAINE 3        /* Jendersie-d'Eon and the hand-set HG + Draine blend */
/* Multiple-scattering models of render/multiple.glsl: the values of
 * overcast_multiple_scattering (checked in C). */
#define OVC_MS_OCTAVES 1
#define OVC_MS_TWO_STREAM 2
#define OVC_MS_TWO_STREAM_SERIES 3
/* TAA modes: the values of overcast_taa_mode (checked in C). */
#define OVC_TAA_UNIFIED 1
#define OVC_TAA_SLIDING_WINDOW 2
#define OVC_TAA_OFF 3
/* How the cloud pass reads the host's depth: none, or the values of overcast_depth_kind. */
#define OVC_DEPTH_NONE (-1)
#define OVC_DEPTH_GL 0
#define OVC_DEPTH_ZERO_TO_ONE 1
#define OVC_DEPTH_LOGARITHMIC 2

#endif
