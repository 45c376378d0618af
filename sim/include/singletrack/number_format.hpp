// Shortest round-trip text for doubles: the same bits always print the same characters, and
// reading the text back gives the same double (telemetry determinism, TOML writing).
#pragma once

#include <charconv>
#include <string>

namespace singletrack::io {

inline std::string format_double(double v) {
  if (v == 0.0) v = 0.0;  // print -0 as 0
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Shortest text that reads back as the same float.
inline std::string format_float(float v) {
  if (v == 0.0f) v = 0.0f;
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// As format_double, but always a TOML float literal ("1.0", not "1").
inline std::string toml_float(double v) {
  std::string s = format_double(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace singletrack::io
