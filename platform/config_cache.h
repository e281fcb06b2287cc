// Resolved configs cached by content, so a repeated run does not pay the
// Python validator: $XDG_CACHE_HOME/stereovp/<key>.json (default
// ~/.cache/stereovp). A cache that cannot be read or written is skipped.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace stereovp {

/// SHA-256 over the config's bytes, its path as given (the resolved config's
/// locations name it), the overrides and the catalog hash.
std::string config_cache_key(const std::string& path, const std::string& bytes,
                             const std::vector<std::string>& overrides, const std::string& catalog_hash);

/// The cache directory, or empty when there is none ($XDG_CACHE_HOME and $HOME unset).
std::string config_cache_dir();

/// The cached resolved JSON text of `key`, if any.
std::optional<std::string> cache_lookup(const std::string& key);

/// Stores the text atomically (temporary file, then rename); any failure is silent.
void cache_store(const std::string& key, const std::string& text);

}  // namespace stereovp
