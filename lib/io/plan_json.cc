// Plan <-> JSON ("vigil-plan/1").
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_file.h"
#include "io/json_text.h"
#include "io/printable_text.h"
#include "vigil/plan.h"

namespace vigil {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN or infinity: they are written as null and read back NaN.
Json Number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

Json ViolationsJson(const VerificationReport& report) {
  Json rows = Json::array();
  for (const ConstraintViolation& c : report.constraints) {
    Json row = {
        {"name", c.name}, {"type", c.type}, {"violation", Number(c.violation)}};
    if (c.agent >= 0) row["agent"] = c.agent;
    if (c.step >= 0) row["step"] = c.step;
    if (!c.detail.empty()) row["detail"] = c.detail;
    rows.push_back(std::move(row));
  }
  Json out = {{"worst", Number(report.worst)}};
  // Always present: null when nothing is violated (worst == 0).
  out["worst_name"] =
      report.worst_name.empty() ? Json(nullptr) : Json(report.worst_name);
  out["constraints"] = std::move(rows);
  return out;
}

// A carried value: a number, or "inf", "-inf", "nan" (JSON has none).
void WriteCarryNumber(double value, internal::JsonText* out) {
  if (std::isfinite(value)) {
    out->Number(value);
  } else {
    out->String(std::isnan(value) ? "nan" : (value > 0.0 ? "inf" : "-inf"));
  }
}

Json LayoutBlockJson(const StateBlock& block) {
  Json block_json = {
      {"name", block.name}, {"rows", block.rows}, {"terms", block.terms}};
  if (!block.appended_terms.empty()) {
    Json appended = Json::array();
    for (const std::vector<PositionRef>& stencil : block.appended_terms) {
      Json refs = Json::array();
      for (const PositionRef& ref : stencil) {
        refs.push_back(ref.agent);
        refs.push_back(ref.step);
      }
      appended.push_back(std::move(refs));
    }
    block_json["appended_terms"] = std::move(appended);
  }
  return block_json;
}

// The solver state, streamed: its arrays hold a few numbers per constraint
// row, most of the plan's bytes at scale.
void WriteState(const SolverState& state, internal::JsonText* out) {
  out->BeginObject();
  out->Key("layout");
  out->BeginArray();
  for (const StateBlock& block : state.layout) {
    out->Value(LayoutBlockJson(block));
  }
  out->EndArray();
  out->Key("z");
  out->Numbers(state.z);
  out->Key("u");
  out->Numbers(state.u);
  out->Key("rho");
  out->Numbers(state.rho);
  out->Key("carry");
  out->BeginObject();
  for (const auto& [name, values] : state.carry) {
    out->Key(name);
    out->BeginArray();
    for (const double v : values) WriteCarryNumber(v, out);
    out->EndArray();
  }
  out->EndObject();
  out->EndObject();
}

// The agents and their positions, streamed.
void WriteAgents(const Plan& plan, internal::JsonText* out) {
  const Trajectory& q = plan.trajectory;
  out->BeginArray();
  for (int a = 0; a < q.num_agents(); ++a) {
    out->BeginObject();
    out->String("name", plan.agent_names[a]);
    out->Key("positions");
    out->BeginArray();
    for (int j = 0; j <= q.horizon(); ++j) {
      out->Tuple(q.at(a, j), q.dimension());
    }
    out->EndArray();
    out->EndObject();
  }
  out->EndArray();
}

// A gap end: the step, or null for an open end (-1).
Json StepOrNull(int step) { return step >= 0 ? Json(step) : Json(nullptr); }

Json AuditJson(const AuditReport& audit,
               const std::vector<std::string>& names) {
  Json observed = Json::array();
  for (size_t a = 0; a < audit.observed_steps.size(); ++a) {
    observed.push_back(
        {{"agent", names.at(a)}, {"steps", audit.observed_steps[a]}});
  }
  Json breaches = Json::array();
  for (const AuditBreach& b : audit.breaches) {
    breaches.push_back({{"agent", names.at(b.agent)},
                        {"from", StepOrNull(b.step_from)},
                        {"to", StepOrNull(b.step_to)},
                        {"zone", b.zone},
                        {"depth", Number(b.depth)}});
  }
  Json never = Json::array();
  for (int a : audit.never_observed) never.push_back(names.at(a));
  return {{"verdict", audit.secure ? "secure" : "insecure"},
          {"observed_steps", std::move(observed)},
          {"breaches", std::move(breaches)},
          {"never_observed", std::move(never)}};
}

Json SecureMeetingsJson(const std::vector<SecureMeeting>& meetings,
                        const std::vector<std::string>& names) {
  Json rows = Json::array();
  for (const SecureMeeting& m : meetings) {
    rows.push_back({{"name", m.name},
                    {"agents", {names.at(m.agent_a), names.at(m.agent_b)}},
                    {"window", {m.window.first, m.window.last}},
                    {"distance", Number(m.distance)},
                    {"gap",
                     {{"from", StepOrNull(m.gap_from)},
                      {"to", StepOrNull(m.gap_to)},
                      {"zone", m.zone}}}});
  }
  return rows;
}

[[noreturn]] void Reject(const std::string& message) {
  throw PlanError(PlanError::Kind::kBadData, internal::PrintableText(message));
}

bool AllFinite(const std::vector<double>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Checked reading of one JSON value; failures name the file and the path.
class Field {
 public:
  Field(const Json& value, std::string path, const std::string* source)
      : value_(value), path_(std::move(path)), source_(source) {}

  [[noreturn]] void Fail(const std::string& what) const {
    Reject(*source_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
  }
  bool Has(const char* key) const {
    return value_.is_object() && value_.contains(key) &&
           !value_.at(key).is_null();
  }
  Field operator[](const char* key) const {
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (!Has(key)) Field(value_, path, source_).Fail("missing (required)");
    return Field(value_.at(key), path, source_);
  }
  // Presence of a key, null included (an open gap end is null).
  bool HasKey(const char* key) const {
    return value_.is_object() && value_.contains(key);
  }
  Field Child(const char* key) const {
    return Field(value_.at(key), path_.empty() ? key : path_ + "." + key,
                 source_);
  }
  Field operator[](size_t i) const {
    return Field(value_.at(i), path_ + "[" + std::to_string(i) + "]", source_);
  }
  bool IsNull() const { return value_.is_null(); }
  size_t size() const {
    if (!value_.is_array()) Fail("expected a list");
    return value_.size();
  }
  double Number() const {
    if (value_.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!value_.is_number()) Fail("expected a number");
    return value_.get<double>();
  }
  double FiniteNumber() const {
    const double v = Number();
    if (!std::isfinite(v)) Fail("expected a finite number");
    return v;
  }
  // An int; larger integers are rejected, not wrapped (4294967297 is not 1).
  int Integer() const {
    if (!value_.is_number_integer()) Fail("expected an integer");
    if (value_.is_number_unsigned()) {
      const auto v = value_.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
        Fail("integer " + std::to_string(v) + " is out of range");
      }
      return static_cast<int>(v);
    }
    const auto v = value_.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max()) {
      Fail("integer " + std::to_string(v) + " is out of range");
    }
    return static_cast<int>(v);
  }
  std::string String() const {
    if (!value_.is_string()) Fail("expected a string");
    return value_.get<std::string>();
  }
  // Agent names reach terminals, SVG and CSV: no control characters (the
  // JSON parser has already checked the UTF-8).
  std::string Name() const {
    std::string text = String();
    if (internal::HasControlCharacters(text, false)) {
      Fail("control characters are not allowed in names");
    }
    if (text.size() > internal::kMaxNameBytes) {
      Fail("names have at most " + std::to_string(internal::kMaxNameBytes) +
           " bytes");
    }
    return text;
  }
  // Fails on keys outside `allowed`: a misspelt field is not ignored.
  void CheckKeys(std::initializer_list<const char*> allowed) const {
    if (!value_.is_object()) Fail("expected an object");
    for (const auto& entry : value_.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || entry.key() == key;
      if (!known) {
        Fail("unknown key '" + internal::Excerpt(entry.key()) + "'");
      }
    }
  }
  std::vector<std::string> Keys() const {
    if (!value_.is_object()) Fail("expected an object");
    std::vector<std::string> keys;
    for (const auto& entry : value_.items()) keys.push_back(entry.key());
    return keys;
  }
  // A number, or "inf", "-inf", "nan".
  double CarryNumber() const {
    if (value_.is_number()) return value_.get<double>();
    const std::string text =
        value_.is_string() ? value_.get<std::string>() : "";
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    Fail("expected a number, \"inf\", \"-inf\" or \"nan\"");
  }
  std::vector<double> Numbers() const {
    std::vector<double> out(size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = (*this)[i].FiniteNumber();
    return out;
  }

 private:
  const Json& value_;
  std::string path_;
  const std::string* source_;
};

// Every agent has horizon + 1 positions; checked before the trajectory is
// allocated, so that a small file cannot claim a huge horizon.
void CheckPositionCounts(const Field& agents, int horizon) {
  const size_t steps = static_cast<size_t>(horizon) + 1;
  for (size_t a = 0; a < agents.size(); ++a) {
    const Field positions = agents[a]["positions"];
    if (positions.size() != steps) {
      positions.Fail("expected horizon + 1 = " + std::to_string(steps) +
                     " positions, got " + std::to_string(positions.size()));
    }
  }
}

void ReadAgents(const Field& agents, Plan* plan) {
  const size_t n = agents.size();
  if (n == 0) agents.Fail("expected at least one agent");
  CheckPositionCounts(agents, plan->horizon);
  plan->trajectory =
      Trajectory(static_cast<int>(n), plan->horizon, plan->dimension);
  for (size_t a = 0; a < n; ++a) {
    agents[a].CheckKeys({"name", "positions"});
    plan->agent_names.push_back(agents[a]["name"].Name());
    const Field positions = agents[a]["positions"];
    for (int j = 0; j <= plan->horizon; ++j) {
      const Field p = positions[j];
      if (p.size() != static_cast<size_t>(plan->dimension)) {
        p.Fail("expected " + std::to_string(plan->dimension) +
               " coordinates, got " + std::to_string(p.size()));
      }
      for (int k = 0; k < plan->dimension; ++k) {
        plan->trajectory.at(static_cast<int>(a), j)[k] = p[k].FiniteNumber();
      }
    }
  }
}

void ReadViolations(const Field& violations, VerificationReport* report) {
  violations.CheckKeys({"worst", "worst_name", "constraints"});
  report->worst = violations["worst"].Number();
  if (violations.Has("worst_name")) {
    report->worst_name = violations["worst_name"].String();
  }
  if (!violations.Has("constraints")) return;
  const Field rows = violations["constraints"];
  for (size_t i = 0; i < rows.size(); ++i) {
    ConstraintViolation c;
    c.name = rows[i]["name"].String();
    c.type = rows[i]["type"].String();
    c.violation = rows[i]["violation"].Number();
    if (rows[i].Has("agent")) c.agent = rows[i]["agent"].Integer();
    if (rows[i].Has("step")) c.step = rows[i]["step"].Integer();
    if (rows[i].Has("detail")) c.detail = rows[i]["detail"].String();
    report->constraints.push_back(std::move(c));
  }
}

// An appended term's stencil: agent, step pairs.
std::vector<PositionRef> ReadStencil(const Field& refs) {
  if (refs.size() % 2 != 0) refs.Fail("expected agent, step pairs");
  std::vector<PositionRef> stencil;
  for (size_t i = 0; i < refs.size(); i += 2) {
    stencil.push_back({refs[i].Integer(), refs[i + 1].Integer()});
  }
  return stencil;
}

// "terms", "appended_terms" and "carry" are absent from plans written
// before the layout recorded them: the solver then ignores the state, and
// says why.
void ReadState(const Field& field, Plan* plan) {
  field.CheckKeys({"layout", "z", "u", "rho", "carry"});
  SolverState& state = plan->state;
  const Field layout = field["layout"];
  for (size_t i = 0; i < layout.size(); ++i) {
    layout[i].CheckKeys({"name", "rows", "terms", "appended_terms"});
    StateBlock block{layout[i]["name"].String(),
                     layout[i]["rows"].Integer(),
                     layout[i].Has("terms") ? layout[i]["terms"].Integer() : -1,
                     {}};
    if (layout[i].Has("appended_terms")) {
      const Field appended = layout[i]["appended_terms"];
      for (size_t t = 0; t < appended.size(); ++t) {
        block.appended_terms.push_back(ReadStencil(appended[t]));
      }
    }
    state.layout.push_back(std::move(block));
  }
  state.z = field["z"].Numbers();
  state.u = field["u"].Numbers();
  state.rho = field["rho"].Numbers();
  if (!field.Has("carry")) return;
  const Field carry = field["carry"];
  for (const std::string& name : carry.Keys()) {
    const Field values = carry[name.c_str()];
    std::vector<double>& out = state.carry[name];
    for (size_t i = 0; i < values.size(); ++i) {
      out.push_back(values[i].CarryNumber());
    }
  }
}

// The index of the agent named by `field` among the plan's agents.
int AgentByName(const Field& field, const Plan& plan) {
  const std::string name = field.String();
  for (size_t a = 0; a < plan.agent_names.size(); ++a) {
    if (plan.agent_names[a] == name) return static_cast<int>(a);
  }
  field.Fail("unknown agent '" + name + "'");
}

// A step in 0..horizon, or -1 for null (an open gap end) when allowed.
int ReadStep(const Field& field, const Plan& plan, bool allow_open) {
  if (allow_open && field.IsNull()) return -1;
  const int step = field.Integer();
  if (step < 0 || step > plan.horizon) {
    field.Fail("expected a step in 0.." + std::to_string(plan.horizon) +
               ", got " + std::to_string(step));
  }
  return step;
}

// "from"/"to" of a gap: present, a step or null.
int ReadGapEnd(const Field& gap, const char* key, const Plan& plan) {
  if (!gap.HasKey(key)) {
    gap.Fail(std::string(key) + ": missing (required; null for an open end)");
  }
  return ReadStep(gap.Child(key), plan, true);
}

void ReadAudit(const Field& audit, Plan* plan) {
  AuditReport report;
  const std::string verdict = audit["verdict"].String();
  if (verdict != "secure" && verdict != "insecure") {
    audit["verdict"].Fail("expected secure or insecure, got '" + verdict + "'");
  }
  report.secure = verdict == "secure";
  report.observed_steps.resize(plan->agent_names.size());
  const Field observed = audit["observed_steps"];
  for (size_t i = 0; i < observed.size(); ++i) {
    const int a = AgentByName(observed[i]["agent"], *plan);
    const Field steps = observed[i]["steps"];
    for (size_t j = 0; j < steps.size(); ++j) {
      report.observed_steps[a].push_back(ReadStep(steps[j], *plan, false));
    }
  }
  const Field breaches = audit["breaches"];
  for (size_t i = 0; i < breaches.size(); ++i) {
    AuditBreach b;
    b.agent = AgentByName(breaches[i]["agent"], *plan);
    b.step_from = ReadGapEnd(breaches[i], "from", *plan);
    b.step_to = ReadGapEnd(breaches[i], "to", *plan);
    b.zone = breaches[i]["zone"].String();
    b.depth = breaches[i]["depth"].Number();
    report.breaches.push_back(std::move(b));
  }
  if (audit.Has("never_observed")) {
    const Field never = audit["never_observed"];
    for (size_t i = 0; i < never.size(); ++i) {
      report.never_observed.push_back(AgentByName(never[i], *plan));
    }
  }
  plan->audit = std::move(report);
}

void ReadSecureMeetings(const Field& rows, Plan* plan) {
  for (size_t i = 0; i < rows.size(); ++i) {
    SecureMeeting m;
    m.name = rows[i]["name"].String();
    const Field agents = rows[i]["agents"];
    if (agents.size() != 2) agents.Fail("expected two agent names");
    m.agent_a = AgentByName(agents[size_t{0}], *plan);
    m.agent_b = AgentByName(agents[size_t{1}], *plan);
    const Field window = rows[i]["window"];
    if (window.size() != 2) window.Fail("expected [first, last]");
    m.window = {ReadStep(window[size_t{0}], *plan, false),
                ReadStep(window[size_t{1}], *plan, false)};
    if (m.window.first > m.window.last) window.Fail("expected first <= last");
    m.distance = rows[i]["distance"].FiniteNumber();
    const Field gap = rows[i]["gap"];
    m.gap_from = ReadGapEnd(gap, "from", *plan);
    m.gap_to = ReadGapEnd(gap, "to", *plan);
    m.zone = gap["zone"].String();
    plan->secure_meetings.push_back(std::move(m));
  }
}

void ReadDetails(const Field& root, Plan* plan) {
  if (root.Has("status")) plan->status = root["status"].String();
  if (root.Has("message")) plan->message = root["message"].String();
  if (root.Has("iterations")) plan->iterations = root["iterations"].Integer();
  if (root.Has("objective")) plan->objective = root["objective"].Number();
  if (root.Has("information")) {
    const Field info = root["information"];
    plan->information =
        InformationStatistics{info["min"].Number(), info["max"].Number(),
                              info["mean"].Number(), info["softmin"].Number()};
  }
  if (root.Has("violations")) {
    ReadViolations(root["violations"], &plan->violations);
  }
  if (root.Has("infeasible")) {
    const Field names = root["infeasible"];
    for (size_t i = 0; i < names.size(); ++i) {
      plan->infeasible.push_back(names[i].String());
    }
  }
  if (root.Has("solver_state")) ReadState(root["solver_state"], plan);
  if (root.Has("audit")) ReadAudit(root["audit"], plan);
  if (root.Has("secure_meetings")) {
    ReadSecureMeetings(root["secure_meetings"], plan);
  }
}

}  // namespace

namespace {

// Streamed, member by member in the order below: a plan at fleet scale
// (10^6 positions, millions of state numbers) is written without a
// document tree of it, nor (to a file) the whole text at once.
void WritePlanText(const Plan& plan, internal::TextSink sink) {
  internal::JsonText out(std::move(sink));
  out.BeginObject();
  out.String("format", kPlanFormat);
  out.String("scenario", plan.scenario);
  out.Integer("horizon", plan.horizon);
  out.Integer("dimension", plan.dimension);
  out.Number("dt", plan.dt);
  if (!plan.status.empty()) {
    out.String("status", plan.status);
  }
  if (!plan.message.empty()) {
    out.String("message", plan.message);
  }
  out.Integer("iterations", plan.iterations);
  out.Number("objective", plan.objective);
  if (plan.information) {
    out.Key("information");
    out.BeginObject();
    out.Number("min", plan.information->min);
    out.Number("max", plan.information->max);
    out.Number("mean", plan.information->mean);
    out.Number("softmin", plan.information->softmin);
    out.EndObject();
  }
  out.Key("violations");
  out.Value(ViolationsJson(plan.violations));
  if (!plan.infeasible.empty()) {
    out.Key("infeasible");
    out.Value(Json(plan.infeasible));
  }
  out.Key("timing");
  out.BeginObject();
  for (const auto& [phase, seconds] : plan.timing) {
    out.Key(phase);
    out.Number(seconds);
  }
  out.EndObject();
  out.Key("agents");
  WriteAgents(plan, &out);
  if (plan.audit) {
    out.Key("audit");
    out.Value(AuditJson(*plan.audit, plan.agent_names));
  }
  if (!plan.secure_meetings.empty()) {
    out.Key("secure_meetings");
    out.Value(SecureMeetingsJson(plan.secure_meetings, plan.agent_names));
  }
  // A state with non-finite duals cannot resume a solve: leave it out.
  if (!plan.state.empty() && AllFinite(plan.state.z) &&
      AllFinite(plan.state.u) && AllFinite(plan.state.rho)) {
    out.Key("solver_state");
    WriteState(plan.state, &out);
  }
  out.EndObject();
  out.Raw("\n");
  out.Flush();
}

}  // namespace

std::string PlanToJson(const Plan& plan) {
  // About 25 bytes per number: one allocation for the whole text.
  size_t numbers = plan.trajectory.data().size() + plan.state.z.size() +
                   plan.state.u.size() + plan.state.rho.size();
  for (const auto& [name, values] : plan.state.carry) numbers += values.size();
  std::string text;
  text.reserve(65536 + 26 * numbers);
  WritePlanText(plan, [&text](std::string_view piece) { text.append(piece); });
  return text;
}

std::string AuditToJson(const AuditReport& audit,
                        const std::vector<std::string>& agent_names) {
  return AuditJson(audit, agent_names).dump(1) + "\n";
}

namespace {

// Parses `text`, refusing a key given twice in one object: JSON leaves its
// meaning open and nlohmann would silently keep the last value.
Json ParseWithoutRepeatedKeys(const std::string& text,
                              const std::string& source) {
  std::vector<std::set<std::string>> open_objects;
  std::string repeated;
  const Json::parser_callback_t check = [&](int, Json::parse_event_t event,
                                            Json& parsed) {
    if (event == Json::parse_event_t::object_start) open_objects.emplace_back();
    if (event == Json::parse_event_t::object_end) open_objects.pop_back();
    if (event == Json::parse_event_t::key && repeated.empty() &&
        !open_objects.back().insert(parsed.get<std::string>()).second) {
      repeated = parsed.get<std::string>();
    }
    return true;
  };
  Json json;
  try {
    json = Json::parse(text, check);
  } catch (const Json::exception& error) {  // syntax, number overflow
    Reject(source +
           ": JSON syntax error: " + internal::Excerpt(error.what(), 200));
  }
  if (!repeated.empty()) {
    Reject(source + ": key '" + internal::Excerpt(repeated, 64) +
           "' given twice in one object");
  }
  return json;
}

}  // namespace

Plan PlanFromJson(const std::string& text, const std::string& source) {
  const Json json = ParseWithoutRepeatedKeys(text, source);
  const Field root(json, "", &source);
  if (!json.is_object()) root.Fail("expected a JSON object");
  root.CheckKeys({"format", "scenario", "horizon", "dimension", "dt", "status",
                  "message", "iterations", "objective", "information",
                  "violations", "infeasible", "timing", "agents", "audit",
                  "secure_meetings", "solver_state"});
  const std::string format = root["format"].String();
  if (format != kPlanFormat) {
    root["format"].Fail("expected '" + std::string(kPlanFormat) + "', got '" +
                        format + "'");
  }
  Plan plan;
  if (root.Has("scenario")) plan.scenario = root["scenario"].String();
  plan.horizon = root["horizon"].Integer();
  if (plan.horizon < 1) root["horizon"].Fail("expected an integer >= 1");
  if (root.Has("dimension")) plan.dimension = root["dimension"].Integer();
  if (plan.dimension != 2 && plan.dimension != 3) {
    root["dimension"].Fail("expected 2 or 3");
  }
  if (root.Has("dt")) plan.dt = root["dt"].FiniteNumber();
  ReadAgents(root["agents"], &plan);
  ReadDetails(root, &plan);
  if (json.contains("timing") && json["timing"].is_object()) {
    for (const auto& [phase, seconds] : json["timing"].items()) {
      if (!seconds.is_number()) root["timing"].Fail("expected numbers");
      plan.timing[phase] = seconds.get<double>();
    }
  }
  return plan;
}

Plan ReadPlan(const std::filesystem::path& path) {
  using Status = internal::InputFile::Status;
  const internal::InputFile file =
      internal::ReadInputFile(path, kMaxPlanFileBytes);
  if (file.status != Status::kOk) {
    throw PlanError(file.status == Status::kTooLarge
                        ? PlanError::Kind::kBadData
                        : PlanError::Kind::kMissingFile,
                    internal::PrintableText(path.string()) + ": " +
                        (file.status == Status::kMissing
                             ? "no such plan file"
                             : "cannot read the plan (" + file.reason + ")"));
  }
  return PlanFromJson(file.text, path.string());
}

void WritePlan(const Plan& plan, const std::filesystem::path& path) {
  internal::WriteFileAtomicallyFrom(
      path,
      [&plan](const internal::TextSink& sink) { WritePlanText(plan, sink); });
}

}  // namespace vigil
