// math_eval.comp.glsl - evaluates the shaders' math functions over a buffer of arguments, so
// that tests compare each GLSL function with its double-precision C twin (module/src/optics.c,
// geometry.c) on every GL and GLES driver, as Bruneton's CPU-vs-GPU tests do.
//
//   out[i] = f(args[i])  with f chosen by u_function:
//     0  phase_hg(args.x = u, args.y = g)                      1/sr
//     1  phase_draine(u, g, args.z = alpha)                    1/sr
//     2  phase_jd(u, u_jd)                                     1/sr
//     3  step_scattering(args.x = S, args.y = sigma_t, args.z = dt)   radiance
//     4  ray_sphere(d = args.xyz, up = args2.xyz, h = args.w, r = args2.w).x: t_near   m
//     5  the same, .y: t_far                                                        m
//        (a miss gives -1 for code 4 and -2 for code 5: OVC_RAY_MISS, t_far < t_near)
//     6  octave_sum(u = args.x, tau = args.y, u_kind, u_jd as the phase parameters, u_octaves)
//     7  two_stream(w = args.x, g = args.y, mu0 = args.z, t = args.w, tau* = u_octaves.x,
//        ground = u_octaves.y, cover = u_octaves.w)[int(u_octaves.z)]   per unit E or L_sky
//
// Bindings (tests/support/kernels.h): OVC_TEST_SSBO_IN arguments (vec4 each),
// OVC_TEST_SSBO_OUT results (float each), OVC_TEST_SSBO_IN2 second arguments (vec4 each), read only by codes 4 and 5, so callers of codes 0-3 bind nothing there
// (no GL error on Mesa; accesses through an unbacked block are what the spec leaves undefined,
// and none happen).

#include "render/phase.glsl"
#include "tests/interface.glsl"
#include "render/integration.glsl"
#include "lib/ray_sphere.glsl"
#include "render/two_stream.glsl"

layout(local_size_x = OVC_TEST_GROUP) in;

layout(std430, binding = OVC_TEST_SSBO_IN) readonly buffer Arguments { vec4 args[]; };
layout(std430, binding = OVC_TEST_SSBO_OUT) writeonly buffer Results { float results[]; };
layout(std430, binding = OVC_TEST_SSBO_IN2) readonly buffer Arguments2 { vec4 args2[]; };

uniform int u_function;
uniform int u_count;
uniform vec4 u_jd;
uniform int u_kind;
uniform vec4 u_octaves;

void main()
{
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count)
        return;
    vec4 a = args[i];
    float r = 0.0;
    if (u_function == 0)
        r = phase_hg(a.x, a.y);
    else if (u_function == 1)
        r = phase_draine(a.x, a.y, a.z);
    else if (u_function == 2)
        r = phase_jd(a.x, u_jd);
    else if (u_function == 3)
        r = step_scattering(a.x, a.y, a.z);
    else if (u_function == 4 || u_function == 5) {
        vec4 a2 = args2[i];
        vec2 t = ray_sphere(a.xyz, a2.xyz, a.w, a2.w);
        r = u_function == 4 ? t.x : t.y;
    }
    else if (u_function == 6)
        r = octave_sum(a.x, a.y, u_kind, u_jd, u_octaves);
    else if (u_function == 7)
        r = two_stream(a.x, a.y, a.z, a.w, u_octaves.x, u_octaves.y, u_octaves.w)[int(u_octaves.z)];
    results[i] = r;
}
