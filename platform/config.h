#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <systemc>

namespace stereovp {

/// @brief Bad input from the user (config, override, firmware, image, flag):
/// the run stops with exit status 2 and this message.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// @brief A broken or incomplete installation (validator or image module
/// missing): the run stops with exit status 1 and this message.
class SetupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// @brief Loads and validates a SoC config through the one validator that the
/// generator shares (python3 -m gen.config), returning the resolved tree:
/// defaults filled in, units resolved (Hz, ps, bytes), components as a list.
///
/// The validator is started without a shell from <prefix>/share/stereovp/python
/// (install_layout.h), or $STEREOVP_HOME if set. Its result is cached by
/// content (config_cache.h; not with STEREOVP_HOME). `path` may also be a
/// resolved config (the validator's JSON), taken as it is; overrides are then
/// refused. Either way its `_catalog_hash` must be the one this binary was
/// built with. Throws InputError carrying the validator's FILE:LINE:COL
/// messages, or naming both hashes on a mismatch.
nlohmann::json load_config(const std::string& path, const std::vector<std::string>& overrides);

/// The directory holding the gen package: $STEREOVP_HOME if set, else
/// <prefix>/share/stereovp/python. Throws SetupError if it has no validator.
std::string python_package_dir();

/// A resolved time value (integer picoseconds) as an sc_time.
inline sc_core::sc_time config_time(const nlohmann::json& ps) {
    return sc_core::sc_time::from_value(ps.get<uint64_t>());
}

}  // namespace stereovp
