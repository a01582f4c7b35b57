// PlanToCsv: one row per agent and step, for spreadsheets and plotting.
#include <charconv>
#include <string>

#include "vigil/plan.h"

namespace vigil {
namespace {

// RFC 4180 quoting for names that contain separators or quotes.  A name
// that a spreadsheet would run as a formula (=, +, -, @, tab or carriage
// return first) gets a leading apostrophe, which spreadsheets show as
// text (OWASP's advice against CSV injection).
std::string CsvField(const std::string& text) {
  std::string field = text;
  if (!field.empty() &&
      std::string("=+-@\t\r").find(field[0]) != std::string::npos) {
    field.insert(field.begin(), '\'');
  }
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string quoted = "\"";
  for (char c : field)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The shortest text that reads back as the same double.
void AppendNumber(double value, std::string* out) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  out->append(text, result.ptr);
}

}  // namespace

std::string PlanToCsv(const Plan& plan) {
  const Trajectory& q = plan.trajectory;
  std::string out = "agent,step,t,x,y";
  out += q.dimension() == 3 ? ",z\n" : "\n";
  for (int a = 0; a < q.num_agents(); ++a) {
    const std::string name = CsvField(plan.agent_names[a]);
    for (int j = 0; j <= q.horizon(); ++j) {
      out.append(name).append(",").append(std::to_string(j)).append(",");
      AppendNumber(j * plan.dt, &out);
      for (int k = 0; k < q.dimension(); ++k) {
        out += ",";
        AppendNumber(q.at(a, j)[k], &out);
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace vigil
