// PlanToCsv: one row per agent and step, for spreadsheets and plotting.
#include <sstream>

#include "vigil/plan.h"

namespace vigil {
namespace {

// RFC 4180 quoting for names that contain separators or quotes.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string PlanToCsv(const Plan& plan) {
  const Trajectory& q = plan.trajectory;
  std::ostringstream out;
  out.precision(12);
  out << "agent,step,t,x,y" << (q.dimension() == 3 ? ",z" : "") << "\n";
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 0; j <= q.horizon(); ++j) {
      out << CsvField(plan.agent_names[a]) << "," << j << "," << j * plan.dt;
      for (int k = 0; k < q.dimension(); ++k) out << "," << q.at(a, j)[k];
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace vigil
