# Streaming HLS blocks of the PL (ap_ctrl_hs, AXI-Stream, line-level timing).
stereovp_add_component(accel SOURCES stream_block.cpp census_blocks.cpp
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_common stereovp_bus stereovp_stream stereovp_kernels)
