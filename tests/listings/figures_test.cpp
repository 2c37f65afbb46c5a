// figures_test.cpp — the memo's Appendix E figures from the emulated 920's plotter and
// oscilloscope (listings/figures.h, the same function as `sds920 figures`): the pictures
// are not blank, the ink stays on the paper / the tube's face, and the traced curves
// span what the native model (model/) computes for the same engine cycles, read back
// through the memo's scales (200 psi per inch and so on).
//
// Known inaccuracies: the D-A converter has 12 bits (full scale 10 in, so 1/200 in a
// step) and the emulated and native runs agree in the typed digits only (NOTES.md A19),
// so extents are compared within 1 %.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/pictures.h"
#include "tests/common/shared.h"
#include "tests/listings/figures_test_util.h"

using namespace figures_test;
using sds::listings::make_figures;

TEST(Figures, UnknownFigureIsRefusedAndNothingRuns) {
  FiguresOptions o = options("unknown");
  o.only = {"E13"};
  auto r = make_figures(o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("unknown figure E13"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(o.out / "figures.md"));
}

// E2, E4: no D-A channel can carry W_del, W_mean or the RPM, so they are plotted from the
// emulated typewriter's "3/" and "nnnn RPM" lines; the RPM equal the native model's.
TEST(Figures, MassFlowAndEngineSpeedFromTheTypewriter) {
  FiguresOptions o = options("e2e4");
  o.only = {"E2", "e4"};  // lower case accepted
  o.start_cycles = 3;
  auto r = make_figures(o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.figures.size(), 2u);
  const FigureResult& e2 = r.figures[0];
  const FigureResult& e4 = r.figures[1];
  ASSERT_TRUE(e2.made && e4.made);
  EXPECT_EQ(e2.device, "typewriter");
  ASSERT_EQ(e4.ink.size(), 1u);
  ASSERT_EQ(e4.ink[0].size(), 3u);
  sds::model::RunOptions mo;
  mo.cycles = 3;
  const auto native = sds::model::run_odp_start<double>(sds::model::appendix_e_deck(), mo);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(e4.ink[0][i].x, static_cast<double>(i + 1));
    EXPECT_NEAR(e4.ink[0][i].y, native.cycles[i].mm, 1.0) << "cycle " << i + 1;  // typed as I5
  }
  ASSERT_EQ(e2.ink.size(), 2u);  // W_del and W_mean, one point per cycle, both positive
  ASSERT_GE(e2.ink[0].size(), 2u);
  for (const auto& st : e2.ink)
    for (const auto& p : st) EXPECT_GT(p.y, 0.0);
  for (const char* f : {"figure-E2.png", "figure-E4.png"}) EXPECT_GT(ink_pixels(o.out / f, false), 500) << f;
  for (const FigureResult* f : {&e2, &e4}) {  // the chart inside the caption's margin, unchanged
    const Annotated a = compare_annotated(o.out, *f);
    EXPECT_EQ(a.differing, 0) << f->number;
    EXPECT_GT(a.margin_ink, 1000) << f->number;
  }
  std::ifstream md(o.out / "figures.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("**E2**"), std::string::npos);
  EXPECT_NE(ss.str().find("typewriter"), std::string::npos);
}

// E7/E8: after 3 cycles, §5.1's "change output mode" and "change variables displayed",
// one cycle on the tube: P_d and P_c against stroke at the memo's 200 and 20 psi per inch.
TEST(Figures, DieselAndCompressorPressureAgainstStrokeOnTheTube) {
  FiguresOptions o = options("e7");
  o.only = {"E7", "E8"};
  o.settle_cycles = 3;
  o.record_cycles = 1;
  auto r = make_figures(o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.figures.size(), 2u);
  const FigureResult& e7 = r.figures[0];
  const FigureResult& e8 = r.figures[1];
  ASSERT_TRUE(e7.made && e8.made);
  EXPECT_EQ(e7.first_cycle, 4);
  EXPECT_EQ(e7.last_cycle, 4);
  EXPECT_GT(ink_pixels(o.out / e7.file, true), 1000);
  EXPECT_GT(ink_pixels(o.out / e8.file, true), 1000);

  const auto steps = native(4, 4);
  ASSERT_FALSE(steps.empty());
  const auto [ylo, yhi] = range(steps, [](auto& s) { return s.y; });
  const auto [pdlo, pdhi] = range(steps, [](auto& s) { return s.pd; });
  const auto [pclo, pchi] = range(steps, [](auto& s) { return s.pc; });
  const Box b7 = box(e7), b8 = box(e8);
  EXPECT_GT(b7.n, 300u);
  // x: the stroke, 1 inch per inch, from the IDP to the ODP.
  EXPECT_NEAR(b7.x0, ylo, 0.02);
  EXPECT_NEAR(b7.x1, yhi, 0.02);
  // y: 200 psi per inch (E7), 20 psi per inch (E8), zero at the bottom.
  EXPECT_NEAR(b7.y1 * e7.y_per_inch, pdhi, 0.01 * pdhi);
  EXPECT_NEAR(b7.y0 * e7.y_per_inch, pdlo, 0.01 * pdhi);
  EXPECT_NEAR(b8.y1 * e8.y_per_inch, pchi, 0.01 * pchi);
  EXPECT_NEAR(b8.y0 * e8.y_per_inch, pclo, 0.01 * pchi);
  EXPECT_GT(pdhi, 3 * pchi);  // the two traces are different channels (4 and 5)
  // The annotated pictures hold the tube's pixels unchanged, with caption and axes around.
  for (const FigureResult* f : {&e7, &e8}) {
    EXPECT_EQ(f->annotated, "figure-" + f->number + "-annotated.png");
    const Annotated a = compare_annotated(o.out, *f);
    EXPECT_EQ(a.differing, 0) << f->annotated;
    EXPECT_GT(a.margin_ink, 5000) << f->annotated;
  }
  EXPECT_TRUE(fs::exists(o.out / "decks" / "steady-parameters.dat"));
}

// E1: the start on the strip chart (TIMEPLOT, mode 1) from cards punched for it.
TEST(Figures, DeliveryPressureStripChartOfTheStart) {
  FiguresOptions o = options("e1");
  o.only = {"E1"};
  o.start_cycles = 3;
  auto r = make_figures(o);
  ASSERT_TRUE(r.ok) << r.message;
  const FigureResult& f = r.figures.at(0);
  ASSERT_TRUE(f.made);
  EXPECT_GT(ink_pixels(o.out / f.file, false), 1000);
  const Box b = box(f);
  // The pen stayed on the paper, and moved across it.
  EXPECT_GE(b.x0, 0.0);
  EXPECT_LE(b.x1, 10.0);
  EXPECT_GE(b.y0, 0.0);
  EXPECT_LE(b.y1, 10.0);
  // Three cycles at .1 s per inch: the curve (not the axes, which span the paper) ends
  // at the time of the third ODP; PD peaks at PDMAX = 1500 psi on the first cycle.
  const auto steps = native(1, 3);
  const double t1 = range(steps, [](auto& s) { return s.x; }).second;
  const double pdhi = range(steps, [](auto& s) { return s.pd; }).second;
  // The curve is the last stroke (XYAXES drew the axes first, 115-120). It begins with
  // the pen coming down from the top edge at x = 0 (353's SETPEN puts the pen at
  // (BX + PD)/YS, 10 inches too high for TIMEPLOT's strip: clipped), so the top is read
  // away from the edge.
  ASSERT_GE(f.ink.size(), 2u);
  double last_x = 0, top = 0;
  for (const auto& p : f.ink.back()) {
    last_x = std::max(last_x, p.x);
    if (p.x > 0.05) top = std::max(top, p.y);
  }
  EXPECT_NEAR(last_x * f.x_per_inch, t1, 0.003);
  EXPECT_NEAR(top * f.y_per_inch, pdhi, 0.01 * pdhi);
  EXPECT_NEAR(pdhi, 1500.0, 1.0);
  const Annotated a = compare_annotated(o.out, f);
  EXPECT_EQ(a.differing, 0);
  EXPECT_GT(a.margin_ink, 5000);
  std::ifstream md(o.out / "figures.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("(annotated: `figure-E1-annotated.png`)"), std::string::npos) << ss.str();
}

// The captions the annotated pictures carry are the memo's (App. E, "FIGURE En" and the
// lines under it), word for word; E3 and E11, which have none in the OCR, say so.
TEST(Figures, AnnotationCaptionsAreTheMemos) {
  SDS_REQUIRE_SHARED("seed/000_2a5ec637940c26d5.txt");
  std::ifstream in(sds::test::shared_path("seed/000_2a5ec637940c26d5.txt"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string memo = ss.str();
  // Without blanks, line ends and parentheses: the OCR breaks the captions over lines.
  auto squeeze = [](std::string t) {
    std::string o;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t.compare(i, 2, "^2") == 0) o += "\u00b2", ++i;  // in./sec.^2: the OCR's superscript two
      else if (!std::isspace(static_cast<unsigned char>(t[i])) && t[i] != '(' && t[i] != ')') o += t[i];
    }
    return o;
  };
  const auto legends = sds::listings::figure_legends();
  ASSERT_EQ(legends.size(), 12u);
  int memo_captions = 0;
  for (const auto& l : legends) {
    if (!l.memo_caption) {
      EXPECT_NE(l.caption.find("no caption in the OCR"), std::string::npos) << l.number;
      EXPECT_EQ(memo.find("FIGURE " + l.number + "\n"), std::string::npos) << l.number;
      continue;
    }
    ++memo_captions;
    const std::size_t at = memo.find("FIGURE " + l.number + "\n");
    ASSERT_NE(at, std::string::npos) << l.number;
    const std::size_t end = memo.find("FIGURE ", at + 7);
    const std::string block = squeeze(memo.substr(at, end == std::string::npos ? std::string::npos : end - at));
    EXPECT_NE(block.find(squeeze(l.caption)), std::string::npos) << l.number << ": " << l.caption;
  }
  EXPECT_EQ(memo_captions, 10);
}

// The axes' scale is what the D-A scaling makes of an inch (NOTES.md P7): where the memo's
// caption gives a scale ("Scale: 200 p.s.i. per inch") it is the vertical axis's.
TEST(Figures, AnnotationScalesAreTheCaptions) {
  for (const auto& l : sds::listings::figure_legends()) {
    EXPECT_FALSE(l.x.name.empty()) << l.number;
    EXPECT_FALSE(l.y.name.empty()) << l.number;
    if (l.number == "E2" || l.number == "E4") {  // charts of typed values, axes of their own
      EXPECT_EQ(l.y.per_inch, 0.0);
      continue;
    }
    EXPECT_GT(l.x.per_inch, 0.0) << l.number;
    EXPECT_GT(l.y.per_inch, 0.0) << l.number;
    const std::size_t s = l.caption.find("Scale: ");
    if (s == std::string::npos || l.number == "E11") continue;  // E11's is the time axis's
    std::string n;
    for (std::size_t i = s + 7; i < l.caption.size() && (std::isdigit(static_cast<unsigned char>(l.caption[i])) ||
                                                        l.caption[i] == ',' || l.caption[i] == '.');
         ++i)
      if (l.caption[i] != ',') n += l.caption[i];
    EXPECT_DOUBLE_EQ(l.y.per_inch, std::stod(n)) << l.number;
  }
}

// An annotation needs the emulated picture: a missing one, or an annotated path that
// cannot be written, is an error naming the file.
TEST(Figures, AnnotationErrorsNameTheFile) {
  const fs::path d = scratch("annotate-errors");
  fs::create_directories(d);
  sds::render::Annotation a;
  a.caption = "x";
  std::string e;
  EXPECT_FALSE(sds::render::annotate_picture((d / "absent.png").string(), a, (d / "out.png").string(), e));
  EXPECT_NE(e.find("absent.png: cannot read picture"), std::string::npos) << e;
  std::string e2;
  ASSERT_TRUE(sds::render::write_plot({{{0, 0}, {1, 1}}}, (d / "p.png").string(), e2)) << e2;
  EXPECT_FALSE(sds::render::annotate_picture((d / "p.png").string(), a, (d / "no" / "such" / "out.png").string(), e));
  EXPECT_NE(e.find("out.png: cannot write picture"), std::string::npos) << e;
  EXPECT_TRUE(sds::render::annotate_picture((d / "p.png").string(), a, "/dev/full", e) == false);
}


// E12: the IDP start of §5.2 with PD = PDMAX = 1000 psi entered at PAUSE 3: the plotter
// (MO 2: channel 1 = SC(7), .01 s per inch; channel 2 = SC(3), 200 psi per inch) starts
// on the 5-inch line of the constant-pressure combustion and runs to the right edge.
TEST(Figures, DieselPressureDuringTheInnerDeadPointStart) {
  FiguresOptions o = options("e12");
  o.only = {"E12"};
  auto r = make_figures(o);
  ASSERT_TRUE(r.ok) << r.message;
  const FigureResult& f = r.figures.at(0);
  ASSERT_TRUE(f.made);
  EXPECT_GT(ink_pixels(o.out / f.file, false), 1000);
  ASSERT_GE(f.ink.size(), 2u);  // the axes (XYAXES), then the curve
  double right = 0, top = 0;
  int plateau = 0;
  for (const auto& p : f.ink.back()) {
    right = std::max(right, p.x), top = std::max(top, p.y);
    if (p.x > 0.02 && p.x < 0.1) {
      EXPECT_NEAR(p.y * f.y_per_inch, 1000.0, 2.5) << p.x;  // PD held at PDMAX (1875)
      ++plateau;
    }
  }
  EXPECT_GT(plateau, 3);
  EXPECT_GT(right, 9.95);  // .1 s of engine time
  EXPECT_LE(right, 10.0);
  EXPECT_LE(top, 10.0);
  EXPECT_GE(f.last_cycle, 3);  // the engine keeps running: ODP, IDP, ODP ... on the paper
}
