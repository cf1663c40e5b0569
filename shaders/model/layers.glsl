// layers.glsl - the cloud layers as the shaders see them: one std140 uniform block, filled by
// module/src/model/model.c (C mirror ovc_layers_block in model.h, every offset checked
// against the driver by tests/test_interface.c).
//
// A layer is a shell between base and top heights above the anchor's osculating sphere
// (frame.glsl), with its type rows in the height-gradient table, its extinction at density 1,
// its coverage and the calibrated threshold on the uniformised coverage field, and its wind.
//   height fraction   f = (altitude - base) / (top - base)
//   wind              noise coordinate of x at time t: fold(x) - v t (folded on the CPU), the
//                     displacement `wind_offset_m`; tops lean downwind by f * skew_m along
//                     `wind_dir`
// Mapped weather (ovc_weather_mapped = 1: a weather grid or regional layers,
// module/src/model/weather_map.h): every layer is a slot whose coverage, base, top and type
// rows vary over the globe and come from the weather map; base_m/top_m are then the slot's
// envelope (its lowest base and highest top in the map), and coverage, threshold, rows,
// extinction and dome are the map's, per point.
//   generation g  a map frame: q (anchor ENU) -> p = to_map q + anchor_in_map (map ENU);
//                 map-plane xy = R (p + (0, 0, R)).xy / |p + (0, 0, R)|, R = radius_m;
//                 texture coordinate xy * inv_extent (GL_REPEAT: the window is toroidal),
//                 clamped half a texel inside the window [window_min, window_min + N T]
//   layers        layer0 + slot: (coverage, base m, top m, row_lo); layer0 + 4: the slots'
//                 row_hi; drawn with `weight` (two generations blend during a transition)
// Units: metres, 1/m, dimensionless fractions.
// A program that reads the density is built in two variants (module/src/render/render.h):
// OVC_WEATHER_MAPPED 1 reads the slots, 0 (the default) the global layers; the C side uses
// the variant whose value equals ovc_weather_mapped.

#ifndef OVC_WEATHER_MAPPED
#define OVC_WEATHER_MAPPED 0
#endif

struct OvcLayer {
    float base_m;            // base height above the anchor sphere, m
    float top_m;             // top height, m
    float inv_thickness;     // 1 / (top - base), 1/m
    float coverage;          // 0..1
    float row_lo;            // the profile row range of the type map
    float row_hi;
    float extinction;        // at density 1, 1/m
    float threshold;         // coverage threshold on the uniformised field
    vec3 wind_offset_m;      // wind displacement of the noise coordinates (ECEF axes, folded), m
    float edge;              // width of the soft coverage edge, field units
    vec3 wind_dir;           // unit downwind direction, ECEF axes
    float skew_m;            // how far tops lean downwind, m
    vec2 map_drift_m;        // the coverage maps' wind drift since they were made, anchor
                             // east and north, m
    float map_texel_m;       // map texel size, m
    float map_half_m;        // map half extent, m
    int map_layer;           // the maps' array layer; with mapped weather also the weather
                             // slot this block layer draws (slots without cloud are left out)
    float dome;              // dome strength of the type (0 flat-topped sheet .. 1 heaped domes)
    float albedo;            // single-scattering albedo
    int uniform_slab;        // 1: a homogeneous slab (density 1 in the whole shell)
};

struct OvcWeatherGen {
    mat3 to_map;             // anchor ENU axes -> map frame ENU axes
    vec3 anchor_in_map_m;    // the anchor's origin in the map frame, m
    float radius_m;          // the map sphere's radius, m
    vec2 window_min_m;       // the window's south-west corner in the map plane, m
    float inv_extent;        // 1 / (N T), 1/m
    float weight;            // how much of this generation is drawn (0: none)
    int layer0;              // its first texture layer
};

layout(std140, binding = OVC_UBO_LAYERS) uniform OvcLayers {
    OvcLayer ovc_layer[OVC_MAX_LAYERS];
    int ovc_layer_count;     // how many layers are on
    int ovc_weather_mapped;  // 1: the layers are slots of the weather map
    float ovc_wmap_texel_m;  // the map's texel, m
    OvcWeatherGen ovc_wgen[2];
    vec4 ovc_calibration[10]; // g(k / 16), k = 0..16: water rows in [0..4], cirriform in [5..9]
    vec4 ovc_row_extinction[2]; // per profile row, 1/m (model.c ovc_row_extinction)
    vec4 ovc_row_dome[2];    // per profile row (model.c row_dome)
};
