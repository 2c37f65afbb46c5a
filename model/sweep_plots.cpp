// sweep_plots.cpp — the sweep's pictures (sweep.h), drawn by plots.h's write_figure.
//
// Example: a sweep over F1 = 60:80:5 and PBREF = 50:70:3 gives sweep-rpm.png (RPM against
// F1, three curves "PBREF = 50", "PBREF = 60", "PBREF = 70") and the same for GHP, PDEL,
// SFC, TDEL and the ODP stroke, each also as .svg.
//
// Known inaccuracies: a point that failed leaves a gap in its curve; with more than 12
// curves the colours repeat.
#include <cmath>
#include <map>

#include "model/csv.h"
#include "model/plots.h"
#include "model/sweep.h"

namespace sds::model {
namespace {

// Twelve colours a reader tells apart (Paul Tol's "muted" and "bright" sets).
constexpr double kPalette[12][3] = {{0.20, 0.13, 0.53}, {0.80, 0.40, 0.47}, {0.07, 0.47, 0.20}, {0.53, 0.80, 0.93},
                                    {0.87, 0.80, 0.47}, {0.53, 0.13, 0.33}, {0.27, 0.67, 0.60}, {0.60, 0.60, 0.20},
                                    {0.67, 0.27, 0.60}, {0.40, 0.40, 0.40}, {0.93, 0.40, 0.47}, {0.13, 0.53, 0.80}};

std::string value_text(double v) {
  // Short and exact enough for a legend: 6 significant digits, no trailing zeros.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<std::string> write_sweep_plots(const std::string& dir, const SweepResult& r) {
  if (r.params.empty()) return {};
  const SweepParam& x = r.params.front();
  // One curve per combination of the other parameters' values, in grid order.
  std::map<std::vector<double>, std::vector<const SweepPoint*>> curves;
  std::vector<std::vector<double>> order;
  for (const SweepPoint& p : r.points) {
    std::vector<double> key(p.values.begin() + 1, p.values.end());
    if (!curves.count(key)) order.push_back(key);
    curves[key].push_back(&p);
  }
  auto label_of = [&](const std::vector<double>& key) {
    std::string s;
    for (size_t i = 0; i < key.size(); ++i) s += (i ? ", " : "") + r.params[i + 1].name + " = " + value_text(key[i]);
    return s;
  };
  struct Quantity {
    const char* file;
    const char* title;
    const char* ylabel;
    double (*get)(const CycleRecord&);
  };
  const Quantity quantities[] = {
      {"rpm", "engine speed", "RPM (60/PERIOD)", [](const CycleRecord& c) { return c.rpm; }},
      {"ghp", "gas horsepower (eq. 3.7)", "GHP (hp)", [](const CycleRecord& c) { return c.ghp; }},
      {"pdel", "delivery pressure", "PDEL (psi)", [](const CycleRecord& c) { return c.pdel; }},
      {"sfc", "specific fuel consumption (eq. 3.8)", "SFC (lb/(hp h))", [](const CycleRecord& c) { return c.sfc; }},
      {"tdel", "delivery temperature (eq. 3.3)", "TDEL (K)", [](const CycleRecord& c) { return c.tdel; }},
      {"y-odp", "outer dead point", "y at the ODP (in)", [](const CycleRecord& c) { return c.y_odp; }},
  };
  const std::string what = r.cycles > 0 ? "after a " + std::to_string(r.cycles) + "-cycle ODP start"
                                        : std::string("limit cycle");
  const std::string how = r.integrator == Integrator::kPmc ? "memo's method (PMC)" : "adaptive DP45";
  std::vector<std::string> files;
  for (const Quantity& q : quantities) {
    Figure f;
    f.name = std::string("sweep-") + q.file;
    f.title = std::string(q.title) + ", " + what + ", " + how;
    f.xlabel = x.name;
    f.ylabel = q.ylabel;
    for (size_t k = 0; k < order.size(); ++k) {
      Series s;
      s.label = label_of(order[k]);
      s.r = kPalette[k % 12][0];
      s.g = kPalette[k % 12][1];
      s.b = kPalette[k % 12][2];
      for (const SweepPoint* p : curves[order[k]]) {
        s.x.push_back(p->values.front());
        s.y.push_back(p->ok ? q.get(p->cycle) : NAN);
      }
      f.series.push_back(std::move(s));
    }
    write_figure(dir, f);
    files.push_back(dir + "/" + f.name + ".png");
    files.push_back(dir + "/" + f.name + ".svg");
  }
  return files;
}

}  // namespace sds::model
