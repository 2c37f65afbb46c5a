// program.h — the memo's main program (Appendix B, flow chart Fig. 16) with FUNCTION
// ACCEL and the FMATH1 entry of DMATH1 (eq. 4.6), templated on the number type.
//
// Example (an outer-dead-point start, memo §5.1, for three cycles):
//   Program<double> p(appendix_e_deck());
//   p.initialize();              // statements 114..  (SENSE LIGHT 0, Y(1)=YINIT, WK=386.4/W)
//   p.start_at_odp();            // 128, 129
//   for (int i = 0; i < 3; ++i) { p.run_compression_stroke(); p.inner_dead_point();
//                                 p.run_power_stroke();       p.outer_dead_point(); }
//   p.last_cycle().rpm          // engine speed at that ODP
//
// Everything follows the listing: the codes JB/JC/JD are chosen in the main program from
// the pressures ACCEL returned on the previous call and from Y(1); YB, YC, YD are set once
// per step (statements 130/185), so ACCEL's pressures lag one step (gasifier-notes A1);
// Coulomb friction is SIGN(FRICT,Y(2)), i.e. subtracted at Y(2)=0 (A2); sense lights are
// test-and-turn-off (A4); PC1 starts at 0 (A10); a division by PERIOD=0 gives +Inf (A11);
// OML follows the listing (A13); PNB = PATM+1 / PATM-1 (A14); halving only at 600 psi and
// at JD 3→4 (A21). GHP and SFC are computed at every IDP (A20: the 1965 program computed
// them only while switch 2 was set; they feed nothing back).
//
// Known inaccuracies: the SENSE SWITCH 1 subsection (statements 300–350) is not a
// subroutine here; the drivers (run.h) perform the operator's alterations directly on
// C(L), at the pause where the memo's procedure makes them. The optional output blocks
// (plotter, D-A converter, paper tape) are replaced by the step observer.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "model/deck.h"
#include "model/intrkpmc.h"
#include "model/number.h"
#include "model/typeout.h"

namespace sds::model {

// What the program knows at the end of one engine cycle (IDP values, then ODP values).
struct CycleRecord {
  int cycle = 0;
  double x_idp = 0, y_idp = 0, ydot_idp = 0;  // time, Y(1), Y(2) at the IDP step
  double pd1 = 0, pdm = 0, pb1_idp = 0, yoo = 0, f_burnt = 0;  // combustion (2/ line)
  double tdel = 0, pdel = 0, wdel = 0, wmean = 0, tnew = 0, pinl = 0, ghp = 0, sfc = 0;
  double xmdel = 0, xmold = 0, pmean_iterations = 0;
  double x_odp = 0, y_odp = 0, ydot_odp = 0, pb_odp = 0;  // ODP line
  double period = 0, rpm = 0;  // PERIOD=X-T and 60/PERIOD
  long mm = 0;                 // MM=60./PERIOD as typed (FORTRAN truncation)
  bool beyond_oml = false;
};

// One integration step as the optional output block would have displayed it.
struct StepSample {
  double x, y, ydot, yddot, pb, pc, pd;
  int stroke;  // 0 compression, 1 power
  int cycle;
};

template <class T>
class Program {
 public:
  using Ops = NumberOps<T>;
  // Each expression is evaluated in the compiled code's order (`sds920 fortran
  // listings/main.f`, accel.f, and listings/dmath1.s), so that Real39 rounds where the 920
  // does; double keeps the listing's association where it differs (its published figures).
  static constexpr bool kListingOrder = std::is_same_v<T, double>;

  explicit Program(const Deck& d) { load(d); }

  // ---- statement 105: READ 505 ------------------------------------------------------
  void load(const Deck& d) {
    for (int i : {12}) C[i] = Ops::from_double(d.C[static_cast<size_t>(i)]);
    for (int i = 15; i <= 35; ++i) C[i] = Ops::from_double(d.C[static_cast<size_t>(i)]);
    AB = Ops::from_double(d.AB); AC = Ops::from_double(d.AC); AD = Ops::from_double(d.AD);
    CYB = Ops::from_double(d.CYB); CYC = Ops::from_double(d.CYC); CYD = Ops::from_double(d.CYD);
    W = Ops::from_double(d.W); YOML = Ops::from_double(d.YOML); VREC = Ops::from_double(d.VREC);
    XK1 = Ops::from_double(d.XK1); XK2 = Ops::from_double(d.XK2);
    XK4 = Ops::from_double(d.XK4); XK5 = Ops::from_double(d.XK5);
    H1 = H();  // H1=H (VS)
    deck_ = d;
  }

  // ---- COMMON C(1..60) and its EQUIVALENCE names (memo App. B) -----------------------
  std::array<T, 61> C{};
#define SDS_C(name, idx) \
  T& name() { return C[idx]; } \
  const T& name() const { return C[idx]; }
  SDS_C(PB, 1) SDS_C(PC, 2) SDS_C(PD, 3) SDS_C(VB, 4) SDS_C(VC, 5) SDS_C(VD, 6) SDS_C(X, 7)
  SDS_C(Y1, 8) SDS_C(Y2, 9) SDS_C(Z1, 10) SDS_C(Z2, 11) SDS_C(PBREF, 12) SDS_C(YEXH, 15)
  SDS_C(YINIT, 16) SDS_C(PBINIT, 17) SDS_C(PDEL1, 18) SDS_C(PCINT, 19) SDS_C(PATM, 20)
  SDS_C(G1, 21) SDS_C(G2, 22) SDS_C(G3, 23) SDS_C(G4, 24) SDS_C(G5, 25) SDS_C(H, 26)
  SDS_C(F1, 27) SDS_C(TAMB, 28) SDS_C(FRICT, 29) SDS_C(PDMAX, 30) SDS_C(PINL, 36)
  SDS_C(PDEL, 37) SDS_C(B0, 38) SDS_C(C0, 39) SDS_C(D0, 40) SDS_C(Y0, 41) SDS_C(Y00, 42)
  SDS_C(YB, 43) SDS_C(YC, 44) SDS_C(YD, 45) SDS_C(PDO1, 46) SDS_C(WK, 47)
#undef SDS_C

  // Main-program locals (PROGRAM ALLOCATION of the memo's map).
  T AB{}, AC{}, AD{}, CYB{}, CYC{}, CYD{}, W{}, YOML{}, VREC{}, XK1{}, XK2{}, XK4{}, XK5{}, H1{};
  T PNB{}, T_{}, F{}, PB1{}, PC1{}, YCINT{}, YS{}, XMOLD{}, TOLD{}, PERIOD{}, XMDEL{}, WDEL{};
  T PD1{}, PDM{}, F2{}, TDEL{}, XMNEW{}, TNEW{}, PMEAN{}, DP{}, WMEAN{}, XM{}, P{}, PDIF{};
  T GHP{}, SFC{};
  long MM = 0;
  int M = 1, JB = 1, JC = 1, JD = 1;

  // Sense switches 1..4 (the 920's breakpoint switches) and sense lights 1..24.
  bool sw[5] = {false, false, false, false, false};
  void sense_light(int n) {
    if (n == 0) lights_ = 0;
    else lights_ |= (1u << (n - 1));
  }
  bool test_light(int n) {  // IF (SENSE LIGHT n): tests and turns off (A4)
    bool on = (lights_ >> (n - 1)) & 1u;
    lights_ &= ~(1u << (n - 1));
    return on;
  }
  bool light_on(int n) const { return (lights_ >> (n - 1)) & 1u; }

  Typewriter tw;
  std::function<void(const StepSample&)> on_step;  // optional output block 2
  long max_steps_per_stroke = 2'000'000;           // a stroke longer than this is an error

  // ---- statements 114..125: initialization of variables -------------------------------
  void initialize() {
    VB() = AB * (CYB - YINIT());
    VC() = AC * (CYC - YINIT());
    VD() = AD * (CYD + YINIT());
    sense_light(0);
    Y1() = YINIT();
    Y2() = T(0);
    Z1() = T(0);
    Z2() = T(0);
    X() = T(0);
    T_ = T(0);
    WK() = Ops::lit(386.4) / W;
    F = Ops::lit(.5) * F1();
    H() = H1;
    PDEL() = PDEL1();
    cycle_ = 0;
    cur_ = CycleRecord{};
    records_.clear();
  }

  // ---- 128, 129: outer-dead-point start ---------------------------------------------
  void start_at_odp() {
    PB1 = PBINIT();
    PB() = PB1;
    PC() = PCINT();
    PD() = PDEL();
    begin_compression();
  }

  // 129: constants of the compression-stroke curves.
  void begin_compression() {
    Y0() = Y1();
    B0() = PB1 * pw(CYB - Y0(), G4(), "129 (B0)");
    C0() = PC1 * pw(CYC - Y0(), G1(), "129 (C0)");
    D0() = PDEL() * pw(CYD + YEXH(), G2(), "129 (D0)");
    PNB = PATM() + Ops::lit(1.);
    M = 1;
    new_cycle();
  }

  // The IDP values of the current cycle from the present state (IDP start).
  void cur_record_idp_from_state() {
    cur_.x_idp = d(X());
    cur_.y_idp = d(Y1());
    cur_.ydot_idp = d(Y2());
  }

  // Opens the record of the next engine cycle (at 129, or at the IDP of an IDP start).
  void new_cycle() {
    ++cycle_;
    cur_ = CycleRecord{};
    cur_.cycle = cycle_;
  }

  // ---- 130..172: one compression-stroke step; true when Y(2) > 0 (IDP reached) --------
  bool compression_step() {
    YB() = CYB - Y1();
    YC() = CYC - Y1();
    YD() = CYD + Y1();
    if (PB() - PBREF() <= T(0)) {  // 142
      JB = 2;
      if (test_light(6)) {
        M = 1;
        if (sw[3] && tw.enabled) tw.type({"PB=PBREF,Y" + f(PB(), 10, 4) + f(Y1(), 10, 4)});
      }
    } else {
      JB = 1;
      sense_light(6);
    }
    if (PC() - PCINT() <= T(0)) {  // 148
      JC = 1;
      if (test_light(1)) {
        YCINT = Y1();
        M = 1;
        sense_light(4);
        if (sw[3] && tw.enabled) tw.type({"COMP INL " + f4(Y1(), PB(), PC(), PD())});
      }
    } else {
      sense_light(1);
      JC = 2;
    }
    if (Y1() - YEXH() <= T(0)) {  // 154
      JD = 2;
      if (test_light(2)) {
        M = 1;
        if (sw[3] && tw.enabled) tw.type({"EX CL " + f4(Y1(), PB(), PC(), PD())});
      }
    } else {
      sense_light(2);
      JD = 1;
    }
    const T p600 = Ops::lit(600.);
    if (PD() - p600 < T(0)) {  // 160 (VS)
      sense_light(15);
      if (PB() - p600 >= T(0)) {
        sense_light(16);
      } else if (test_light(16)) {
        M = 1;
        H() = H1;
      }
    } else if (test_light(15)) {  // 165
      M = 1;
      H() = H1 * Ops::lit(.5);
    }
    integrate();  // 167
    if (sw[4] && tw.enabled) tw.type({"C/ " + step_line()});
    VB() = AB * YB();  // 171
    VC() = AC * YC();
    VD() = AD * YD();
    observe(0);
    return Y2() > T(0);  // 172
  }

  void run_compression_stroke() {
    for (long n = 0;; ++n) {
      if (n >= max_steps_per_stroke) throw ModelError(where("172") + "compression stroke did not reach an IDP in " + std::to_string(n) + " steps");
      if (compression_step()) return;
    }
  }

  // ---- 173..177: inner dead point -----------------------------------------------------
  // Types the IDP line, finds YS; on the first stroke (no compressor intake, light 4
  // off) goes through 175. Then 180..190 (power_stroke_init). `before_180` is the
  // operator's SENSE SWITCH 1 pause (PAUSE 3, statement 178).
  void inner_dead_point(const std::function<void(Program&)>& before_180 = {}) {
    cur_.x_idp = d(X());
    cur_.y_idp = d(Y1());
    cur_.ydot_idp = d(Y2());
    if (sw[2] && tw.enabled) tw.type({"IDP" + f(Y1(), 10, 4) + f(Y2(), 10, 4)});
    if (test_light(4)) {  // 176
      YS = YCINT - Y1();  // 177
    } else {
      first_idp_init();  // 175
    }
    if (before_180) before_180(*this);
    power_stroke_init();
  }

  // 175: the first IDP (IDP start, or first stroke of an ODP start).
  void first_idp_init() {
    YS = Ops::lit(3.9);
    sense_light(10);
    XMOLD = PDEL1() * VREC / (TAMB() * Ops::lit(96.) * Ops::lit(12.));
    TOLD = TAMB();
    PERIOD = Ops::lit(1.8) * X();
  }

  // 180..190: combustion, TDEL, delivery-pressure iteration, GHP, SFC; then the
  // power-stroke curve constants.
  void power_stroke_init() {
    Y0() = Y1();
    XMDEL = Ops::lit(2.) * XK1 * YS;
    WDEL = Ops::div(XMDEL, PERIOD);  // PERIOD = 0 on an IDP start: +Inf / overflow (A11)
    PB1 = PB();
    PC1 = PC();
    PD1 = PD();
    Y00() = Y0();
    M = 1;
    F = Ops::lit(.5) * F1();
    H() = H1;
    bool inject = test_light(10) ? (Y1() - Ops::lit(.327) <= T(0))     // 1802: first stroke
                                 : (Y1() - Ops::lit(.7874) <= T(0));   // 1803
    if (!inject) F = T(0);  // 181
    if (F < T(0)) throw ModelError(where("182") + "negative fuel setting F1: the program restarts (GO TO 110)");
    if (F == T(0)) {  // 1825, 183
      if (PD() - PDMAX() < T(0)) {  // 1835
        PDM = PD1;
        F = Ops::lit(.5) * F1();
      } else {  // 187, 1865
        PDM = PDMAX();
      }
      f_burnt_ = 0;
    } else {  // 184
      f_burnt_ = d(F);
      if (PD() - PDMAX() >= T(0)) {  // 1875
        PDM = PDMAX();
        Y00() = Y0() + (F * XK5 / PDM);
      } else {  // 1845
        // F2=PDMAX*Y0*(1.-PD1/PDMAX)/(G3*XK5) as -((PD1/PDMAX-1.)*Y0*PDMAX/(G3*XK5))
        F2 = kListingOrder ? PDMAX() * Y0() * (Ops::lit(1.) - PD1 / PDMAX()) / (G3() * XK5)
                           : -((PD1 / PDMAX() - Ops::lit(1.)) * Y0() * PDMAX() / (G3() * XK5));
        if (F - F2 < T(0)) {  // 186: constant-volume combustion only
          PDM = PD1 + (F * G3() * XK5 / Y0());
        } else if (F - F2 == T(0)) {  // 187
          PDM = PDMAX();
        } else {  // 188: then constant pressure, eq. 3.4
          PDM = PDMAX();
          Y00() = Y0() + ((F * XK5 - Y0() * (PDM - PD1) / G3()) / PDM);
        }
      }
    }
    // 189: eq. 3.3, the exhaust-receiver energy balance, §3.3.5
    TDEL = TAMB() + (F1() * XK2 / XMDEL);
    XMNEW = XMOLD + XMDEL;
    TNEW = (XMOLD * TOLD + XMDEL * TDEL) / XMNEW;
    const T k1152 = Ops::lit(96.), k12 = Ops::lit(12.);
    PMEAN = Ops::lit(.99) * XMNEW * TNEW * k1152 * k12 / VREC;
    int iterations = 0;
    for (;;) {  // 1891
      if (PMEAN - Ops::lit(30.) < T(0)) {  // 1892: non-choked nozzle polynomial, eq. 3.6
        DP = PMEAN - PATM();
        // (.000171938+DP*(.917949-DP*(.076107-.002597*DP)))/SQRT(TNEW) as
        // (((.002597*DP-.076107)*DP+.917949)*DP+.000171938)/SQRT(TNEW), SQRT first
        const T root = sq(TNEW);
        WMEAN = (((Ops::lit(.002597) * DP - Ops::lit(.076107)) * DP + Ops::lit(.917949)) * DP +
                 Ops::lit(.000171938)) /
                root;
      } else {  // 1893: choked, eq. 3.5
        WMEAN = Ops::lit(.1575) * PMEAN / sq(TNEW);
      }
      XM = -(WMEAN * PERIOD - XMNEW);  // 1894: XM=XMNEW-WMEAN*PERIOD
      P = XM * TNEW * k1152 * k12 / VREC;
      if (Ops::abs(P - PMEAN) - Ops::lit(.1) <= T(0)) break;
      PDIF = PMEAN - P;  // 1895
      PMEAN = Ops::lit(.75) * PMEAN + Ops::lit(.25) * P;
      if (sw[4] && tw.enabled) tw.type({f(PDIF, 12, 6)}, false);
      if (++iterations > 100000) throw ModelError(where("1895") + "delivery-pressure iteration does not converge (PMEAN " + std::to_string(d(PMEAN)) + ")");
    }
    PDEL() = PMEAN;  // 1897
    PINL() = Ops::lit(1.13) * PDEL();
    cur_.xmold = d(XMOLD);
    XMOLD = XM;
    TOLD = TNEW;
    // 1898 (inside the SW2 branch in 1965, A20): eq. 3.7 and 3.8
    // GHP=XK4*WMEAN*TNEW*(1.-(PATM/PDEL)**(1.-(1./G3))) as
    // -(((PATM/PDEL)**(-(1./G3-1.))-1.)*TNEW*WMEAN*XK4)
    if (kListingOrder)
      GHP = XK4 * WMEAN * TNEW * (Ops::lit(1.) - pw(PATM() / PDEL(), Ops::lit(1.) - (Ops::lit(1.) / G3()), "1898 (GHP)"));
    else
      GHP = -((pw(PATM() / PDEL(), -(Ops::lit(1.) / G3() - Ops::lit(1.)), "1898 (GHP)") - Ops::lit(1.)) * TNEW * WMEAN *
              XK4);
    SFC = Ops::div(F1() * Ops::lit(.0036), PERIOD * GHP);
    if (sw[2] && tw.enabled) {
      tw.type({"2/" + f(PD1, 10, 4) + f(PDM, 10, 4) + f(PB1, 10, 4) + f(Y0(), 10, 4) + f(Y00(), 10, 4) +
               f(TDEL, 10, 4) + f(PDEL(), 10, 4)});
      if (sw[3])
        tw.type({"3/ " + f(WDEL, 10, 6) + f(WMEAN, 10, 6) + f(TNEW, 12, 4) + f(PINL(), 12, 4) + f(GHP, 12, 4) + f(SFC, 12, 4)});
    }
    cur_.pd1 = d(PD1); cur_.pdm = d(PDM); cur_.pb1_idp = d(PB1); cur_.yoo = d(Y00());
    cur_.f_burnt = f_burnt_;
    cur_.tdel = d(TDEL); cur_.pdel = d(PDEL()); cur_.wdel = d(WDEL); cur_.wmean = d(WMEAN);
    cur_.tnew = d(TNEW); cur_.pinl = d(PINL()); cur_.ghp = d(GHP); cur_.sfc = d(SFC);
    cur_.xmdel = d(XMDEL); cur_.pmean_iterations = iterations;
    // 190: power-stroke curve constants
    B0() = PB1 * pw(CYB - Y0(), G5(), "190 (B0)");
    C0() = PC1 * pw(CYC - Y0(), G1(), "190 (C0)");
    D0() = PDM * pw(CYD + Y00(), G3(), "190 (D0)");
    PNB = PATM() - Ops::lit(1.);
  }

  // ---- 185..225: one power-stroke step; true when Y(2) <= 0 (ODP reached) -------------
  // at_191, if set, is called once at statement 191 (the operator's PAUSE 4).
  std::function<void(Program&)> at_191;
  bool power_step() {
    JB = 3;  // 185
    YB() = CYB - Y1();
    YC() = CYC - Y1();
    YD() = CYD + Y1();
    if (at_191) {
      auto h = std::move(at_191);
      at_191 = nullptr;
      h(*this);
    }
    if (Y1() - Y00() < T(0)) {  // 197
      JD = 3;
      sense_light(8);
    } else {
      JD = 4;
      if (test_light(8)) {  // 200 (A21)
        M = 1;
        H() = H1 * Ops::lit(.5);
      }
    }
    const T p600 = Ops::lit(600.);
    if (PD() - p600 >= T(0)) {  // 201, 202
      sense_light(13);
    } else if (PB() - p600 < T(0)) {  // 203, 2035
      if (test_light(13)) {
        M = 1;
        H() = H1;
      }
      sense_light(14);
    } else if (test_light(14)) {  // 2055
      M = 1;
      H() = H1 * Ops::lit(.5);
    }
    if (PC() - PINL() < T(0)) {  // 206
      sense_light(7);
      JC = 2;
    } else {
      JC = 3;
      if (test_light(7)) {  // 209
        M = 1;
        if (sw[3] && tw.enabled) tw.type({"COMP OUTL" + f4(Y1(), PB(), PC(), PD())});
      }
    }
    if (Y1() - YEXH() < T(0)) {  // 210
      sense_light(3);
    } else if (PD() - PDEL() <= T(0)) {  // 218
      JD = 1;
      if (test_light(11)) M = 1;
    } else {  // 216
      JD = 5;
      sense_light(11);
      if (test_light(3)) {  // 217
        M = 1;
        PDO1() = PD();
        if (sw[3] && tw.enabled) tw.type({"EX OP " + f4(Y1(), PB(), PC(), PD())});
      }
    }
    integrate();  // 224
    VB() = AB * YB();  // 226
    VC() = AC * YC();
    VD() = AD * YD();
    if (sw[4] && tw.enabled) tw.type({"P/ " + step_line()});  // 228
    observe(1);
    return Y2() <= T(0);  // 225
  }

  void run_power_stroke() {
    for (long n = 0;; ++n) {
      if (n >= max_steps_per_stroke) throw ModelError(where("225") + "power stroke did not reach an ODP in " + std::to_string(n) + " steps");
      if (power_step()) return;
    }
  }

  // ---- 229..233: outer dead point, engine speed, OML; then 129 ------------------------
  void outer_dead_point() {
    if (sw[2] && tw.enabled) tw.type({"ODP" + f(Y1(), 10, 4) + f(Y2(), 10, 4) + f(PB(), 10, 4)});
    PERIOD = X() - T_;  // 235
    T_ = X();
    double per = d(PERIOD);
    MM = PERIOD > T(0) ? Ops::fix(Ops::lit(60.) / PERIOD) : 0;  // MM=60./PERIOD (truncates)
    if (tw.enabled) tw.type({fmt_i(MM, 5) + " RPM"});
    cur_.x_odp = d(X()); cur_.y_odp = d(Y1()); cur_.ydot_odp = d(Y2()); cur_.pb_odp = d(PB());
    cur_.period = per; cur_.rpm = per > 0 ? 60.0 / per : 0; cur_.mm = MM;
    if (Y1() - YOML > T(0)) {  // 231, 232 (A13: the listing goes on)
      tw.type({"PISTON BEYOND OML "});
      cur_.beyond_oml = true;
    } else {
      PB1 = PB();
      PC1 = PC();
    }
    records_.push_back(cur_);
    begin_compression();
  }

  // One whole engine cycle: compression stroke, IDP, power stroke, ODP.
  void run_cycle() {
    run_compression_stroke();
    inner_dead_point();
    run_power_stroke();
    outer_dead_point();
  }

  // FUNCTION ACCEL(JB,JC,JD) and FMATH1 (eq. 4.6). YB, YC, YD are the main program's
  // (set at the start of the step, A1); only the blow-down (JD=5) uses the current Y(1).
  T accel() {
    switch (JB) {
      case 1: PB() = B0() * pw(YB(), -G4(), "ACCEL 11"); break;
      case 2: PB() = PBREF(); break;
      default: PB() = B0() * pw(YB(), -G5(), "ACCEL 13"); break;
    }
    switch (JC) {
      case 1: PC() = PCINT(); break;
      case 2: PC() = C0() * pw(YC(), -G1(), "ACCEL 17"); break;
      default: PC() = PINL(); break;
    }
    switch (JD) {
      case 1: PD() = PDEL(); break;
      case 2: PD() = D0() * pw(YD(), -G2(), "ACCEL 22"); break;
      case 3: PD() = PDMAX(); break;
      case 4: PD() = D0() * pw(YD(), -G3(), "ACCEL 24"); break;
      // PD=PD01-(PD01-PDEL)*(Y(1)-YEXH)*2. as -((Y(1)-YEXH)*2.*(PD01-PDEL)-PD01)
      default:
        PD() = kListingOrder ? PDO1() - (PDO1() - PDEL()) * (Y1() - YEXH()) * Ops::lit(2.)
                             : -((Y1() - YEXH()) * Ops::lit(2.) * (PDO1() - PDEL()) - PDO1());
        break;
    }
    return fmath1(PD());
  }

  // FMATH1(PD): eq. 4.6 with the arguments DMATH1 was given (PD,AD,PB,AB,PC,AC,PNB,
  // FRICT,Y(2),WK); friction is SIGN(FRICT,Y(2)) (A2): listings/dmath1.s subtracts FRICT
  // when Y(2) >= 0 and adds it when Y(2) < 0, ((((PD*AD-PB*AB)-PC*AC)+PNB*(AC-AD))-F)*WK.
  T fmath1(const T& pd) const {
    const T pbab = PB() * AB, pcac = PC() * AC, pnbt = (AC - AD) * PNB;
    const T s = pd * AD - pbab - pcac + pnbt;
    return (Y2() >= T(0) ? s - FRICT() : s + FRICT()) * WK();
  }

  const std::vector<CycleRecord>& records() const { return records_; }
  // The limit-cycle solver (limit_cycle.h) runs one cycle at a time on copies.
  void clear_records() { records_.clear(); }
  const CycleRecord& last_cycle() const { return records_.back(); }
  const CycleRecord& current_cycle() const { return cur_; }
  int cycle() const { return cycle_; }
  const Deck& deck() const { return deck_; }
  long steps() const { return steps_; }
  Intrkpmc<T>& integrator() { return rk_; }

  // Formatting helpers shared with the drivers.
  static std::string f(const T& v, int w, int dd) { return Ops::format_f(v, w, dd); }
  static double d(const T& v) { return Ops::to_double(v); }
  std::string step_line() const {  // FORMAT 538/560: F11.6,2F9.3,F10.1,3F9.3,F10.6
    return f(X(), 11, 6) + f(Y1(), 9, 3) + f(Y2(), 9, 3) + f(Z2(), 10, 1) + f(PB(), 9, 3) + f(PC(), 9, 3) +
           f(PD(), 9, 3) + f(H(), 10, 6);
  }

 private:
  void integrate() {
    rk_.step(M, X(), Y1(), Y2(), Z1(), Z2(), H(), [this] { return accel(); });
    ++steps_;
    if (!(d(Y1()) == d(Y1())) || !(d(Y2()) == d(Y2())))
      throw ModelError(where("167/224") + "the integration produced NaN (cycle " + std::to_string(cycle_) + ")");
  }
  void observe(int stroke) {
    if (on_step)
      on_step(StepSample{d(X()), d(Y1()), d(Y2()), d(Z2()), d(PB()), d(PC()), d(PD()), stroke, cycle_});
  }
  std::string f4(const T& a, const T& b, const T& c, const T& e) const {
    return f(a, 10, 4) + f(b, 10, 4) + f(c, 10, 4) + f(e, 10, 4);
  }
  T sq(const T& a) const {
    if (a < T(0)) throw ModelError(where("1892") + "SQRT of a negative temperature");
    return Ops::sqrt(a);
  }
  T pw(const T& base, const T& e, const char* stmt) const {
    if (!(base > T(0)))
      throw ModelError(where(stmt) + "** of a non-positive base " + std::to_string(d(base)) + " (piston position " +
                       std::to_string(d(Y1())) + ", cycle " + std::to_string(cycle_) + ")");
    return Ops::pow(base, e);
  }
  std::string where(const std::string& stmt) const {
    return (deck_.source.empty() ? std::string("model") : deck_.source) + ": statement " + stmt + ": ";
  }

  uint32_t lights_ = 0;
  Intrkpmc<T> rk_;
  std::vector<CycleRecord> records_;
  CycleRecord cur_;
  int cycle_ = 0;
  long steps_ = 0;
  double f_burnt_ = 0;
  Deck deck_;
};

}  // namespace sds::model
