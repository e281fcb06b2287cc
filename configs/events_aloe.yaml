# Event-camera stereo of seed 004 on a real stereo pair: Middlebury Aloe (Debian's opencv-doc,
# its ground truth with it) at 160x139, moved along a 3-pixel triangle (3 ms a side) and seen by
# a DVS pair (log-intensity contrast threshold 0.15, 100 us refractory, frames rendered at
# 2 kHz, docs/EVENTS.md), 0.2 s of it: ~1.5 M events, every left event with its ground-truth
# disparity. The network is configs/events_rds.yaml's sized for Aloe at this scale (its largest
# disparity 26 < 31) with the settings of docs/FIDELITY.md: tau_c 100 us (the views differ in
# brightness, so a true pair's events are up to ~100 us apart), a 5x5 window; event_stereo
# --dd-threshold 3072. Firmware and scoring as events_rds.yaml.
platform:
  name: events_aloe
  description: Cortex-A53 host, DDR4, a DVS pair (Aloe moved by saccades) feeding a cooperative spiking stereo network in the PL, one AXI DMA writing its disparity events

cpu:
  type: cortex-a53
  frequency: 1.2GHz
  cpi: 1.0
  quantum: 1us
  timer_frequency: 100MHz
  timer_irq: 30
  stack_top: ddr

interconnect:
  mmio_latency: 40ns
  ports:
    hp0: {data_width: 128, clock: 250MHz, address_cycles: 1, priority: 0}
  stats_window: 10us

components:
  ddr: {type: ddr4, base: 0x0, size: 2GiB, transfer_rate: 2400MT/s, data_width: 64,
        efficiency: 0.8, latency: 60ns, arbitration: round_robin}
  ocm: {type: sram, base: 0xFFFC0000, size: 256KiB}
  uart0: {type: cadence_uart, base: 0xFF000000, irq: 53, ref_clock: 100MHz}
  gic: {type: gic400, base: 0xF9010000, cpu_interface: 0xF9020000}
  dvs: {type: dvs_stereo, base: 0xA0200000, clock: 200MHz, scene: saccade, width: 160, height: 139,
        duration: 200ms, contrast_threshold: 0.15, refractory: 100us, saccade_amplitude: 3,
        saccade_period: 3ms, frame_rate: 2000, readout_rate: 12000000}
  # The network's sizes are synthesis parameters; its thresholds and weights are registers
  # (event_stereo's arguments). tau_c 100 us with theta_c / w = 1.25: S = 139 us.
  snn: {type: spiking_stereo, base: 0xA0100000, clock: 200MHz, max_width: 160, max_height: 139,
        max_disparity: 31, radius: 2, tau_c: 100us, tau_d: 20ms, potential_bits: 16, irq: 125}
  dma_out: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 200MHz, data_width: 64,
            stream_width: 64, max_burst: 256, outstanding: 4, length_width: 26,
            irq_mm2s: 121, irq_s2mm: 122}

streams:
  - {from: dvs.m_axis_left, to: snn.s_axis_left, depth: 64}
  - {from: dvs.m_axis_right, to: snn.s_axis_right, depth: 64}
  - {from: snn.m_axis, to: dma_out.s_axis_s2mm, depth: 64}

# Disparity events (one 64-bit AER word each, docs/EVENTS.md, ending with END) and the map the
# firmware accumulates from them (one byte per pixel: the latest disparity, 255 where none).
buffers:
  events: {memory: ddr, size: 8MiB}
  map: {memory: ddr, size: 4MiB}
