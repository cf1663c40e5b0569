// maps_max.comp.glsl - the coarse max-coverage grid of the coverage maps, for empty-space
// skipping in the march (render/clouds.comp.glsl):
//
//   cell (I, J) of layer l = max u over the map texels (i, j) with
//                            OVC_MAPS_CELL I - 1 <= i <= OVC_MAPS_CELL (I + 1), same for j
//
// u the R channel (the uniformised coverage field) of model/weather_map.comp.glsl. The cell's
// own OVC_MAPS_CELL x OVC_MAPS_CELL texels and a border of one: every bilinear lookup of the
// maps inside the cell (footprint two texels) reads only texels of that range, so u <= the
// cell's value everywhere in it; indices beyond the map clamp to its edge texel, which is what
// the maps' mirrored wrap reads there. A layer of threshold theta has no cloud in a cell whose
// value is <= theta (density.glsl coverage_kappa is 0 there).
// Units: none (field values); one cell is OVC_MAPS_CELL map texels (2 km).

#include "lib/common.glsl"

layout(local_size_x = OVC_GROUP_SIDE, local_size_y = OVC_GROUP_SIDE) in;
layout(binding = OVC_UNIT_MAPS) uniform highp sampler2DArray u_maps;
layout(rgba16f, binding = OVC_IMAGE_MAPS) writeonly uniform highp image2DArray u_cells;

uniform int u_layer; // the array layer of the maps, and of the cells written

void main()
{
    ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
    ivec2 lo = cell * OVC_MAPS_CELL - 1, hi = (cell + 1) * OVC_MAPS_CELL;
    float top = 0.0;
    for (int j = lo.y; j <= hi.y; j++)
        for (int i = lo.x; i <= hi.x; i++) {
            ivec2 t = clamp(ivec2(i, j), ivec2(0), ivec2(OVC_MAP_SIZE - 1));
            top = max(top, texelFetch(u_maps, ivec3(t, u_layer), 0).r);
        }
    imageStore(u_cells, ivec3(cell, u_layer), vec4(top, 0.0, 0.0, 1.0));
}
