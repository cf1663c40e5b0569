// temporal_resolve.comp.glsl - this frame's result: the mean of the window's frames, each
// reprojected into this frame (temporal.glsl gives the formula).
//
// For the texel centre's ray d and this frame's cloud distance z (0: clear sky, taken at
// infinity) the point is p = z d from the camera, in the current anchor axes; the matter
// there was at p - w dt_j at frame j (w the wind of the layer p lies in, from its altitude).
// Relative to frame j's camera that is q = p + delta_j - w dt_j, and frame j's clip position
// P_j R_j q gives the texel of C_j to read, bilinearly. Dropped: behind frame j's camera,
// off its image, or, where both frames are mostly cloud (T < 0.5) within 5 km, where frame
// j's distance there disagrees with |q| by more than 50 % + 500 m (the cloud was hidden or
// elsewhere;
// single frames' distances are noisy, so the test is loose and the clip does the fine
// work: rejecting on thin texels' distances dropped frames unevenly and made a moving view
// shimmer). Kept: clipped to this frame's 3x3
// neighbourhood, mean +- gamma sigma per channel in YCoCg + transmittance (Salvi 2016).
// A frame that saw this very view is read as it is. The sum runs in a fixed order in float,
// so a still view's result is the exact mean of its N frames.
// Reduced-rate marching (interleave b > 1): frame k marched only the texel o_k of every
// b x b block (its ring layer holds those texels, the target's size over b), and the result
// is a history H with a visit count n per texel, HZD-style, carried from frame to frame:
//   H' = H~ + (C - H~) / n',  n' = min(n~, cap - 1) + 1   where this frame marched the texel
//   H' = H~,                  n' = n~                     elsewhere
// H~, n~ the last history: read as it is when the last frame saw this very view (cap 2048:
// a still view averages every visit since it stood still, the exact mean to the half-float
// steps of the running sum), else reprojected through this frame's cloud distance (Catmull-Rom)
// and clipped to this frame's neighbourhood as above, its count held to the window's M visits
// (cap M), so that a moving view forgets what it no longer sees. Where there is no history
// (after a cut, off the last image), this frame's spatial estimate stands in (the bilinear
// interpolation of its own marched texels: nothing from another view, so nothing smears)
// with n' = 0, until the texel is marched.
// Units: metres, seconds; radiance as the cloud pass.

#include "temporal/temporal.glsl"
#include "model/density.glsl"

layout(local_size_x = OVC_GROUP_SIDE, local_size_y = OVC_GROUP_SIDE) in;
layout(binding = OVC_UNIT_TAA_RING) uniform highp sampler2DArray u_ring;  // the window's frames
layout(binding = OVC_UNIT_TAA_DISTANCE_RING) uniform highp sampler2DArray u_distance_ring;
layout(rgba16f, binding = OVC_IMAGE_TAA_OUTPUT) writeonly uniform highp image2D u_output;
layout(r32f, binding = OVC_IMAGE_TAA_DISTANCE) writeonly uniform highp image2D u_distance;
layout(binding = OVC_UNIT_TAA_HISTORY) uniform highp sampler2D u_history; // interleave > 1
layout(binding = OVC_UNIT_TAA_COUNT) uniform highp sampler2D u_count;
layout(rgba16f, binding = OVC_IMAGE_TAA_HISTORY) writeonly uniform highp image2D u_history_out;
layout(r32f, binding = OVC_IMAGE_TAA_COUNT) writeonly uniform highp image2D u_count_out;

// Texel p of ring layer `layer`, clamped to the layer (`sub` texels).
vec4 fetch(ivec2 p, int layer, ivec2 sub)
{
    return texelFetch(u_ring, ivec3(clamp(p, ivec2(0), sub - 1), layer), 0);
}

// Ring layer `layer` bilinearly at continuous texel coordinates t (texel centres at
// integers).
vec4 bilinear(vec2 t, int layer, ivec2 sub)
{
    ivec2 b = ivec2(floor(t));
    vec2 f = t - vec2(b);
    return mix(mix(fetch(b, layer, sub), fetch(b + ivec2(1, 0), layer, sub), f.x),
               mix(fetch(b + ivec2(0, 1), layer, sub), fetch(b + ivec2(1, 1), layer, sub), f.x),
               f.y);
}

// This frame's neighbourhood in ring layer `layer` around texel t: mean and standard
// deviation in YCoCg + T, as the clip box's centre and half-width.
void neighbourhood(ivec2 t, int layer, ivec2 sub, out vec4 centre, out vec4 extent)
{
    vec4 m1 = vec4(0.0), m2 = vec4(0.0);
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            vec4 c = fetch(t + ivec2(x, y), layer, sub);
            vec4 v = vec4(rgb_to_ycocg(c.rgb), c.a);
            m1 += v;
            m2 += v * v;
        }
    centre = m1 / 9.0;
    extent = ovc_temporal.clip_gamma * sqrt(max(m2 / 9.0 - centre * centre, vec4(0.0)));
}

// The wind velocity (anchor axes, m/s) of the layer the point p (camera-relative) lies in.
vec3 wind_at(vec3 p)
{
    vec3 wind = vec3(0.0);
    vec2 foot;
    float a = cloud_altitude(p, foot);
    for (int i = 0; i < ovc_layer_count; i++)
        if (layer_fraction(i, a) >= 0.0)
            wind = (transpose(ovc_frame.anchor_to_ecef) * ovc_layer[i].wind_dir) *
                   ovc_temporal.wind_speed_mps[i];
    return wind;
}

// Where the point seen along this frame's ray d at cloud distance z (0: the clear sky, at
// infinity) was on frame j's image, in [0, 1]^2, and q, the point from frame j's camera;
// false behind its camera or off its image.
bool reproject_to(int j, vec3 d, float z, out vec2 uv, out vec3 q)
{
    vec3 p = z * d;
    q = z > 0.0 ? p + ovc_temporal.frames[j].camera_delta_m -
                           wind_at(p) * ovc_temporal.frames[j].seconds_ago
                     : d;
    vec3 eye = vec3(dot(ovc_temporal.frames[j].to_eye_row0, q),
                    dot(ovc_temporal.frames[j].to_eye_row1, q),
                    dot(ovc_temporal.frames[j].to_eye_row2, q));
    vec4 clip = ovc_temporal.frames[j].projection * vec4(eye, z > 0.0 ? 1.0 : 0.0);
    uv = vec2(0.0);
    if (!(clip.w > 0.0)) // behind frame j's camera, or not a number
        return false;
    uv = clip.xy / clip.w * 0.5 + 0.5;
    return all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
}

// A full-size texture (the history or its count) bilinearly at uv.
vec4 history_at(highp sampler2D tex, vec2 uv, ivec2 size)
{
    vec2 t = uv * vec2(size) - 0.5;
    ivec2 b = ivec2(floor(t));
    vec2 f = t - vec2(b);
    ivec2 hi = size - 1;
    vec4 a00 = texelFetch(tex, clamp(b, ivec2(0), hi), 0);
    vec4 a10 = texelFetch(tex, clamp(b + ivec2(1, 0), ivec2(0), hi), 0);
    vec4 a01 = texelFetch(tex, clamp(b + ivec2(0, 1), ivec2(0), hi), 0);
    vec4 a11 = texelFetch(tex, clamp(b + ivec2(1, 1), ivec2(0), hi), 0);
    return mix(mix(a00, a10, f.x), mix(a01, a11, f.x), f.y);
}

// The history at uv with the Catmull-Rom spline (16 texels): resampled every frame, a moving
// view's history would blur frame after frame under bilinear weights; the cubic keeps it
// sharp (its overshoot is clipped with the rest).
vec4 history_cubic(vec2 uv, ivec2 size)
{
    vec2 t = uv * vec2(size) - 0.5;
    ivec2 b = ivec2(floor(t));
    vec2 f = t - vec2(b);
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec4 wx = vec4(w0.x, w1.x, w2.x, w3.x), wy = vec4(w0.y, w1.y, w2.y, w3.y);
    vec4 sum = vec4(0.0);
    ivec2 hi = size - 1;
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++)
            sum += wx[i] * wy[j] *
                   texelFetch(u_history, clamp(b + ivec2(i - 1, j - 1), ivec2(0), hi), 0);
    return sum;
}

// Reduced-rate marching's resolve (the header's history formula) for texel ij.
void resolve_history(ivec2 ij, ivec2 size, ivec2 sub, bool marched, vec4 c0, float z,
                     ivec2 nearest_now)
{
    vec4 h = c0;
    float n = 0.0, cap = 2048.0;
    if (ovc_temporal.mode != OVC_TAA_OFF && ovc_temporal.frames[1].in_window != 0) {
        if (ovc_temporal.frames[1].same_view != 0 || ovc_temporal.mode != OVC_TAA_UNIFIED) {
            // As it is: a still view, or the plain window (SLIDING_WINDOW, no reprojection),
            // which keeps the window's visits whatever moved.
            h = texelFetch(u_history, ij, 0);
            if (ovc_temporal.frames[1].same_view == 0)
                cap = float(max(ovc_temporal.visits, 1));
            n = min(texelFetch(u_count, ij, 0).r, cap);
        } else {
            vec2 window_pos = ovc_frame.viewport.xy +
                              (vec2(ij) + 0.5) / vec2(size) * ovc_frame.viewport.zw;
            vec2 uv;
            vec3 q;
            if (reproject_to(1, camera_ray(window_pos), z, uv, q)) {
                vec4 centre, extent;
                neighbourhood(nearest_now, 0, sub, centre, extent);
                vec4 hc = history_cubic(uv, size);
                vec4 v = clip_to_box(vec4(rgb_to_ycocg(hc.rgb), hc.a), centre, extent);
                // The cubic's overshoot, and the box's corners, can leave the valid range.
                h = vec4(max(ycocg_to_rgb(v.xyz), vec3(0.0)), clamp(v.w, 0.0, 1.0));
                cap = float(max(ovc_temporal.visits, 1));
                n = min(history_at(u_count, uv, size).r, cap);
            }
        }
    }
    if (marched) {
        n = min(n, cap - 1.0) + 1.0;
        h += (c0 - h) / n;
    } else if (n < 0.5) {
        h = c0; // no history: this frame's spatial estimate, counted as no visit
        n = 0.0;
    }
    imageStore(u_history_out, ij, h);
    imageStore(u_count_out, ij, vec4(floor(n + 0.5)));
    imageStore(u_output, ij, h);
}

void main()
{
    ivec2 ij = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(ovc_temporal.size_px);
    if (ij.x >= size.x || ij.y >= size.y)
        return;
    int n = ovc_temporal.window, current = ovc_temporal.current_layer;
    int b = ovc_temporal.interleave;
    ivec2 sub = (size + b - 1) / b, cell = ij / b, place = ij - cell * b;
    bool reproject = ovc_temporal.mode == OVC_TAA_UNIFIED;

    // This frame at this texel: its own sample where it marched it, else the spatial
    // estimate from its marched texels (ring texel t is target texel b t + o).
    ivec2 oc = ovc_temporal.frames[current].block_offset;
    bool marched = all(equal(place, oc));
    vec2 at = vec2(ij - oc) / float(b);
    ivec2 nearest_now = clamp(ivec2(floor(at + 0.5)), ivec2(0), sub - 1);
    vec4 c0 = marched ? fetch(cell, current, sub) : bilinear(at, current, sub);
    float z = texelFetch(u_distance_ring, ivec3(marched ? cell : nearest_now, current), 0).r;
    imageStore(u_distance, ij, vec4(z));

    if (b > 1) {
        resolve_history(ij, size, sub, marched, c0, z, nearest_now);
        return;
    }

    // Every texel marched every frame (b = 1): the window's mean. A still view (every frame
    // of the window saw this view) reads each frame as it is.
    vec4 sum = c0;
    float count = 1.0;
    if (ovc_temporal.all_same_view != 0) {
        for (int j = 0; j < OVC_TAA_MAX_FRAMES; j++) {
            if (j >= n || j == current || ovc_temporal.frames[j].in_window == 0)
                continue;
            sum += texelFetch(u_ring, ivec3(ij, j), 0);
            count += 1.0;
        }
        imageStore(u_output, ij, sum / count);
        return;
    }
    vec4 m1, extent;
    neighbourhood(ij, current, sub, m1, extent);
    vec2 window_pos = ovc_frame.viewport.xy + (vec2(ij) + 0.5) / vec2(size) * ovc_frame.viewport.zw;
    vec3 d = camera_ray(window_pos);
    for (int j = 0; j < OVC_TAA_MAX_FRAMES; j++) {
        if (j >= n || j == current || ovc_temporal.frames[j].in_window == 0)
            continue;
        if (!reproject || ovc_temporal.frames[j].same_view != 0) {
            sum += texelFetch(u_ring, ivec3(ij, j), 0);
            count += 1.0;
            continue;
        }
        vec2 uv;
        vec3 q;
        if (!reproject_to(j, d, z, uv, q))
            continue;
        vec2 tj = uv * vec2(size) - 0.5;
        vec4 h = bilinear(tj, j, sub);
        ivec2 nearest = clamp(ivec2(floor(tj + 0.5)), ivec2(0), sub - 1);
        // Depth mismatch, judged only where it means something: both texels mostly cloud
        // (T < 0.5; a thin texel's mean distance jumps between near and far wisps) and nearer
        // than 5 km (farther, steps are hundreds of metres long and the distance moves with
        // the jitter, while an aircraft's parallax there stays below a texel).
        float zj = texelFetch(u_distance_ring, ivec3(nearest, j), 0).r;
        float zq = length(q);
        if (c0.a < 0.5 && h.a < 0.5 && zj > 0.0 && z > 0.0 && min(zq, zj) < 5000.0 &&
            abs(zj - zq) > 0.5 * zq + 500.0)
            continue;
        vec4 v = clip_to_box(vec4(rgb_to_ycocg(h.rgb), h.a), m1, extent);
        sum += vec4(ycocg_to_rgb(v.xyz), v.w);
        count += 1.0;
    }
    imageStore(u_output, ij, sum / count);
}
