// shells.glsl - the pieces of a ray inside the cloud layers' shells: for each layer, the
// interval inside its top sphere (radius R + top) minus the interval inside its base sphere
// (R + base), both concentric with the anchor sphere: up to two pieces per layer, from
// ray_sphere.glsl (exact in float at Earth radius), clipped to [0, t_end] and sorted by start;
// layers that hold no cloud give none.
// The ray starts at a point of height h above the anchor sphere whose "up" (unit, from the
// sphere's centre) is `up`, in direction d (unit, anchor axes). Units: metres.

#include "lib/frame.glsl"
#include "model/layers.glsl"
#include "lib/ray_sphere.glsl"

const int OVC_MAX_SEGMENTS = 8; // pieces of a ray: two per layer

int shell_segments(vec3 d, vec3 up, float h, float t_end, out vec2 seg[OVC_MAX_SEGMENTS],
                   out int layer_of[OVC_MAX_SEGMENTS])
{
    float r = ovc_frame.planet_radius_m;
    int count = 0;
    for (int i = 0; i < ovc_layer_count; i++) {
#if !OVC_WEATHER_MAPPED
        // Empty-space skipping, a whole layer: a shaped layer of coverage 0 has no density
        // anywhere (coverage_kappa is 0), so its shell is not marched at all. (Mapped slots
        // without a cloudy texel are left out of the block on the CPU.)
        if (ovc_layer[i].uniform_slab == 0 && ovc_layer[i].coverage <= 0.0)
            continue;
#endif
        float base = ovc_layer[i].base_m, top = ovc_layer[i].top_m;
        vec2 tt = ray_sphere(d, up, h - top, r + top);
        if (!ray_sphere_hit(tt) || tt.y <= 0.0)
            continue;
        vec2 inside = vec2(max(tt.x, 0.0), min(tt.y, t_end));
        vec2 tb = ray_sphere(d, up, h - base, r + base);
        vec2 pieces[2];
        int n = 0;
        if (!ray_sphere_hit(tb) || tb.y <= inside.x || tb.x >= inside.y) {
            pieces[n++] = inside;
        } else {
            if (tb.x > inside.x)
                pieces[n++] = vec2(inside.x, tb.x);
            if (tb.y < inside.y)
                pieces[n++] = vec2(tb.y, inside.y);
        }
        for (int k = 0; k < 2; k++) {
            if (k >= n || pieces[k].y <= pieces[k].x || count >= OVC_MAX_SEGMENTS)
                continue;
            int j = count++;
            while (j > 0 && seg[j - 1].x > pieces[k].x) {
                seg[j] = seg[j - 1];
                layer_of[j] = layer_of[j - 1];
                j--;
            }
            seg[j] = pieces[k];
            layer_of[j] = i;
        }
    }
#if OVC_WEATHER_MAPPED
    // Weather map slots may overlap in height: overlapping pieces merge into one, named by the
    // thinner slot's layer. (Plain layers are disjoint; their variant has no such loop.)
    int merged = 0;
    for (int s = 0; s < OVC_MAX_SEGMENTS; s++) {
        if (s >= count)
            break;
        if (merged > 0 && seg[s].x < seg[merged - 1].y) {
            int a = layer_of[merged - 1], b = layer_of[s];
            seg[merged - 1].y = max(seg[merged - 1].y, seg[s].y);
            if (ovc_layer[b].top_m - ovc_layer[b].base_m < ovc_layer[a].top_m - ovc_layer[a].base_m)
                layer_of[merged - 1] = b;
        } else {
            seg[merged] = seg[s];
            layer_of[merged] = layer_of[s];
            merged++;
        }
    }
    return merged;
#else
    return count;
#endif
}
