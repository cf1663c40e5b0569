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
// Reduced-rate marching (interleave b > 1): frame j marched only the texel o_j of every
// b x b block, and its ring layer holds those texels (the target's size over b). A frame that
// saw this view adds its texel where o_j is this texel's place in its block (so a still view
// gets the exact mean of each texel's M = N / b^2 visits); a reprojected frame adds its
// marched texels near the reprojected point with tent weights (1 - |dx|/r)(1 - |dy|/r), dx
// and dy in target texels, r = max(1, b / 2) (r^2 / b^2 of a texel's weight per frame on
// average: a window of b^2 frames gives each texel r^2 samples' weight, blurring a moving
// view by at most r texels). Where the window gives a texel less than OVC_MIN_WEIGHT (after
// a cut, or newly seen), this frame's spatial estimate fills the rest: the bilinear
// interpolation of its own marched texels, which holds nothing from another view, so nothing
// smears.
// Units: metres, seconds; radiance as the cloud pass.

#include "temporal/temporal.glsl"
#include "model/density.glsl"

layout(local_size_x = OVC_GROUP_SIDE, local_size_y = OVC_GROUP_SIDE) in;
layout(binding = OVC_UNIT_TAA_RING) uniform highp sampler2DArray u_ring;  // the window's frames
layout(binding = OVC_UNIT_TAA_DISTANCE_RING) uniform highp sampler2DArray u_distance_ring;
layout(rgba16f, binding = OVC_IMAGE_TAA_OUTPUT) writeonly uniform highp image2D u_output;
layout(r32f, binding = OVC_IMAGE_TAA_DISTANCE) writeonly uniform highp image2D u_distance;

// The Bayer orders of temporal.c, inverted: the frame (mod b^2) that marches each place of a
// block, by row.
const int OVC_BAYER2[4] = int[4](0, 2, 3, 1);
const int OVC_BAYER4[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

// Below this total weight of the window's samples, this frame's spatial estimate fills in.
const float OVC_MIN_WEIGHT = 0.25;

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

    // A still view (every frame of the window saw this view): the mean of this texel's own
    // visits, read as they are. Ring layer j holds the frames k = j (mod window), and the
    // window is whole rounds of b^2 frames, so the visits of the texel at place `place` of its
    // block are the layers q + b^2 v, q its index in the Bayer order (temporal.c).
    if (ovc_temporal.all_same_view != 0) {
        int blocks = b * b, q = b == 4 ? OVC_BAYER4[place.y * 4 + place.x]
                              : b == 2 ? OVC_BAYER2[place.y * 2 + place.x] : 0;
        vec4 mean = vec4(0.0);
        float visits = 0.0;
        for (int j = q; j < OVC_TAA_MAX_FRAMES; j += blocks) {
            if (j >= n)
                break;
            if (ovc_temporal.frames[j].in_window == 0)
                continue;
            mean += texelFetch(u_ring, ivec3(cell, j), 0);
            visits += 1.0;
        }
        imageStore(u_output, ij, visits > 0.0 ? mean / visits : c0);
        return;
    }

    // This frame's neighbourhood: mean and standard deviation in YCoCg + T.
    vec4 m1 = vec4(0.0), m2 = vec4(0.0);
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            vec4 c = fetch(nearest_now + ivec2(x, y), current, sub);
            vec4 v = vec4(rgb_to_ycocg(c.rgb), c.a);
            m1 += v;
            m2 += v * v;
        }
    m1 /= 9.0;
    vec4 extent = ovc_temporal.clip_gamma * sqrt(max(m2 / 9.0 - m1 * m1, vec4(0.0)));

    // The point, and the wind velocity of the layer it lies in (anchor axes, m/s).
    vec2 window_pos = ovc_frame.viewport.xy + (vec2(ij) + 0.5) / vec2(size) * ovc_frame.viewport.zw;
    vec3 d = camera_ray(window_pos);
    vec3 p = z * d, wind = vec3(0.0);
    if (z > 0.0) {
        vec2 foot;
        float a = cloud_altitude(p, foot);
        for (int i = 0; i < ovc_layer_count; i++)
            if (layer_fraction(i, a) >= 0.0)
                wind = (transpose(ovc_frame.anchor_to_ecef) * ovc_layer[i].wind_dir) *
                       ovc_temporal.wind_speed_mps[i];
    }

    float radius = max(1.0, 0.5 * float(b)); // the tent's, target texels
    vec4 sum = marched ? c0 : vec4(0.0);
    float count = marched ? 1.0 : 0.0;
    for (int j = 0; j < OVC_TAA_MAX_FRAMES; j++) {
        if (j >= n || j == current || ovc_temporal.frames[j].in_window == 0)
            continue;
        ivec2 oj = ovc_temporal.frames[j].block_offset;
        if (!reproject || ovc_temporal.frames[j].same_view != 0) {
            if (all(equal(place, oj))) {
                sum += texelFetch(u_ring, ivec3(cell, j), 0);
                count += 1.0;
            }
            continue;
        }
        float dt = ovc_temporal.frames[j].seconds_ago;
        vec3 q = z > 0.0 ? p + ovc_temporal.frames[j].camera_delta_m - wind * dt : d;
        vec3 eye = vec3(dot(ovc_temporal.frames[j].to_eye_row0, q),
                        dot(ovc_temporal.frames[j].to_eye_row1, q),
                        dot(ovc_temporal.frames[j].to_eye_row2, q));
        vec4 clip = ovc_temporal.frames[j].projection * vec4(eye, z > 0.0 ? 1.0 : 0.0);
        if (!(clip.w > 0.0)) // behind frame j's camera, or not a number
            continue;
        vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
            continue;
        // Frame j's marched texels around the point, in its ring's lattice.
        vec2 tj = (uv * vec2(size) - 0.5 - vec2(oj)) / float(b);
        vec4 h;
        float weight = 1.0;
        ivec2 nearest;
        if (b == 1) {
            h = bilinear(tj, j, sub);
            nearest = clamp(ivec2(floor(tj + 0.5)), ivec2(0), sub - 1);
        } else {
            nearest = ivec2(floor(tj + 0.5));
            vec2 off = abs(tj - vec2(nearest)) * float(b) / radius; // in tent radii
            weight = max(1.0 - off.x, 0.0) * max(1.0 - off.y, 0.0);
            if (weight <= 0.0 || any(lessThan(nearest, ivec2(0))) ||
                any(greaterThanEqual(nearest, sub)))
                continue;
            h = texelFetch(u_ring, ivec3(nearest, j), 0);
        }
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
        sum += weight * vec4(ycocg_to_rgb(v.xyz), v.w);
        count += weight;
    }
    if (count < OVC_MIN_WEIGHT) { // too little history here: this frame's estimate fills in
        sum += (OVC_MIN_WEIGHT - count) * c0;
        count = OVC_MIN_WEIGHT;
    }
    imageStore(u_output, ij, sum / count);
}
