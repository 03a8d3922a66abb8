#pragma once
// Appending JSON by hand for the console's state message: a key (with its comma) and scalar
// fields. Off the loops only (std::string grows).

#include <cstdint>
#include <cstdio>
#include <string>

#include "pipeline/web/web_request.hpp"

namespace ace::app::json_out {

// `"name":`, after a comma unless it opens an object or an array.
inline void key(std::string& out, const char* name) {
  if (out.back() != '{' && out.back() != '[') out += ',';
  out += '"';
  out += name;
  out += "\":";
}

inline void number(std::string& out, double value) {
  char n[40];
  std::snprintf(n, sizeof n, "%.6g", value);
  out += n;
}

inline void field(std::string& out, const char* name, const std::string& value) {
  key(out, name);
  web::append_json_string(out, value);
}

inline void field(std::string& out, const char* name, bool value) {
  key(out, name);
  out += value ? "true" : "false";
}

inline void field(std::string& out, const char* name, double value) {
  key(out, name);
  number(out, value);
}

inline void field(std::string& out, const char* name, std::uint64_t value) {
  key(out, name);
  out += std::to_string(value);
}

// `[x,y,z,...]` of `count` numbers.
inline void numbers(std::string& out, const double* v, int count) {
  out += '[';
  for (int i = 0; i < count; ++i) {
    if (i > 0) out += ',';
    number(out, v[i]);
  }
  out += ']';
}

}  // namespace ace::app::json_out
