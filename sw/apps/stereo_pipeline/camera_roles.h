/*
 * The roles of a camera-fed stereo pipeline config: cameras cam_left and
 * cam_right (camera_input) feed the first blocks through their cross-clock
 * FIFOs, dma_out's S2MM writes the disparity map to DDR buffer `disparity`
 * (8-bit pixels); its MM2S is unused. A pipeline.h includes this after soc.h,
 * then names its own blocks and options. The input side is input_camera.c.
 */
#ifndef STEREO_PIPELINE_CAMERA_ROLES_H
#define STEREO_PIPELINE_CAMERA_ROLES_H

#if !defined(SOC_CAM_LEFT_BASE) || !defined(SOC_CAM_RIGHT_BASE)
#error "sw/apps/stereo_pipeline/camera_roles.h: the config needs cameras cam_left and cam_right"
#endif
#if !defined(SOC_DMA_OUT_BASE) || !defined(SOC_BUFFER_DISPARITY_BASE)
#error "sw/apps/stereo_pipeline/camera_roles.h: the config needs DMA dma_out and buffer disparity"
#endif

#define PIPE_INPUT_CAMERA 1

/* Cameras: register windows (the sensor size is read from their WIDTH/HEIGHT). */
#define PIPE_CAM_LEFT_BASE SOC_CAM_LEFT_BASE
#define PIPE_CAM_RIGHT_BASE SOC_CAM_RIGHT_BASE

/* The disparity map in DDR (config `buffers:`). */
#define PIPE_OUT_BASE SOC_BUFFER_DISPARITY_BASE
#define PIPE_OUT_SIZE SOC_BUFFER_DISPARITY_SIZE

/* The output DMA: base, buffer-length register width, S2MM interrupt. */
#define PIPE_DMA_OUT_BASE SOC_DMA_OUT_BASE
#define PIPE_DMA_OUT_LENGTH_WIDTH SOC_DMA_OUT_LENGTH_WIDTH
#define PIPE_DMA_OUT_IRQ SOC_DMA_OUT_IRQ_S2MM

#endif
