# A stereo pair of dynamic vision sensors (DVS) and their AER read-out into the PL (seed 004,
# issue 12): each sensor's events travel as 64-bit AER words (docs/EVENTS.md) on its own stream,
# each word when its time stamp (relative to CTRL.ENABLE) is due. The recording is generated at
# elaboration, deterministically (models/kernels/stereo_dvs.h: the seed's dynamic random-dot
# stereogram, or Aloe moved by saccades), or read from an event file. An AER bus can be held
# back: a word that finds its stream full waits (counted in STALLS); its time stamp stays the
# sensor's. A stream idle for `tick` gets a TICK word; after the recording (or at ENABLE 0)
# each stream gets END with TLAST.
type: dvs_stereo
kind: peripheral
description: Stereo pair of DVS event sensors (random-dot stereogram, Aloe saccades or an event file) sending AER words on two streams at their time stamps.
params:
  base: {type: address, required: true, description: register window base}
  clock: {type: frequency, default: 100MHz, min: 1MHz, max: 600MHz, description: "clock of the sensors' AER receiver in the PL, which puts at most one word a cycle on each stream (a stream runs at the slower of its two ends' clocks)"}
  scene: {type: enum, values: [rds, saccade, file], default: rds, description: "rds: the seed's dynamic random-dot stereogram; saccade: an image pair with ground truth moved by saccades; file: an event file (.svpevt)"}
  file: {type: string, default: "", description: "scene file: the event file (docs/EVENTS.md), relative to the working directory"}
  seed: {type: int, default: 1, min: 0, max: 4294967295, description: "rds: the random dots' seed"}
  duration: {type: time, default: 0, min: 0, max: 4000s, description: "length of the recording (END at it); 0: the scene's own, 100 ms for rds and saccade, a file's last event + 1 us; a file's events from it on are not sent"}
  readout_rate: {type: int, default: 12000000, min: 1, max: 1000000000, description: "rds, saccade: events per second each sensor's AER bus reads out (a time stamp is the later of the event's time and the bus being free)"}
  width: {type: int, default: 0, min: 0, max: 2048, description: "sensor width; 0: the scene's own, 250 for rds, 160 for saccade (the pair resized to it), a file's"}
  height: {type: int, default: 0, min: 0, max: 2048, description: "sensor height; 0: the scene's own, 250 for rds, 139 for saccade, a file's"}
  update_hz: {type: int, default: 100, min: 1, max: 1000000, description: "rds: dot updates per second"}
  flip_probability: {type: float, default: 0.2, min: 0, max: 1, description: "rds: probability that a pixel flips at an update (one event of its new polarity)"}
  left: {type: string, default: /usr/share/doc/opencv-doc/examples/data/aloeL.jpg, description: "saccade: left image, converted to grey and resized to width x height (INTER_AREA)"}
  right: {type: string, default: /usr/share/doc/opencv-doc/examples/data/aloeR.jpg, description: "saccade: right image, as left"}
  gt: {type: string, default: /usr/share/doc/opencv-doc/examples/data/aloeGT.png, description: "saccade: the left view's ground-truth disparity (pixels at the image's own width, 0 unknown), resized by nearest sample and scaled by the width ratio"}
  contrast_threshold: {type: float, default: 0.15, min: 0.001, max: 10, description: "saccade: C, the log-intensity step of one event"}
  refractory: {type: time, default: 100us, min: 0, max: 1s, description: "saccade: a pixel's events within this of its previous one are lost"}
  saccade_amplitude: {type: float, default: 3.0, min: 0, max: 100, description: "saccade: side of the triangle the pair moves along, pixels"}
  saccade_period: {type: time, default: 3ms, min: 1us, max: 10s, description: "saccade: time for one side of the triangle"}
  frame_rate: {type: int, default: 2000, min: 1, max: 1000000, description: "saccade: frames rendered per second (event times interpolated between them)"}
  tick: {type: time, default: 100us, min: 0, max: 1s, description: "a stream idle this long gets a TICK word (no earlier event follows); 0: none"}
checks:
  - {key: tick, expr: "tick == 0 or tick >= 1000000", message: "tick {tick} ps is below the 1 us resolution of the words' time stamps"}
streams:
  - {name: m_axis_left, dir: out, width: 64}
  - {name: m_axis_right, dir: out, width: 64}
windows:
  - name: regs
    base: base
    size: 4KiB
    c_prefix: DVS
    reserved: raz_wi
    registers:
      - {name: CTRL, offset: 0x00, description: control, fields: [{name: ENABLE, bits: 0, description: "1 starts the recording (its time 0 is the write); 0 stops it: END on both streams at once"}]}
      - {name: STATUS, offset: 0x04, description: status, fields: [{name: RUNNING, bits: 0, access: ro, description: the recording is being sent}, {name: DONE, bits: 1, access: ro, description: "END was sent on both streams (until the next enable)"}]}
      - {name: EVENTS_LEFT, offset: 0x08, description: "left events sent since the last enable", fields: [{name: COUNT, bits: "31:0", access: ro}]}
      - {name: EVENTS_RIGHT, offset: 0x0C, description: "right events sent since the last enable", fields: [{name: COUNT, bits: "31:0", access: ro}]}
      - {name: STALLS, offset: 0x10, description: "events that waited for room on their stream since the last enable", fields: [{name: COUNT, bits: "31:0", access: ro}]}
      - {name: WIDTH, offset: 0x14, description: sensor width, fields: [{name: VALUE, bits: "15:0", access: ro}]}
      - {name: HEIGHT, offset: 0x18, description: sensor height, fields: [{name: VALUE, bits: "15:0", access: ro}]}
      - {name: DURATION_US, offset: 0x1C, description: "the recording's length in microseconds (END's time)", fields: [{name: VALUE, bits: "31:0", access: ro}]}
