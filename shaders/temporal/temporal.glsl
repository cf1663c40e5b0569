// temporal.glsl - the block and helpers of the temporal anti-aliasing pass
// (temporal/resolve.comp.glsl; C side module/src/temporal/temporal.c, overcast.h
// overcast_temporal).
//
// The window is a ring of the last N frames C_j, each with the camera it was rendered from.
// The result is their mean, each seen from this frame:
//   O = (1 / |V|) sum_{j in V} clip(R_j(C_j))
// R_j: frame j reprojected into this frame through this frame's cloud distance and frame j's
// camera (and the wind's drift since frame j); the identity when frame j saw exactly this
// view (then no clip either, so a still view's result is the exact mean of the N frames).
// clip: variance clipping to this frame's 3x3 neighbourhood. V: the frames since the last
// cut whose reprojection lands on frame j's image in front of its camera.
// Units: radiance as the cloud pass (relative to a sun of irradiance 1), metres, seconds.

#include "lib/frame.glsl"

struct OvcTaaFrame {
    mat4 projection;        // frame j's projection (column-major, eye -> clip)
    vec3 to_eye_row0;       // the rows of: current anchor axes -> frame j's eye axes
    float seconds_ago;      // from frame j to this frame, s
    vec3 to_eye_row1;
    int in_window;          // 1: frame j is in the window
    vec3 to_eye_row2;
    int same_view;          // 1: frame j saw this very view
    vec3 camera_delta_m;    // this camera - frame j's camera, current anchor axes, m
    float pad0;
    ivec2 block_offset;     // the texel of each b x b block that frame j marched
    int pad1;
    int pad2;
};

layout(std140, binding = OVC_UBO_TEMPORAL) uniform OvcTemporal {
    OvcTaaFrame frames[OVC_TAA_MAX_FRAMES];
    vec2 size_px;           // the cloud textures, px
    float clip_gamma;       // variance clipping half-width, standard deviations
    int window;             // N
    int current_layer;      // the ring layer of this frame
    int mode;               // OVC_TAA_*
    int interleave;         // b: a ring texel is the marched texel of a b x b block
    int all_same_view;      // 1: every frame of the window saw this very view
    vec4 wind_speed_mps;    // the wind of each cloud layer of OvcLayers, m/s
    int visits;             // M: the visits a moving view's history holds (interleave > 1)
    int pad0;
    int pad1;
    int pad2;
} ovc_temporal;

// RGB (premultiplied radiance) to YCoCg, where the clip box hugs colour better (Karis 2014).
vec3 rgb_to_ycocg(vec3 c)
{
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b,
                -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 ycocg_to_rgb(vec3 c)
{
    return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

// Clips h toward the centre of the box centre +- extent along the segment between them
// (Playdead's clip, as in Salvi's variance clipping): a history outside the box lands on its
// surface instead of being clamped per axis.
vec4 clip_to_box(vec4 h, vec4 centre, vec4 extent)
{
    vec4 v = h - centre;
    vec4 units = abs(v) / max(extent, vec4(1e-7));
    float m = max(max(units.x, units.y), max(units.z, units.w));
    return m > 1.0 ? centre + v / m : h;
}
