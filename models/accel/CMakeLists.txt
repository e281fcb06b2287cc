# Streaming HLS blocks of the PL (ap_ctrl_hs, AXI-Stream, line-level timing);
# one model file per catalog type, models/accel/<type>.cpp, found by its name.
stereovp_catalog_sources(_block_models ${CMAKE_CURRENT_SOURCE_DIR} .cpp)
stereovp_add_component(accel SOURCES stream_block.cpp hls_block_registry.cpp ${_block_models}
  DEPS PkgConfig::SystemC nlohmann_json::nlohmann_json stereovp_common stereovp_bus stereovp_stream stereovp_kernels)
