/*
 * The stereo calibration block: what `stereovp calibrate --params FILE`
 * writes and the xf_stereo firmware reads from its `calib` buffer. Plain C99,
 * shared by the host tool (tools/calibrate.cpp) and the firmware, so both
 * agree on it. Little endian, doubles are IEEE 754 binary64, no padding:
 *
 *   offset  size  field
 *   0       4     magic      STEREO_CALIB_MAGIC ("SVPC")
 *   4       4     version    STEREO_CALIB_VERSION
 *   8       4     width      image size the calibration holds for
 *   12      4     height
 *   16      4     dist_coeffs  4, 5 or 8 of dist[] are used
 *   20      4     reserved   0
 *   24      304   camera[0]  left: k[9], dist[8], r[9], p[12] (38 doubles)
 *   328     304   camera[1]  right
 *   632     128   q[16]      disparity-to-depth matrix (OpenCV's Q)
 *   760           end (STEREO_CALIB_SIZE)
 *
 * Per camera, as OpenCV's stereoCalibrate and stereoRectify give them: k the
 * camera matrix (row major), dist (k1 k2 p1 p2 k3 k4 k5 k6; unused ones 0),
 * r the rectifying rotation, p the 3x4 projection in the rectified frame.
 * The firmware computes iR = inv(p[:, 0:3] * r) for the rectify_map block.
 */
#ifndef STEREOVP_LIB_STEREO_CALIBRATION_H
#define STEREOVP_LIB_STEREO_CALIBRATION_H

#include <stdint.h>

#define STEREO_CALIB_MAGIC 0x43505653u /* "SVPC" */
#define STEREO_CALIB_VERSION 1u

typedef struct {
    double k[9];
    double dist[8];
    double r[9];
    double p[12];
} stereo_camera_t;

typedef struct {
    uint32_t magic;
    uint32_t version;
    uint32_t width;
    uint32_t height;
    uint32_t dist_coeffs;
    uint32_t reserved;
    stereo_camera_t camera[2];
    double q[16];
} stereo_calib_t;

#define STEREO_CALIB_SIZE 760u

#ifdef __cplusplus
extern "C" {
#endif

/* Magic, version, coefficient count, and a size within max_width x max_height. */
int stereo_calib_valid(const stereo_calib_t *c, uint32_t max_width, uint32_t max_height);

/* floor(v * 2^frac) as a 32-bit two's-complement word: ap_fixed's cast
 * (AP_TRN, AP_WRAP); frac = 20 is xf's ap_fixed<32,12> (Q12.20). */
int32_t stereo_fixed_word(double v, int frac);

/* The rectify_map block's words for one camera: K and the distortion
 * coefficients in Q12.20, iR = inv(P[:, 0:3] R) with ir_frac fractional
 * bits (20 for xf). Returns 0 when P R is singular. */
int stereo_rectify_words(const stereo_camera_t *cam, uint32_t dist_coeffs, int ir_frac, int32_t camera[9],
                         int32_t dist[8], int32_t ir[9]);

#ifdef __cplusplus
}
#endif

#ifdef __cplusplus
static_assert(sizeof(stereo_calib_t) == STEREO_CALIB_SIZE, "the calibration block has no padding");
#else
_Static_assert(sizeof(stereo_calib_t) == STEREO_CALIB_SIZE, "the calibration block has no padding");
#endif

#endif
