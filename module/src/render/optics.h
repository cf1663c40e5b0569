/*
 * optics.h - the phase function's parameters the renderer computes on the CPU: the
 * Jendersie-d'Eon fit of its HG + Draine blend for a droplet diameter. The phase functions
 * themselves are GLSL (render/phase.glsl); their double twins, which tests compare them with,
 * are in tests/twins/optics.h.
 */
#ifndef OVERCAST_OPTICS_H
#define OVERCAST_OPTICS_H

/* The four parameters of Jendersie & d'Eon's HG + Draine blend. */
typedef struct ovc_jd_params {
    double g_hg;
    double g_d;
    double alpha;
    double w;      /* weight of the Draine lobe */
} ovc_jd_params;

/* Smallest and largest droplet diameter of the published fit used here, micrometres. */
#define OVC_JD_DIAMETER_MIN_UM 5.0
#define OVC_JD_DIAMETER_MAX_UM 50.0

/* Jendersie & d'Eon 2023, the fit for 5 <= d <= 50 um (droplet diameter d in micrometres).
 * Diameters outside the range are clamped to it: the paper's other ranges do not join this one
 * continuously, and cloud droplets are 5-50 um. */
ovc_jd_params ovc_jd_fit(double diameter_um);

/* The mean cosine (asymmetry) of phase kind `kind` (interface.h OVC_PHASE_*) with the
 * parameters render/phase.glsl's phase_kind takes: 0, g, (1 - w) g + w g2, or the HG +
 * Draine blend's (1 - w) g_hg + w g_d (1 + alpha (3 + 2 g_d^2) / 5) / (1 + alpha (1 + 2 g_d^2)
 * / 3) (Draine 2003, eq. 6). The multiple-scattering model's g (render/multiple.glsl). */
double ovc_phase_mean_cosine(int kind, const float params[4]);

#endif
