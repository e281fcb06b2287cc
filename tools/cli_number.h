// A number given on the command line of a tool (eval, eval --events): the
// whole text must be one, and the message names the flag.
#pragma once

#include <stdexcept>
#include <string>

namespace stereovp::tools {

inline double parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) throw std::invalid_argument(flag + ": '" + text + "' is not a number");
  return v;
}

}  // namespace stereovp::tools
