// The plan JSON of ../shared/spec/plan.md. Reading is strict: every key of plan.md must be
// there and nothing else, every number finite, the trajectories of equal length with t = i *
// step_time and phi in (-pi, pi].
#include "duo/core/plan_json.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "duo/common/input.hpp"

namespace duo::core {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxPlanBytes = 64u * 1024u * 1024u;
constexpr double kTimeTolerance = 1e-6;  // [s] on t = i * step_time

std::string one_line(std::string s) {
  for (auto& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  // One line, whatever the file puts in its key names (found by fuzz_plan: a key with "\n").
  throw PlanFileError(one_line("error: " + file + (key.empty() ? "" : ": " + key) + ": " + what));
}

std::string render(const json& j) {
  std::string s = j.dump();
  if (s.size() > 64) s = s.substr(0, 60) + "...";
  return s;
}

// A JSON object read key by key; unknown and missing keys are refused.
class Object {
 public:
  Object(const json& j, std::string file, std::string path, std::initializer_list<const char*> keys,
         std::initializer_list<const char*> optional = {})
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j.is_object()) fail(file_, path_, "expected an object, got " + render(j));
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      for (const char* k : optional) known = known || key == k;
      if (!known) fail(file_, at(key), "unknown key");
    }
    for (const char* k : keys) {
      if (!j.contains(k)) fail(file_, at(k), "is required");
    }
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const json& operator[](const char* key) const { return j_.at(key); }
  bool has(const char* key) const { return j_.contains(key); }

  double number(const char* key) const { return finite(j_.at(key), at(key)); }
  std::string text(const char* key) const {
    const json& v = j_.at(key);
    if (!v.is_string()) fail(file_, at(key), "expected a string, got " + render(v));
    return v.get<std::string>();
  }
  bool boolean(const char* key) const {
    const json& v = j_.at(key);
    if (!v.is_boolean()) fail(file_, at(key), "expected true or false, got " + render(v));
    return v.get<bool>();
  }
  double finite(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(file_, key, "expected a number, got " + render(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(file_, key, "must be a finite number, got " + render(v));
    return d;
  }
  const std::string& file() const { return file_; }

 private:
  const json& j_;
  std::string file_;
  std::string path_;
};

json check_finite(double v, const char* key) {
  if (!std::isfinite(v)) {
    throw PlanFileError(std::string("plan_to_json: ") + key + " is not finite (" +
                        std::to_string(v) + ")");
  }
  return v;
}

json trajectory_json(const Trajectory& t, const char* key) {
  json out = json::array();
  for (const auto& p : t) {
    out.push_back({check_finite(p.t, key), check_finite(p.x, key), check_finite(p.y, key),
                   check_finite(p.phi, key)});
  }
  return out;
}

Trajectory read_trajectory(const Object& o, const char* key) {
  const json& j = o[key];
  if (!j.is_array())
    fail(o.file(), o.at(key), "expected a list of [t, x, y, phi], got " + render(j));
  Trajectory out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string at = o.at(key) + "[" + std::to_string(i) + "]";
    const json& p = j[i];
    if (!p.is_array() || p.size() != 4) {
      fail(o.file(), at, "expected [t, x, y, phi], got " + render(p));
    }
    out.push_back({o.finite(p[0], at), o.finite(p[1], at), o.finite(p[2], at), o.finite(p[3], at)});
  }
  return out;
}

void check_trajectory(const Trajectory& t, double step_time, const std::string& file,
                      const std::string& key) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    const double expected = static_cast<double>(i) * step_time;
    if (std::abs(t[i].t - expected) > kTimeTolerance * (1.0 + static_cast<double>(i))) {
      std::ostringstream what;
      what << "t must be " << expected << " (index * step_time), got " << t[i].t;
      fail(file, at, what.str());
    }
    if (!(t[i].phi > -std::numbers::pi - 1e-9 && t[i].phi <= std::numbers::pi + 1e-9)) {
      std::ostringstream what;
      what << "phi must lie in (-pi, pi], got " << t[i].phi;
      fail(file, at, what.str());
    }
  }
}

}  // namespace

int exit_code(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk:
      return 0;
    case PlanStatus::kInfeasible:
      return 1;
    case PlanStatus::kError:
      return 2;
  }
  return 2;
}

std::string plan_to_json(const Plan& plan) {
  json cost = {{"total", check_finite(plan.cost.total, "cost.total")},
               {"smooth", check_finite(plan.cost.smooth, "cost.smooth")},
               {"dist", check_finite(plan.cost.dist, "cost.dist")},
               {"obs", check_finite(plan.cost.obs, "cost.obs")},
               {"expansion", check_finite(plan.cost.expansion, "cost.expansion")}};
  json search = json::array();
  for (const auto& e : plan.net_search) {
    search.push_back({{"net_length", check_finite(e.net_length, "net_search.net_length")},
                      {"total", check_finite(e.total, "net_search.total")},
                      {"dist", check_finite(e.dist, "net_search.dist")},
                      {"feasible", e.feasible}});
  }
  json timing = {{"total", check_finite(plan.timing.total, "timing_s.total")},
                 {"centerline", check_finite(plan.timing.centerline, "timing_s.centerline")},
                 {"baseline", check_finite(plan.timing.baseline, "timing_s.baseline")},
                 {"optimize", check_finite(plan.timing.optimize, "timing_s.optimize")}};
  json steps = json::array();
  for (const auto& h : plan.optimizer.half_steps) {
    steps.push_back(
        {{"robot", h.robot},
         {"status", h.status},
         {"converged", h.converged},
         {"iterations", h.iterations},
         {"primal_infeasibility", check_finite(h.primal_infeasibility, "primal_infeasibility")},
         {"dual_infeasibility", check_finite(h.dual_infeasibility, "dual_infeasibility")},
         {"accepted", h.accepted}});
  }
  json violations = json::array();
  for (const auto& v : plan.violations) {
    json o = {{"check", check_number(v.check)},
              {"name", to_string(v.check)},
              {"index", v.index},
              {"detail", v.detail}};
    if (v.robot) o["robot"] = *v.robot;
    violations.push_back(std::move(o));
  }
  // One key per line and one trajectory point per line: readable, and diffs stay small.
  std::ostringstream out;
  auto line = [&](const char* key, const json& value, bool last = false) {
    out << "  \"" << key << "\": " << value.dump() << (last ? "\n" : ",\n");
  };
  auto points = [&](const char* key, const Trajectory& t) {
    const json j = trajectory_json(t, key);
    out << "  \"" << key << "\": [";
    for (std::size_t i = 0; i < j.size(); ++i) out << (i ? ",\n    " : "\n    ") << j[i].dump();
    out << (j.empty() ? "],\n" : "\n  ],\n");
  };
  out << "{\n";
  line("scenario", plan.scenario);
  line("status", to_string(plan.status));
  line("message", plan.message);
  line("net_length", check_finite(plan.net_length, "net_length"));
  line("d_min", check_finite(plan.d_min, "d_min"));
  line("d_rest", check_finite(plan.d_rest, "d_rest"));
  line("step_time", check_finite(plan.step_time, "step_time"));
  points("left", plan.left);
  points("right", plan.right);
  line("cost", cost);
  line("net_search", search);
  line("timing_s", timing);
  if (!plan.optimizer.half_steps.empty()) {
    // One half-step per line, as the trajectories' points.
    out << "  \"optimizer\": {\"half_steps\": " << plan.optimizer.half_steps.size()
        << ", \"converged\": " << plan.optimizer.converged()
        << ", \"iterations\": " << plan.optimizer.iterations() << ", \"steps\": [";
    for (std::size_t i = 0; i < steps.size(); ++i)
      out << "\n    " << steps[i].dump() << (i + 1 < steps.size() ? "," : "");
    out << "\n  ]},\n";
  }
  line("checks", json{{"feasible", plan.feasible}, {"violations", violations}}, true);
  out << "}\n";
  return out.str();
}

namespace {

// One entry of checks.violations, at key path `at`.
Violation read_violation(const json& j, const std::string& file, const std::string& at) {
  const Object v(j, file, at, {"check", "name", "index", "detail"}, {"robot"});
  Violation out;
  const json& check = v["check"];
  std::optional<FeasibilityCheck> known;
  if (check.is_number_integer() && check.get<long long>() >= 1 && check.get<long long>() <= 8) {
    known = feasibility_check_from_number(check.get<int>());
  }
  if (!known) fail(file, at + ".check", "expected a check number 1..8, got " + render(check));
  out.check = *known;
  // The name says the same as the number; a file where they differ was not written by us.
  const std::string name = v.text("name");
  const std::string expected = to_string(out.check);
  if (name != expected) {
    fail(file, at + ".name",
         "expected '" + expected + "' for check " + std::to_string(check_number(out.check)) +
             ", got '" + name + "'");
  }
  const json& index = v["index"];
  if (!index.is_number_integer() || index.get<long long>() < -1 ||
      index.get<long long>() > 1'000'000'000) {
    fail(file, at + ".index", "expected an index (-1 for none), got " + render(index));
  }
  out.index = index.get<int>();
  out.detail = v.text("detail");
  if (v.has("robot") && !v["robot"].is_null()) {
    const std::string robot = v.text("robot");
    if (robot != "left" && robot != "right") {
      fail(file, at + ".robot", "expected left or right, got " + render(v["robot"]));
    }
    out.robot = robot;
  }
  return out;
}

// checks: the feasibility verdict and each violation.
void read_checks(const Object& top, const std::string& file, Plan& plan) {
  const Object checks(top["checks"], file, "checks", {"feasible", "violations"});
  plan.feasible = checks.boolean("feasible");
  const json& violations = checks["violations"];
  if (!violations.is_array()) {
    fail(file, "checks.violations", "expected a list, got " + render(violations));
  }
  for (std::size_t i = 0; i < violations.size(); ++i) {
    plan.violations.push_back(
        read_violation(violations[i], file, "checks.violations[" + std::to_string(i) + "]"));
  }
}

// cost, net_search and timing_s: what the planner reports about its work.
int integer(const Object& o, const char* key, int min) {
  const json& v = o[key];
  if (!v.is_number_integer() || v.get<long long>() < min || v.get<long long>() > INT32_MAX) {
    fail(o.file(), o.at(key),
         "expected a whole number of at least " + std::to_string(min) + ", got " + render(v));
  }
  return static_cast<int>(v.get<long long>());
}

// The optimiser's report (an extension of plan.md): its counts must agree with its steps.
void read_optimizer(const json& j, const std::string& file, OptimizerSummary& out) {
  const Object o(j, file, "optimizer", {"half_steps", "converged", "iterations", "steps"});
  const json& steps = o["steps"];
  if (!steps.is_array()) fail(file, "optimizer.steps", "expected a list, got " + render(steps));
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Object h(steps[i], file, "optimizer.steps[" + std::to_string(i) + "]",
                   {"robot", "status", "converged", "iterations", "primal_infeasibility",
                    "dual_infeasibility", "accepted"});
    HalfStepSummary s;
    s.robot = h.text("robot");
    if (s.robot != "left" && s.robot != "right") {
      fail(file, h.at("robot"), "expected left or right, got " + render(h["robot"]));
    }
    s.status = h.text("status");
    s.converged = h.boolean("converged");
    s.iterations = integer(h, "iterations", 0);
    s.primal_infeasibility = h.number("primal_infeasibility");
    s.dual_infeasibility = h.number("dual_infeasibility");
    s.accepted = h.boolean("accepted");
    out.half_steps.push_back(std::move(s));
  }
  const auto agree = [&](const char* key, int counted) {
    if (integer(o, key, 0) != counted) {
      fail(file, o.at(key),
           "is " + render(o[key]) + " but its steps add up to " + std::to_string(counted));
    }
  };
  agree("half_steps", static_cast<int>(out.half_steps.size()));
  agree("converged", out.converged());
  agree("iterations", out.iterations());
}

void read_report(const Object& top, const std::string& file, Plan& plan) {
  const Object cost(top["cost"], file, "cost", {"total", "smooth", "dist", "obs", "expansion"});
  plan.cost = {cost.number("total"), cost.number("smooth"), cost.number("dist"), cost.number("obs"),
               cost.number("expansion")};

  const json& search = top["net_search"];
  if (!search.is_array()) fail(file, "net_search", "expected a list, got " + render(search));
  for (std::size_t i = 0; i < search.size(); ++i) {
    const Object e(search[i], file, "net_search[" + std::to_string(i) + "]",
                   {"net_length", "total", "dist"}, {"feasible"});
    NetSearchEntry entry{e.number("net_length"), e.number("total"), e.number("dist"), false};
    if (e.has("feasible")) entry.feasible = e.boolean("feasible");
    plan.net_search.push_back(entry);
  }

  if (top.has("optimizer")) read_optimizer(top["optimizer"], file, plan.optimizer);

  const Object timing(top["timing_s"], file, "timing_s",
                      {"total", "centerline", "baseline", "optimize"});
  plan.timing = {timing.number("total"), timing.number("centerline"), timing.number("baseline"),
                 timing.number("optimize")};
}

}  // namespace

Plan plan_from_json(const std::string& text, const std::string& display_name) {
  const std::string& file = display_name;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond a double
    fail(file, "", std::string("not valid JSON: ") + e.what());
  }
  const Object top(j, file, "",
                   {"scenario", "status", "message", "net_length", "d_min", "d_rest", "step_time",
                    "left", "right", "cost", "net_search", "timing_s", "checks"},
                   {"optimizer"});
  Plan plan;
  plan.scenario = top.text("scenario");
  const auto status = parse_plan_status(top.text("status"));
  if (!status)
    fail(file, "status", "expected ok, infeasible or error, got " + render(top["status"]));
  plan.status = *status;
  plan.message = top.text("message");
  plan.net_length = top.number("net_length");
  plan.d_min = top.number("d_min");
  plan.d_rest = top.number("d_rest");
  plan.step_time = top.number("step_time");
  if (!(plan.step_time > 0))
    fail(file, "step_time", "must be positive, got " + render(top["step_time"]));
  plan.left = read_trajectory(top, "left");
  plan.right = read_trajectory(top, "right");
  if (plan.left.size() != plan.right.size()) {
    fail(file, "right",
         "has " + std::to_string(plan.right.size()) + " points, left has " +
             std::to_string(plan.left.size()) + ": they must be equal");
  }
  if (plan.status != PlanStatus::kError) {
    if (plan.left.empty()) fail(file, "left", "has no points (only an error plan may be empty)");
    if (!(plan.net_length > 0)) {
      fail(file, "net_length", "must be positive, got " + render(top["net_length"]));
    }
  }
  check_trajectory(plan.left, plan.step_time, file, "left");
  check_trajectory(plan.right, plan.step_time, file, "right");

  read_report(top, file, plan);
  read_checks(top, file, plan);
  return plan;
}

void save_plan(const Plan& plan, const std::filesystem::path& file) {
  const std::string text = plan_to_json(plan);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw PlanFileError("error: " + file.string() + ": cannot be written");
  out << text;
  out.flush();
  if (!out) throw PlanFileError("error: " + file.string() + ": cannot be written");
}

Plan load_plan(const std::filesystem::path& file) {
  const std::string display = file.string();
  if (const std::string why = input::file_problem(file); !why.empty()) fail(display, "", why);
  std::error_code ec;
  if (std::filesystem::file_size(file, ec) > kMaxPlanBytes) {
    fail(display, "", "the file is larger than 64 MiB");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(display, "", "cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return plan_from_json(ss.str(), display);
}

}  // namespace duo::core
