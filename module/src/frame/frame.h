/*
 * frame.h - from a host's view to what the GPU gets: the camera pose in ECEF (double), the
 * anchor frame and its osculating sphere, and the frame constants in float, all camera-relative.
 *
 * Precision plan (DESIGN.md, "Frames and units"): ECEF positions exist only here, in double.
 * The GPU sees the camera at its origin; directions in the anchor's East-North-Up axes; the
 * planet as the unit vector `planet_up` from the sphere centre to the camera plus the camera's
 * height above the sphere (a small number, subtracted in double here, never on the GPU); and
 * world-anchored coordinates as the camera's ECEF position folded modulo each texture period
 * (in double, here) plus the camera-relative offset turned into ECEF axes.
 *
 * World-anchored coordinates use ECEF axes, not the anchor's ENU axes, on purpose: two anchors
 * 10 km apart are rotated 0.09 deg against each other, which at 100 km from the camera would
 * move a noise feature by 160 m at the re-centre. In ECEF axes the coordinate of a point does
 * not depend on the anchor at all, so a re-centre changes no cloud.
 */
#ifndef OVERCAST_FRAME_H
#define OVERCAST_FRAME_H

#include "core/core.h"
#include "gl/interface.h"
#include "overcast_geo.h"

#include <cglm/types.h>
#include <stddef.h>

/* The anchor re-centres when the camera is farther than this from it, horizontally (metres).
 * Within it the osculating sphere stays within 4 cm of the ellipsoid at the camera
 * (s^2/2 (1/M - 1/N) at 45 deg latitude), and anchor-ENU offsets of the camera stay small. */
#define OVC_ANCHOR_RECENTRE_M 10000.0

/* The anchor frame: a local East-North-Up frame near the camera and its osculating sphere. */
typedef struct ovc_anchor {
    bool valid;
    ovc_geo_enu_frame enu;            /* origin on the ellipsoid below the camera at re-centre */
    double sphere_centre_ecef[3];     /* osculating sphere at the origin */
    double sphere_radius_m;           /* its radius: the mean radius of curvature sqrt(M N) */
    unsigned recentres;               /* how many times the anchor moved (the first set counts) */
} ovc_anchor;

typedef struct ovc_frame {
    /* CPU, double. */
    double camera_ecef[3];
    double camera_to_ecef[9];         /* row-major; columns right, up, backward */
    double latitude_deg, longitude_deg, height_m;
    double time_s;

    /* GPU, float: what the uniform block will carry. */
    float camera_to_anchor[9];        /* row-major rotation, eye axes -> anchor ENU axes */
    float inv_projection[16];         /* column-major, clip -> eye */
    float viewport[4];                /* x, y, width, height */
    float planet_up[3];               /* anchor ENU, unit: sphere centre -> camera */
    float height_above_sphere_m;      /* |camera - centre| - radius, formed in double */
    float planet_radius_m;            /* the anchor sphere's radius */
    float anchor_to_ecef[9];          /* row-major rotation, anchor ENU -> ECEF axes */
    float noise_origin_m[3];          /* camera ECEF folded modulo OVC_NOISE_PERIOD_M */
    float map_origin_m[3];            /* camera ECEF folded modulo OVC_MAP_PERIOD_M */
    float camera_anchor_m[3];         /* the camera in the anchor frame (ENU of its origin) */
} ovc_frame;

/* The C mirror of lib/frame.glsl's std140 block OvcFrame (field for field, same names; a
 * std140 mat3 is three vec4 columns). test_interface compares every offset with what the
 * driver reports. */
typedef struct ovc_frame_block {
    mat4 inv_projection;           /* clip -> eye, column-major */
    vec4 camera_to_anchor[3];      /* eye axes -> anchor ENU axes, columns */
    vec4 anchor_to_ecef[3];        /* anchor ENU axes -> ECEF axes, columns */
    vec4 viewport;                 /* x, y, width, height, pixels */
    vec3 planet_up;                /* unit, sphere centre -> camera, anchor ENU */
    float camera_height_m;         /* above the anchor sphere, formed in double */
    vec3 noise_origin_m;           /* camera ECEF folded modulo the noise period */
    float planet_radius_m;         /* the anchor sphere's radius */
    vec3 map_origin_m;             /* camera ECEF folded modulo the map period */
    float pad0;
    vec3 camera_anchor_m;          /* the camera in the anchor frame */
    float pad1;
} ovc_frame_block;

_Static_assert(offsetof(ovc_frame_block, camera_to_anchor) == 64, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, anchor_to_ecef) == 112, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, viewport) == 160, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, planet_up) == 176, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, camera_height_m) == 188, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, noise_origin_m) == 192, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, map_origin_m) == 208, "std140 OvcFrame");
_Static_assert(offsetof(ovc_frame_block, camera_anchor_m) == 224, "std140 OvcFrame");
_Static_assert(sizeof(ovc_frame_block) == 240, "std140 OvcFrame");

/* Where this frame samples (the seed's unified TAA; temporal.c chooses it, the cloud pass
 * uses it): the pixel-area offset of the N-rooks set, the volumetric frame segment, the
 * blue noise's shifts, and under reduced-rate marching the texel of every interleave x
 * interleave block that this frame marches. */
typedef struct ovc_jitter {
    float rooks[2];         /* this texel visit's N-rooks offset, 0..1 */
    int segment;            /* visit v mod M */
    int window;             /* M: visits of each texel in the window (1 without TAA) */
    float noise_phase[2];   /* R2-sequence shifts of the blue noise, primary and light march */
    int interleave;         /* b: 1 marches every texel, 2 one in 4, 4 one in 16 */
    int offset[2];          /* the texel of each b x b block marched this frame, 0..b-1 */
} ovc_jitter;

/* Lays the frame constants out as the uniform block. */
void ovc_frame_block_fill(const ovc_frame *f, ovc_frame_block *out);

/* Checks every field of a view; on failure writes a message naming the field and value. */
overcast_status ovc_view_check(const overcast_view *view, overcast_message *msg);

/* The camera's position (ECEF) and camera-to-ECEF rotation (row-major) of a checked view. */
overcast_status ovc_view_pose(const overcast_view *view, double ecef[3], double rotation[9],
                              overcast_message *msg);

/* Advances `anchor` for a camera at `camera_ecef`: sets it on first use and re-centres it
 * when the camera is more than OVC_ANCHOR_RECENTRE_M from its origin horizontally. Returns
 * true when it moved. */
bool ovc_anchor_follow(ovc_anchor *anchor, const double camera_ecef[3]);

/* Fills the frame constants of a checked view for `anchor` (which must be valid). */
overcast_status ovc_frame_build(const overcast_view *view, const ovc_anchor *anchor,
                                ovc_frame *out, overcast_message *msg);

/* The unit vector toward azimuth/elevation (degrees, azimuth clockwise from true north) in the
 * local horizon frame at (lat, lon), turned into the anchor's ENU axes. */
void ovc_frame_direction(const ovc_anchor *anchor, double lat_deg, double lon_deg,
                         double azimuth_deg, double elevation_deg, double out_anchor[3]);

#endif
