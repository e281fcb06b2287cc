stereovp_add_component(common SOURCES register_bank.cpp model_registry.cpp trace_recorder.cpp input_file.cpp
  DEPS nlohmann_json::nlohmann_json PkgConfig::SystemC)
