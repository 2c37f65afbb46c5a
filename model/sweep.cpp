// sweep.cpp — parameter grids over the limit cycle, run on a std::thread pool (sweep.h).
//
// Example: parse_sweep_param("w=23:24:3") gives {"W", 23, 24, 3}: 23, 23.5, 24.
//
// Known inaccuracies: see sweep.h.
#include "model/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "model/csv.h"
#include "model/run.h"

namespace sds::model {
namespace {

enum class Domain { kPositive, kNonNegative };

struct ParamInfo {
  const char* name;
  int c;             // C(L) index, or 0 for a named deck field
  double Deck::*field;
  Domain domain;
};

// Statement 105's deck, by the memo's names (C(31..35) are unused and left out).
const ParamInfo kParams[] = {
    {"F1", 27, nullptr, Domain::kNonNegative},    {"PBREF", 12, nullptr, Domain::kPositive},
    {"W", 0, &Deck::W, Domain::kPositive},         {"H", 26, nullptr, Domain::kPositive},
    {"YEXH", 15, nullptr, Domain::kPositive},      {"YINIT", 16, nullptr, Domain::kPositive},
    {"PBINIT", 17, nullptr, Domain::kPositive},    {"PDEL1", 18, nullptr, Domain::kPositive},
    {"PCINT", 19, nullptr, Domain::kPositive},     {"PATM", 20, nullptr, Domain::kPositive},
    {"G1", 21, nullptr, Domain::kPositive},        {"G2", 22, nullptr, Domain::kPositive},
    {"G3", 23, nullptr, Domain::kPositive},        {"G4", 24, nullptr, Domain::kPositive},
    {"G5", 25, nullptr, Domain::kPositive},        {"TAMB", 28, nullptr, Domain::kPositive},
    {"FRICT", 29, nullptr, Domain::kNonNegative},  {"PDMAX", 30, nullptr, Domain::kPositive},
    {"AB", 0, &Deck::AB, Domain::kPositive},       {"AC", 0, &Deck::AC, Domain::kPositive},
    {"AD", 0, &Deck::AD, Domain::kPositive},       {"CYB", 0, &Deck::CYB, Domain::kPositive},
    {"CYC", 0, &Deck::CYC, Domain::kPositive},     {"CYD", 0, &Deck::CYD, Domain::kNonNegative},
    {"YOML", 0, &Deck::YOML, Domain::kPositive},   {"VREC", 0, &Deck::VREC, Domain::kPositive},
    {"XK1", 0, &Deck::XK1, Domain::kPositive},     {"XK2", 0, &Deck::XK2, Domain::kPositive},
    {"XK4", 0, &Deck::XK4, Domain::kPositive},     {"XK5", 0, &Deck::XK5, Domain::kPositive},
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

const ParamInfo* find_param(const std::string& name) {
  const std::string u = upper(name);
  for (const ParamInfo& p : kParams)
    if (u == p.name) return &p;
  return nullptr;
}

std::string known_names() {
  std::string s;
  for (const ParamInfo& p : kParams) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

bool parse_number(const std::string& t, double& v) {
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v);
}

// The relative change of the quantities a transient converges in, over its last cycle.
double last_change(const std::vector<CycleRecord>& c) {
  if (c.size() < 2) return NAN;
  const CycleRecord &a = c[c.size() - 2], &b = c.back();
  double m = 0;
  for (auto [x, y] : {std::pair{a.y_odp, b.y_odp}, {a.pdel, b.pdel}, {a.tnew, b.tnew}, {a.period, b.period},
                      {a.pb_odp, b.pb_odp}, {a.y_idp, b.y_idp}})
    m = std::max(m, std::fabs(y - x) / std::max(std::fabs(y), 1e-300));
  return m;
}

const char* integrator_name(Integrator i) { return i == Integrator::kPmc ? "pmc" : "adaptive"; }

}  // namespace

std::vector<std::string> sweep_parameter_names() {
  std::vector<std::string> v;
  for (const ParamInfo& p : kParams) v.push_back(p.name);
  return v;
}

double& deck_parameter(Deck& d, const std::string& name) {
  const ParamInfo* p = find_param(name);
  if (!p) throw ModelError("unknown parameter " + name + " (known: " + known_names() + ")");
  return p->field ? d.*(p->field) : d.C[static_cast<size_t>(p->c)];
}

SweepParam parse_sweep_param(const std::string& spec) {
  const std::string where = "--param " + spec + ": ";
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ModelError(where + "expected NAME=FROM:TO:STEPS (e.g. F1=60:80:5)");
  const std::string name = spec.substr(0, eq);
  const ParamInfo* info = find_param(name);
  if (!info) throw ModelError(where + "unknown parameter " + name + " (known: " + known_names() + ")");
  std::vector<std::string> f;
  std::string rest = spec.substr(eq + 1);
  for (size_t pos = 0;;) {
    const size_t c = rest.find(':', pos);
    f.push_back(rest.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (f.size() != 3) throw ModelError(where + "expected NAME=FROM:TO:STEPS, three fields after '='");
  SweepParam p;
  p.name = info->name;
  if (!parse_number(f[0], p.from)) throw ModelError(where + "FROM \"" + f[0] + "\" is not a number");
  if (!parse_number(f[1], p.to)) throw ModelError(where + "TO \"" + f[1] + "\" is not a number");
  double steps = 0;
  if (!parse_number(f[2], steps) || steps != std::floor(steps) || steps < 1 || steps > 100000)
    throw ModelError(where + "STEPS \"" + f[2] + "\" must be a whole number from 1 to 100000");
  p.steps = static_cast<int>(steps);
  if (p.steps == 1 && p.from != p.to) throw ModelError(where + "one step needs FROM = TO");
  const double lo = std::min(p.from, p.to);
  if (info->domain == Domain::kPositive && !(lo > 0))
    throw ModelError(where + p.name + " must be greater than 0 (the range reaches " + csv_double(lo) + ")");
  if (info->domain == Domain::kNonNegative && !(lo >= 0))
    throw ModelError(where + p.name + " must not be negative (the range reaches " + csv_double(lo) + ")");
  return p;
}

SweepPoint run_point(const Deck& deck, const SweepOptions& o) {
  SweepPoint pt;
  pt.deck = deck;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (o.cycles > 0) {
      RunOptions ro;
      ro.cycles = o.cycles;
      ro.integrator = o.limit.integrator;
      ro.tolerance = o.limit.tolerance;
      auto r = run_odp_start<double>(deck, ro);
      pt.cycle = r.cycles.back();
      pt.change = last_change(r.cycles);
    } else {
      pt.limit = find_limit_cycle(deck, o.limit);
      pt.cycle = pt.limit.cycle;
    }
    pt.ok = true;
  } catch (const std::exception& e) {
    pt.error = e.what();
  }
  pt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pt;
}

SweepResult run_sweep(const Deck& base, const SweepOptions& o) {
  if (o.params.empty()) throw ModelError("sweep: no parameter to sweep (--param NAME=FROM:TO:STEPS)");
  size_t total = 1;
  for (size_t i = 0; i < o.params.size(); ++i) {
    for (size_t j = 0; j < i; ++j)
      if (o.params[j].name == o.params[i].name) throw ModelError("sweep: parameter " + o.params[i].name + " given twice");
    total *= static_cast<size_t>(o.params[i].steps);
    if (total > 100000) throw ModelError("sweep: more than 100000 grid points");
  }
  SweepResult r;
  r.params = o.params;
  r.integrator = o.limit.integrator;
  r.cycles = o.cycles;
  r.points.resize(total);
  // The grid, the first parameter varying slowest.
  for (size_t k = 0; k < total; ++k) {
    size_t rem = k;
    std::vector<double> v(o.params.size());
    for (size_t i = o.params.size(); i-- > 0;) {
      const size_t n = static_cast<size_t>(o.params[i].steps);
      v[i] = o.params[i].value(static_cast<int>(rem % n));
      rem /= n;
    }
    r.points[k].values = v;
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads = std::min<size_t>(total, o.threads > 0 ? static_cast<size_t>(o.threads) : hw);
  r.threads = static_cast<int>(threads);
  std::atomic<size_t> next{0};
  size_t done = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (size_t k; (k = next.fetch_add(1)) < total;) {
      Deck d = base;
      for (size_t i = 0; i < o.params.size(); ++i) deck_parameter(d, o.params[i].name) = r.points[k].values[i];
      std::vector<double> values = std::move(r.points[k].values);
      r.points[k] = run_point(d, o);
      r.points[k].values = std::move(values);
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        o.progress(++done, total);
      }
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void write_sweep_csv(std::ostream& out, const SweepResult& r) {
  // The swept parameters first, then the four an operator turns if they are not swept.
  std::vector<std::string> names;
  for (const auto& p : r.params) names.push_back(p.name);
  for (const char* n : {"F1", "PBREF", "W", "H"})
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  CsvRow h;
  for (const auto& n : names) h << n;
  for (const char* c : {"integrator", "method", "ok", "converged", "status", "residual", "evaluations", "seconds",
                        "rpm", "period", "pdel", "tdel", "tnew", "ghp", "sfc", "wdel", "wmean", "pinl", "y_idp", "pdm",
                        "yoo", "y_odp", "pb_odp", "spectral_radius", "mu2_abs", "change"})
    h << c;
  out << h.str() << '\n';
  for (const SweepPoint& p : r.points) {
    CsvRow row;
    Deck d = p.deck;
    for (const auto& n : names) row << deck_parameter(d, n);
    row << integrator_name(r.integrator);
    const bool limit = r.cycles == 0;
    const LimitCycle& lc = p.limit;
    const char* method = !limit ? "transient" : lc.map == CycleMap::Kind::kProgram ? "program" : "section";
    row << method << p.ok << (p.ok && (limit ? lc.converged : true));
    row << (p.ok ? (limit ? lc.message : std::string("ok")) : "error: " + p.error);
    const double nan = NAN;
    const bool v = p.ok;
    const CycleRecord& c = p.cycle;
    row << (v && limit ? lc.residual : nan) << (v ? (limit ? lc.evaluations : static_cast<long>(r.cycles)) : 0L)
        << p.seconds;
    for (double x : {c.rpm, c.period, c.pdel, c.tdel, c.tnew, c.ghp, c.sfc, c.wdel, c.wmean, c.pinl, c.y_idp, c.pdm,
                     c.yoo, c.y_odp, c.pb_odp})
      row << (v ? x : nan);
    row << (v && limit ? lc.spectral_radius : nan)
        << (v && limit && lc.multipliers.size() > 1 ? std::abs(lc.multipliers[1]) : nan) << (v && !limit ? p.change : nan);
    out << row.str() << '\n';
  }
}

}  // namespace sds::model
