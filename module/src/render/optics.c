/*
 * optics.c - the Jendersie & d'Eon 2023 fit of the HG + Draine phase function to Mie
 * scattering by cloud droplets ("An Approximate Mie Scattering Function for Fog and Cloud
 * Rendering", SIGGRAPH talks), the range 5-50 um; see optics.h.
 */
#include "render/optics.h"

#include "gl/interface.h"

#include <math.h>

ovc_jd_params ovc_jd_fit(double d)
{
    if (!(d >= OVC_JD_DIAMETER_MIN_UM))
        d = OVC_JD_DIAMETER_MIN_UM;
    if (d > OVC_JD_DIAMETER_MAX_UM)
        d = OVC_JD_DIAMETER_MAX_UM;
    ovc_jd_params p;
    p.g_hg = exp(-0.0990567 / (d - 1.67154));
    p.g_d = exp(-2.20679 / (d + 3.91029) - 0.428934);
    p.alpha = exp(3.62489 - 8.29288 / (d + 5.52825));
    p.w = exp(-0.599085 / (d - 0.641583) - 0.665888);
    return p;
}

double ovc_phase_mean_cosine(int kind, const float params[4])
{
    double g = params[0], g2 = params[1];
    switch (kind) {
    case OVC_PHASE_ISOTROPIC: return 0.0;
    case OVC_PHASE_HG: return g;
    case OVC_PHASE_TWO_LOBE_HG: return (1.0 - params[2]) * g + params[2] * g2;
    default: {
        double alpha = params[2], w = params[3];
        double draine = g2 * (1.0 + alpha * (3.0 + 2.0 * g2 * g2) / 5.0) /
                        (1.0 + alpha * (1.0 + 2.0 * g2 * g2) / 3.0);
        return (1.0 - w) * g + w * draine;
    }
    }
}
