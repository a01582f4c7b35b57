// VerificationReport::Table: an aligned, plain-text view of the report.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "verify/measure_context.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

constexpr int kColumns = 6;
constexpr int kViolationColumn = 2;
using Line = std::array<std::string, kColumns>;

std::string Where(const ConstraintViolation& row) {
  if (row.agent < 0 && row.step < 0) return "-";
  std::string where;
  if (row.agent >= 0) where = "agent " + std::to_string(row.agent);
  if (row.step >= 0) {
    where += (where.empty() ? "" : ", ") + std::string("step ") +
             std::to_string(row.step);
  }
  return where;
}

}  // namespace

std::string VerificationReport::Table(double tolerance) const {
  std::vector<Line> lines;
  lines.push_back({"name", "type", "violation", "status", "where", "detail"});
  for (const ConstraintViolation& row : constraints) {
    lines.push_back({row.name, row.type, internal::FormatNumber(row.violation),
                     row.violation <= tolerance ? "OK" : "VIOLATED", Where(row),
                     row.detail});
  }
  std::array<size_t, kColumns> width{};
  for (const Line& line : lines) {
    for (int c = 0; c < kColumns; ++c) {
      width[c] = std::max(width[c], line[c].size());
    }
  }
  std::string out;
  for (const Line& line : lines) {
    std::string text;
    for (int c = 0; c < kColumns; ++c) {
      const std::string pad(width[c] - line[c].size(), ' ');
      // Numbers right-aligned, text left-aligned.
      text += c == kViolationColumn ? pad + line[c] : line[c] + pad;
      text += "  ";
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  }
  out += "worst: " + (worst_name.empty() ? std::string("none") : worst_name) +
         " " + internal::FormatNumber(worst) + " (tolerance " +
         internal::FormatNumber(tolerance) +
         "): " + (Feasible(tolerance) ? "feasible" : "INFEASIBLE") + "\n";
  return out;
}

}  // namespace vigil
