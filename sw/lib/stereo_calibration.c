/* The firmware's side of the calibration block (stereo_calibration.h); the
 * host tools compile this file too, so both convert the same way. */
#include "lib/stereo_calibration.h"

#include <stddef.h>

int stereo_calib_valid(const stereo_calib_t *c, uint32_t max_width, uint32_t max_height) {
    return c->magic == STEREO_CALIB_MAGIC && c->version == STEREO_CALIB_VERSION && c->width >= 1 &&
           c->height >= 1 && c->width <= max_width && c->height <= max_height &&
           (c->dist_coeffs == 4 || c->dist_coeffs == 5 || c->dist_coeffs == 8);
}

/* floor(v * 2^frac) in a 32-bit two's-complement word (ap_fixed's AP_TRN, AP_WRAP). */
int32_t stereo_fixed_word(double v, int frac) {
    double scaled = v;
    for (int i = 0; i < frac; ++i) scaled *= 2.0;
    const double span = 4294967296.0;
    /* Bring it into (-2^63, 2^63) for the conversion; the word keeps its low 32 bits anyway. */
    while (scaled >= 9.0e18) scaled -= span * 1048576.0;
    while (scaled <= -9.0e18) scaled += span * 1048576.0;
    int64_t t = (int64_t)scaled; /* towards zero */
    if ((double)t > scaled) --t;  /* towards minus infinity */
    return (int32_t)(uint32_t)(uint64_t)t;
}

/* iR = inv(P[:, 0:3] R) by the adjugate; returns 0 when singular. */
static int inverse_of_product(const double p[12], const double r[9], double ir[9]) {
    double m[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[3 * i + j] = p[4 * i] * r[j] + p[4 * i + 1] * r[3 + j] + p[4 * i + 2] * r[6 + j];
    const double a[9] = {m[4] * m[8] - m[5] * m[7], m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
                         m[5] * m[6] - m[3] * m[8], m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
                         m[3] * m[7] - m[4] * m[6], m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3]};
    const double det = m[0] * a[0] + m[1] * a[3] + m[2] * a[6];
    if (det == 0.0) return 0;
    for (int i = 0; i < 9; ++i) ir[i] = a[i] / det;
    return 1;
}

int stereo_rectify_words(const stereo_camera_t *cam, uint32_t dist_coeffs, int ir_frac, int32_t camera[9],
                         int32_t dist[8], int32_t ir[9]) {
    double inv[9];
    if (!inverse_of_product(cam->p, cam->r, inv)) return 0;
    for (int i = 0; i < 9; ++i) {
        camera[i] = stereo_fixed_word(cam->k[i], 20);
        ir[i] = stereo_fixed_word(inv[i], ir_frac);
    }
    for (uint32_t i = 0; i < 8; ++i) dist[i] = i < dist_coeffs ? stereo_fixed_word(cam->dist[i], 20) : 0;
    return 1;
}
