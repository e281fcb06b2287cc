/*
 * Which soc.h instances of configs/crossb_camera_640x480.yaml play which role
 * in the camera-fed cross-based pipeline (seed 003's system): the cameras and
 * the output DMA (camera_roles.h) and the blocks and options, those of
 * crossb_stereo (crossb_stereo/blocks.h). The only files to touch if the
 * config renames them.
 *
 *   cam_left  -> cross-clock FIFO -> pre_left  --\
 *                                                match (both maps) -> refine -> dma_out S2MM
 *   cam_right -> cross-clock FIFO -> pre_right --/
 */
#ifndef CROSSB_CAMERA_PIPELINE_H
#define CROSSB_CAMERA_PIPELINE_H

#include "soc.h"

#include "apps/stereo_pipeline/camera_roles.h"
#include "apps/crossb_stereo/blocks.h"

#define PIPE_NAME "crossb_camera"

#endif
