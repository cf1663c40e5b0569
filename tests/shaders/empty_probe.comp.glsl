// empty_probe.comp.glsl - test kernel (tests/test_density.c): empty-space skipping's bound.
// From each offset, along a horizontal direction, the run layer_empty_run allows in layer
// u_layer, and the largest base-shape density (the march's cloud test) at 32 points spread
// over that run: it must be 0 wherever the run is not.
//   in:  points[i] = (offset.xyz, direction angle in the horizontal plane, rad)
//   out: results[i] = (run m, largest density over it, -, -)

#include "model/density.glsl"
#include "tests/interface.glsl"

layout(local_size_x = OVC_TEST_GROUP) in;
layout(std430, binding = OVC_TEST_SSBO_IN) readonly buffer Points { vec4 points[]; };
layout(std430, binding = OVC_TEST_SSBO_OUT) writeonly buffer Results { vec4 results[]; };
uniform int u_count;
uniform int u_layer;

void main()
{
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count)
        return;
    vec3 o = points[i].xyz, d = vec3(cos(points[i].w), sin(points[i].w), 0.0);
    float run = layer_empty_run(u_layer, o, d), top = 0.0;
    for (int k = 0; k < 32 && run > 0.0; k++) {
        int layer;
        top = max(top, cloud_density_cheap(o + (float(k) + 0.5) / 32.0 * run * d, layer));
    }
    results[i] = vec4(run, top, 0.0, 0.0);
}
