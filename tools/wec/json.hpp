#pragma once
// A minimal JSON writer for command results (objects, arrays, numbers, strings); no parsing.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace wec::cli {

class Json {
 public:
  static Json object() { return Json("{", "}"); }
  static Json array() { return Json("[", "]"); }

  Json& set(const std::string& key, double v) { return raw(key, number(v)); }
  Json& set(const std::string& key, long long v) { return raw(key, std::to_string(v)); }
  Json& set(const std::string& key, int v) { return raw(key, std::to_string(v)); }
  Json& set(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  Json& set(const std::string& key, const char* v) { return raw(key, quote(v)); }
  Json& set(const std::string& key, const std::string& v) { return raw(key, quote(v)); }
  Json& set(const std::string& key, const Json& v) { return raw(key, v.str()); }
  Json& set(const std::string& key, const std::vector<double>& v) {
    Json a = array();
    for (double x : v) a.push(x);
    return raw(key, a.str());
  }
  Json& push(double v) { return item(number(v)); }
  Json& push(const Json& v) { return item(v.str()); }

  std::string str() const { return open_ + body_ + close_; }
  void write(const std::string& file) const {
    std::ofstream out(file);
    out << str() << "\n";
  }

  static std::string number(double v) {
    return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string("null");
  }
  static std::string quote(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\')
        o += '\\', o += c;
      else if (c == '\n')
        o += "\\n";
      else if (static_cast<unsigned char>(c) < 0x20)
        o += fmt::format("\\u{:04x}", c);
      else
        o += c;
    }
    return o + "\"";
  }

 private:
  Json(std::string open, std::string close) : open_(std::move(open)), close_(std::move(close)) {}
  Json& raw(const std::string& key, const std::string& value) {
    return item(quote(key) + ": " + value);
  }
  Json& item(const std::string& s) {
    body_ += (body_.empty() ? "\n  " : ",\n  ") + s;
    return *this;
  }
  std::string open_, close_, body_;
};

}  // namespace wec::cli
