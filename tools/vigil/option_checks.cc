#include "option_checks.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace vigil::cli {
namespace {

bool ParseDouble(const std::string& text, double* value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(c));
  return text;
}

// Multiplier of a unit ("" = bytes), 0 when unknown: k, kb = 1000 and
// ki, kib = 1024 (and so on for m, g, t), any case.
double UnitBytes(const std::string& unit) {
  const std::string u = Lower(unit);
  if (u.empty() || u == "b") return 1.0;
  const size_t p = std::string("kmgt").find(u[0]);
  if (p == std::string::npos) return 0.0;
  const std::string rest = u.substr(1);
  const double power = static_cast<double>(p + 1);
  if (rest.empty() || rest == "b") return std::pow(1000.0, power);
  if (rest == "i" || rest == "ib") return std::pow(1024.0, power);
  return 0.0;
}

}  // namespace

CLI::Validator FiniteNumber(bool zero_allowed) {
  const std::string expected =
      zero_allowed ? "a finite number >= 0" : "a finite number > 0";
  return CLI::Validator(
      [zero_allowed, expected](std::string& text) -> std::string {
        double value = 0.0;
        if (!ParseDouble(text, &value) || !std::isfinite(value) ||
            value < 0.0 || (!zero_allowed && value == 0.0)) {
          return "expected " + expected + ", got '" + text.substr(0, 32) + "'";
        }
        return "";
      },
      zero_allowed ? "NUMBER >= 0" : "NUMBER > 0");
}

CLI::Validator IntegerIn(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto result = std::from_chars(text.data(), end, value);
        if (result.ec != std::errc() || result.ptr != end || value < lo ||
            value > hi) {
          return "expected an integer from " + range + ", got '" +
                 text.substr(0, 32) + "'";
        }
        return "";
      },
      "INT in " + range);
}

CLI::Validator ByteSize() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string fail =
            "expected a size such as 500MB or 8GiB (at least 1 byte, at "
            "most 2^62), got '" +
            text.substr(0, 32) + "'";
        size_t digits = 0;
        while (digits < text.size() &&
               (std::isdigit(static_cast<unsigned char>(text[digits])) ||
                text[digits] == '.')) {
          ++digits;
        }
        size_t unit = digits;
        while (unit < text.size() && text[unit] == ' ') ++unit;
        double number = 0.0;
        const double scale = UnitBytes(text.substr(unit));
        if (digits == 0 || !ParseDouble(text.substr(0, digits), &number) ||
            scale == 0.0) {
          return fail;
        }
        const double bytes = std::floor(number * scale);
        if (!(bytes >= 1.0 && bytes <= std::ldexp(1.0, 62))) return fail;
        text = std::to_string(static_cast<std::uint64_t>(bytes));
        return "";
      },
      "SIZE");
}

}  // namespace vigil::cli
