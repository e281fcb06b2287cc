# Schema of a stereovp SoC config (configs/*.yaml), shared by the VP and the
# generator through `python3 -m gen.config`.
#
# Node types: struct (fixed keys), map (any names -> `value` schema), list
# (`item` schema), components (names -> a block-catalog entry chosen by the
# entry's `type`), and the scalar types of gen/values.py (int, address, irq,
# size, frequency, time, transfer_rate, float, bool, string, enum, port,
# component).  Scalars take default/required/min/max/odd/pow2/values.
type: struct
keys:
  platform:
    type: struct
    required: true
    keys:
      name: {type: string, required: true, description: platform name used in reports}
      description: {type: string, default: "", description: free text}
  cpu:
    type: struct
    required: true
    keys:
      type: {type: enum, values: [cortex-a53], default: cortex-a53, description: host CPU model}
      frequency: {type: frequency, required: true, min: 1MHz, max: 5GHz, description: core clock}
      cpi: {type: float, default: 1.0, min: 0, min_exclusive: true, max: 100, description: cycles per instruction}
      quantum: {type: time, default: 1us, min: 1ns, max: 1s, description: TLM quantum of the ISS}
      timer_frequency: {type: frequency, default: 100MHz, min: 1kHz, max: 1GHz, description: CNTFRQ_EL0 of the generic timer}
      timer_irq: {type: int, default: 30, min: 25, max: 31, description: "generic timer PPI (the GIC-400 has PPIs 25..31; 30 is the non-secure physical timer)"}
      stack_top: {type: component, kind: memory, default: ddr, description: memory whose end is the initial stack}
      start_el: {type: int, default: 1, min: 1, max: 3, description: "exception level at reset: 3 as a ZynqMP standalone application on the board, 1 as after a bootloader"}
  interconnect:
    type: struct
    default: {}
    keys:
      mmio_latency: {type: time, default: 40ns, min: 0, max: 10us, description: CPU to register-slave latency}
      ports:
        type: map
        default: {}
        name_pattern: "^[a-z][a-z0-9_]*$"
        value:
          type: struct
          keys:
            data_width: {type: int, default: 128, min: 32, max: 1024, pow2: true, description: bits per beat}
            clock: {type: frequency, default: 250MHz, min: 1MHz, max: 1GHz, description: port clock}
            address_cycles: {type: int, default: 1, min: 0, max: 64, description: address-phase cycles per burst}
            priority: {type: int, default: 0, min: 0, max: 15, description: fixed-priority rank (0 = highest)}
      stats_window: {type: time, default: 10us, min: 1ns, max: 1s, description: bandwidth-over-time window}
  components:
    type: components
    required: true
    name_pattern: "^[a-z][a-z0-9_]*$"
  streams:
    type: list
    default: []
    item:
      type: struct
      keys:
        from: {type: string, required: true, description: "INSTANCE.PORT of an out (m_axis*) port"}
        to: {type: string, required: true, description: "INSTANCE.PORT of an in (s_axis*) port"}
        depth: {type: int, default: 16, min: 0, max: 1048576, description: "FIFO depth in beats; 0: a wire within a clock domain (docs/generator.md)"}
  buffers:
    type: map
    default: {}
    name_pattern: "^[a-z][a-z0-9_]*$"
    value:
      type: struct
      keys:
        memory: {type: component, kind: memory, required: true, description: memory component holding the buffer}
        size: {type: size, required: true, min: 1, description: bytes}
        base: {type: address, description: "fixed address; without it the buffer is placed at the top of its memory (docs/generator.md)"}
        align: {type: size, default: 4KiB, min: 1, max: 1GiB, pow2: true, description: alignment of the base}
