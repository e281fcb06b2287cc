# The cooperative spiking stereo network of seed 004 as an event-driven block.
type: spiking_stereo
kind: hls
c_prefix: SNN
description: >-
  Event-driven cooperative spiking stereo network (seeds/004): merges the
  left and right DVS event streams (AER words, docs/EVENTS.md) in time order,
  updates the leaky integrate-and-fire coincidence detectors (one pair per
  polarity) of disparities 0..max_disparity, feeds their spikes to the
  disparity detectors' excitatory and inhibitory windows (radius), applies
  the mutual inhibition of a disparity detector's spike along both lines of
  sight and emits the coincidence-gated spikes as disparity events on
  m_axis, then END with TLAST. WIDTH x HEIGHT is the sensor; events outside
  it are dropped (counted). `lanes` neurons are updated per cycle; membrane
  potential and last-update time of every neuron live in BRAM or DDR
  (state_memory). The bit-exact kernel is models/kernels/spiking_stereo.
# The AER word of its three streams (docs/EVENTS.md): [31:0] the time in us,
# x, y and d (a control word's kind: 0 END, 1 TICK) at these shifts, the
# polarity, bit 63 set in control words. soc.h gives them to firmware as
# SNN_AER_*; models/kernels/aer.h is checked against them when the block's
# model compiles (models/accel/spiking_stereo.cpp).
constants:
  aer_x_shift: 32
  aer_y_shift: 43
  aer_d_shift: 54
  aer_polarity_shift: 62
  aer_control_shift: 63
  aer_coord_mask: 2047
  aer_d_mask: 255
  aer_kind_end: 0
  aer_kind_tick: 1
params:
  max_width: {default: 250, description: "widest sensor (the state memory's columns), at most 2048 (the AER words' 11-bit x)"}
  max_height: {default: 250, description: "tallest sensor, at most 2048"}
  ii: {default: 1, description: "unused (1): an event's cycles follow from its work and `lanes` (models/accel/README.md)"}
  max_disparity: {type: int, default: 15, min: 0, max: 255, description: "D: disparities 0..D"}
  radius: {type: int, default: 1, min: 0, max: 8, description: "r of the C+ ((2r+1)^2 DDs) and C- (2r(2r+1) DDs) windows"}
  tau_c: {type: time, default: 4us, min: 1us, max: 1s, description: coincidence detectors' leak time constant}
  tau_d: {type: time, default: 20ms, min: 1us, max: 10s, description: disparity detectors' leak time constant}
  potential_bits: {type: int, default: 16, min: 8, max: 16, description: stored membrane potential width (saturating)}
  lanes: {type: int, default: 8, min: 1, max: 256, description: "neuron updates per cycle: the CD fan-out of D = 15 in 2 cycles, a C+/C- window of r = 1 (15 DDs) in 2"}
  state_memory: {type: enum, values: [auto, bram, ddr], default: auto,
                 description: "where membrane potentials and last-update times live: auto = BRAM if they fit state_bram_budget, else DDR"}
  state_bram_budget: {type: int, default: 912, min: 0, max: 100000, description: "BRAM36 the state may take (auto); 912 = all of a ZU9EG's"}
  state_port_width: {type: int, default: 128, min: 32, max: 1024, description: "bits per cycle of the block's DDR port for the state (an HP port: 128)"}
checks:
  - {key: max_width, expr: "max_width <= 2048", message: "max_width {max_width} exceeds the 2048 columns AER words address"}
  - {key: max_height, expr: "max_height <= 2048", message: "max_height {max_height} exceeds the 2048 rows AER words address"}
  - {key: ii, expr: "ii == 1", message: "ii {ii}: an event block has no initiation interval per pixel (its timing follows lanes)"}
  - {key: max_disparity, expr: "max_disparity < max_width", message: "max_disparity {max_disparity} must be below max_width {max_width}"}
  - {key: max_width, expr: "3 * max_height * ((max_disparity + 1) * max_width - max_disparity * (max_disparity + 1) // 2) < 2 ** 30",
     message: "the state of {max_width} x {max_height} x {max_disparity + 1} disparities exceeds 2^30 neurons"}
  - {key: state_memory,
     expr: "state_memory != 'bram' or bram18k(3 * max_height * ((max_disparity + 1) * max_width - max_disparity * (max_disparity + 1) // 2), potential_bits + 34) <= 2 * state_bram_budget",
     message: "state_memory bram: the neuron state does not fit {state_bram_budget} BRAM36 (state_bram_budget); use ddr or auto"}
registers:
  - {name: CD_WEIGHT, reset: 256, description: "w, the input synapse weight; latched at ap_start", fields: [{name: VALUE, bits: "15:0"}]}
  - {name: CD_THRESHOLD, reset: 320, description: "theta_c, CD_WEIGHT < theta_c <= 2 CD_WEIGHT (else the start is rejected)", fields: [{name: VALUE, bits: "15:0"}]}
  - {name: DD_THRESHOLD, reset: 1024, description: "theta_d, 1..2^potential_bits - 1 (else the start is rejected)", fields: [{name: VALUE, bits: "15:0"}]}
  - {name: W_EXC, reset: 256, description: C+ weight, fields: [{name: VALUE, bits: "15:0"}]}
  - {name: W_INH, reset: 256, description: C- weight, fields: [{name: VALUE, bits: "15:0"}]}
  - {name: W_REC, reset: 1024, description: "mutual inhibition; >= DD_THRESHOLD resets", fields: [{name: VALUE, bits: "15:0"}]}
  - {name: FILTER_US, reset: 0, description: "the output's window: CD spike at most this many us before the DD spike"}
  - {name: EVENTS, access: ro, description: input events processed by the last run (inside the sensor)}
  - {name: DROPPED, access: ro, description: input events of the last run outside WIDTH x HEIGHT}
  - {name: CD_SPIKES, access: ro, description: coincidence detector spikes of the last run}
  - {name: DD_SPIKES, access: ro, description: disparity detector spikes of the last run}
  - {name: OUTPUTS, access: ro, description: disparity events written by the last run}
streams:
  - {name: s_axis_left, dir: in, width: 64}
  - {name: s_axis_right, dir: in, width: 64}
  - {name: m_axis, dir: out, width: 64}
# Per neuron update: state read (2), the decay's Q16 multiplies (the low-bits
# table and the chain over the high bits of dt: 9 multiplies of 3 cycles at
# tau_d = 20 ms, whose horizon is 2^18 us), add and compare (2), write (1):
# 32 cycles; a CD's spike feeds a DD update, whose spike checks the CD flags
# and formats the output word (2). A rough pre-synthesis figure.
latency: 66
resources:
  line_buffers:
    # Every CD (both polarities) and DD: potential, 32-bit last-update time,
    # valid and fired flags, in one memory when it lives in BRAM (none in DDR).
    - name: neuron_state
      rows: 1
      depth: "3 * max_height * ((max_disparity + 1) * max_width - max_disparity * (max_disparity + 1) // 2)"
      bits: "potential_bits + 34"
      count: "1 if state_memory == 'bram' or state_memory == 'auto' and bram18k(3 * max_height * ((max_disparity + 1) * max_width - max_disparity * (max_disparity + 1) // 2), potential_bits + 34) <= 2 * state_bram_budget else 0"
  # Per lane: the decay multiplier (2 DSP48E2 for 16 x 17 bits rounded),
  # adder, comparator and address logic (~300 LUT, ~400 FF); the merge, the
  # window address generators and the output formatter (~2000 LUT).
  lut: "2000 + 300 * lanes"
  ff: "2500 + 400 * lanes"
  dsp: "2 * lanes"
