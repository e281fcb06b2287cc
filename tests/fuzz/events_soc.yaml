# The register-space fuzzer's event-camera SoC (register_space_events): the
# census SoC's CPU-side peripherals with the DVS pair and the spiking stereo
# network of configs/events_rds.yaml, made small (32 x 32, D = 7, 2 ms of
# dots) so that each input's elaboration and millisecond of simulation stay
# cheap while every register and stream path is there.
platform:
  name: events_fuzz
  description: the DVS pair, the spiking stereo network and one S2MM-only AXI DMA, small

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
  dvs: {type: dvs_stereo, base: 0xA0200000, clock: 200MHz, scene: rds, width: 32, height: 32, seed: 1,
        duration: 2ms, update_hz: 1000, flip_probability: 0.2, readout_rate: 12000000}
  snn: {type: spiking_stereo, base: 0xA0100000, clock: 200MHz, max_width: 32, max_height: 32,
        max_disparity: 7, radius: 1, tau_c: 4us, tau_d: 20ms, potential_bits: 16, irq: 125}
  dma_out: {type: axi_dma, base: 0xA0000000, port: hp0, clock: 200MHz, data_width: 64,
            stream_width: 64, max_burst: 256, outstanding: 4, length_width: 26,
            irq_mm2s: 121, irq_s2mm: 122}

streams:
  - {from: dvs.m_axis_left, to: snn.s_axis_left, depth: 64}
  - {from: dvs.m_axis_right, to: snn.s_axis_right, depth: 64}
  - {from: snn.m_axis, to: dma_out.s_axis_s2mm, depth: 64}
