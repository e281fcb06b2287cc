stereovp_add_component(common SOURCES register_bank.cpp input_file.cpp)
