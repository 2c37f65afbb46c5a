// analysis.cpp — CSV output and the per-cycle error of the memo's method (analysis.h).
//
// Example: pmc_error_per_cycle(appendix_e_deck(), 10)[0].d_y_odp ≈ 0.09 in (first ODP).
//
// Known inaccuracies: see analysis.h.
#include "model/analysis.h"


#include "model/adaptive.h"
#include "model/csv.h"
#include "model/number39.h"
#include "model/run.h"

namespace sds::model {

void write_cycles_csv(std::ostream& out, const std::vector<CycleRecord>& cycles) {
  out << "cycle,y_idp,y_odp,rpm,pdel,tdel,tnew,ghp,sfc,pb_odp,mm,period,x_idp,x_odp,ydot_idp,ydot_odp,"
         "pd1,pdm,yoo,f,wdel,wmean,pinl,beyond_oml\n";
  for (const auto& c : cycles) {
    CsvRow r;
    r << c.cycle << c.y_idp << c.y_odp << c.rpm << c.pdel << c.tdel << c.tnew << c.ghp << c.sfc << c.pb_odp << c.mm
      << c.period << c.x_idp << c.x_odp << c.ydot_idp << c.ydot_odp << c.pd1 << c.pdm << c.yoo << c.f_burnt << c.wdel
      << c.wmean << c.pinl << c.beyond_oml;
    out << r.str() << '\n';
  }
}

std::vector<CycleError> pmc_error_per_cycle(const Deck& deck, int cycles, double rtol) {
  Program<double> p(deck);
  p.initialize();
  p.start_at_odp();
  std::vector<CycleError> out;
  AdaptiveIntegrator ad(rtol);
  for (int k = 0; k < cycles; ++k) {
    Program<double> q = p;  // the whole state at the start of this cycle
    p.run_cycle();
    ad.compression_stroke(q);
    q.inner_dead_point();
    ad.power_stroke(q);
    q.outer_dead_point();
    const CycleRecord& a = p.last_cycle();
    const CycleRecord& b = q.last_cycle();
    CycleError e;
    e.cycle = a.cycle;
    e.y_idp = a.y_idp;
    e.y_odp = a.y_odp;
    e.rpm = a.rpm;
    e.d_y_idp = a.y_idp - b.y_idp;
    e.d_y_odp = a.y_odp - b.y_odp;
    e.d_time = a.x_odp - b.x_odp;  // time of the ODP (both start from the same X)
    e.d_pdel = a.pdel - b.pdel;
    e.d_pb_odp = a.pb_odp - b.pb_odp;
    out.push_back(e);
  }
  return out;
}

std::vector<CycleError> float39_difference_per_cycle(const Deck& deck, int cycles) {
  RunOptions o;
  o.cycles = cycles;
  auto s = run_odp_start<sds::fortran::Real39>(deck, o).cycles;
  auto d = run_odp_start<double>(deck, o).cycles;
  std::vector<CycleError> out;
  for (size_t k = 0; k < s.size() && k < d.size(); ++k) {
    CycleError e;
    e.cycle = s[k].cycle;
    e.y_idp = s[k].y_idp;
    e.y_odp = s[k].y_odp;
    e.rpm = s[k].rpm;
    e.d_y_idp = s[k].y_idp - d[k].y_idp;
    e.d_y_odp = s[k].y_odp - d[k].y_odp;
    e.d_time = s[k].x_odp - d[k].x_odp;
    e.d_pdel = s[k].pdel - d[k].pdel;
    e.d_pb_odp = s[k].pb_odp - d[k].pb_odp;
    out.push_back(e);
  }
  return out;
}

void write_errors_csv(std::ostream& out, const std::vector<CycleError>& errs) {
  out << "cycle,y_idp,y_odp,rpm,d_y_idp,d_y_odp,d_time,d_pdel,d_pb_odp\n";
  for (const auto& e : errs) {
    CsvRow r;
    r << e.cycle << e.y_idp << e.y_odp << e.rpm << e.d_y_idp << e.d_y_odp << e.d_time << e.d_pdel << e.d_pb_odp;
    out << r.str() << '\n';
  }
}

}  // namespace sds::model
