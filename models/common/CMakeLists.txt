stereovp_add_component(common SOURCES register_bank.cpp model_registry.cpp DEPS nlohmann_json::nlohmann_json PkgConfig::SystemC)
