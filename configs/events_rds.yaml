# Event-camera stereo of seed 004 (Osswald et al.): a pair of DVS sensors streams address
# events into the cooperative spiking network in the PL (coincidence detectors, disparity
# detectors with excitatory and inhibitory planes and mutual inhibition), whose filtered
# disparity events go to DDR through one AXI DMA (S2MM only). The scene is the seed's dynamic
# random-dot stereogram (Fig. 14: 250x250, a wireframe cube at disparities 5..12 on a background
# at 2, dots updated at 100 Hz, each flipping with probability 0.2), 0.2 s of it: ~475,000
# events. Firmware: event_stereo (sw/apps/event_stereo/main.c). Score a run with
#   stereovp record-events configs/events_rds.yaml -o rds.svpevt
#   stereovp run configs/events_rds.yaml --firmware event_stereo.elf --dump events:4096x2048:raw8@out.bin
#   stereovp eval --events out.bin --gt-events rds.svpevt
platform:
  name: events_rds
  description: Cortex-A53 host, DDR4, a DVS pair (dynamic random-dot stereogram) feeding a cooperative spiking stereo network in the PL, one AXI DMA writing its disparity events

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
  dvs: {type: dvs_stereo, base: 0xA0200000, clock: 200MHz, scene: rds, width: 250, height: 250, seed: 1,
        duration: 200ms, update_hz: 100, flip_probability: 0.2, readout_rate: 12000000}
  # The network's sizes are synthesis parameters; its thresholds and weights are registers
  # (event_stereo's arguments). tau_c 4 us with theta_c / w = 1.25: S = 5.5 us.
  snn: {type: spiking_stereo, base: 0xA0100000, clock: 200MHz, max_width: 250, max_height: 250,
        max_disparity: 15, radius: 1, tau_c: 4us, tau_d: 20ms, potential_bits: 16, irq: 125}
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
