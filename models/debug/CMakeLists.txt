# Firmware debugging: symbols and line info, instruction and MMIO traces, the GDB server.
stereovp_add_component(debug
  SOURCES symbolizer.cpp register_map.cpp mmio_tracer.cpp insn_tracer.cpp rsp_packet.cpp gdb_server.cpp
  DEPS PkgConfig::LibDw PkgConfig::Capstone nlohmann_json::nlohmann_json)
