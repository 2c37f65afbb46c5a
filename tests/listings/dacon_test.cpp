// dacon_test.cpp — listings/dacon.s on the emulated 920, its D-A converter and plotter.
//
//   CALL DACON(4,5,6,SC3,SC4,SC5)  -> POTs to channels 4, 5, 6 with FIX(v*2**23)
//   CALL DACON(7,1.)               -> EOM 014077, pen down (PENDOWN), DACON(7,0.) up (PENUP)
//
// DACON is assembled from listings/ and linked with fortran/runtime's fp.s and stmt.s; the
// caller is laid out as compiled code does it (XFA/XNA for the channels, FNA for the
// values, BRM DACON) on a Machine with the D-A interface of docs/DA-CONVERTER.md.
//
// Known inaccuracies: the run-time's message typer (0401) is not linked, so the error
// paths (ERR DANA, ERR DACH) are not exercised here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "emulator/machine.h"
#include "fortran/float39.h"
#include "fortran/runtime_abi.h"
#include "loader/assembler.h"
#include "loader/image.h"
#include "loader/linker.h"
#include "toolchain/build_program.h"
#include "tests/fortran/runtime_harness.h"

using sds::Word;
using sds::fortran::Real39;

namespace {

constexpr Word kProgram = 016000, kOperand = 016200;

class DaconRig {
 public:
  DaconRig() : m_(out_, err_) {
    std::vector<sds::loader::ObjectUnit> objs;
    for (const char* u : {"fortran/runtime/fp.s", "fortran/runtime/stmt.s", "listings/dacon.s"}) {
      std::string path = std::string(SDS_SOURCE_DIR) + "/" + u;
      auto r = sds::loader::assemble(sds::fortran::test::read_source(path), path);
      if (!r.ok()) throw std::runtime_error(r.errors());
      objs.push_back(*r.unit);
    }
    auto l = sds::loader::link(objs, {});
    if (!l.ok()) throw std::runtime_error("link: " + l.diagnostics[0].message);
    sds::loader::load_image(l.image, m_.cpu());
    dacon_ = l.entries.at("DACON");
  }
  struct Arg {
    bool real;
    long double v;
  };
  // One CALL DACON(...): the actuals at kOperand + 2k, argument POPs, BRM, HLT.
  sds::StopReason call(const std::vector<Arg>& args) {
    Word at = kProgram;
    auto& mem = m_.cpu().memory();
    for (std::size_t k = 0; k < args.size(); ++k) {
      Word cell = kOperand + 2 * static_cast<Word>(k);
      if (args[k].real) {
        Real39 r = Real39::from_long_double(args[k].v);
        mem.write(cell, r.lo());
        mem.write(cell + 1, r.hi());
      } else {
        mem.write(cell, static_cast<Word>(static_cast<std::int32_t>(args[k].v)) & sds::kWordMask);
      }
      const char* pop = k == 0 ? (args[k].real ? "FFA" : "XFA") : (args[k].real ? "FNA" : "XNA");
      mem.write(at++, (sds::fortran::abi::find_pop(pop)->code << 15) | cell);
    }
    mem.write(at++, 04300000 | dacon_);  // BRM DACON
    mem.write(at, 0);                     // HLT
    m_.cpu().regs().p = kProgram;
    return m_.cpu().run(2000000).reason;
  }
  sds::Machine& m() { return m_; }

 private:
  std::ostringstream out_, err_;
  sds::Machine m_;
  Word dacon_ = 0;
};

DaconRig::Arg I(int v) { return {false, static_cast<long double>(v)}; }
DaconRig::Arg F(long double v) { return {true, v}; }

}  // namespace

TEST(Dacon, ThreeChannelsOfTheOscilloscope) {
  DaconRig rig;
  ASSERT_EQ(rig.call({I(4), I(5), I(6), F(0.5), F(-0.25), F(0.125)}), sds::StopReason::Halt);
  const auto& s = rig.m().dac().samples();
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].channel, 4);
  EXPECT_EQ(s[1].channel, 5);
  EXPECT_EQ(s[2].channel, 6);
  EXPECT_EQ(s[0].word & 077770000, 020000000u);  // +0.5 of full scale, bits 0-11
  EXPECT_EQ(s[1].word & 077770000, 070000000u);  // -0.25
  EXPECT_EQ(s[2].word & 077770000, 004000000u);  // +0.125
  EXPECT_NEAR(s[0].volts, 5.0, 0.01);
  EXPECT_NEAR(s[1].volts, -2.5, 0.01);
}

TEST(Dacon, ClipsAtFullScale) {
  DaconRig rig;
  ASSERT_EQ(rig.call({I(1), I(2), F(3.0), F(-7.5)}), sds::StopReason::Halt);
  const auto& s = rig.m().dac().samples();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].word, 037777777u);  // +1 - 2**-23
  EXPECT_EQ(s[1].word, 040000000u);  // -1
}

// DACON gives the pen its EOM and returns at once; PENUP and PENDOWN count out the
// pen's 25 ms themselves (listings/penup.f), so the change is still pending here.
TEST(Dacon, ChannelSevenIsThePen) {
  DaconRig rig;
  auto& plotter = rig.m().dac().plotter();
  ASSERT_EQ(rig.call({I(7), F(1.0)}), sds::StopReason::Halt);  // PENDOWN's call
  EXPECT_FALSE(plotter.pen_down());
  plotter.advance(plotter.ready_time());
  EXPECT_TRUE(plotter.pen_down());
  ASSERT_EQ(rig.call({I(7), F(0.0)}), sds::StopReason::Halt);  // PENUP's call
  EXPECT_TRUE(plotter.pen_down());
  plotter.advance(plotter.ready_time());
  EXPECT_FALSE(plotter.pen_down());
  EXPECT_TRUE(rig.m().dac().samples().empty());  // the pen is no D-A channel
}

// PENUP and PENDOWN (listings/penup.f, pendown.f) return only when the pen has settled:
// their DO loop outlasts the plotter's 25 ms, so what the caller sends next is drawn
// with the pen where it asked.
TEST(Dacon, PenupAndPendownReturnWithThePenSettled) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(SDS_SOURCE_DIR);
  const fs::path main_f = fs::path(testing::TempDir()) / "pen_main.f";
  std::ofstream(main_f) << "      CALL PENDOWN\n      PAUSE 1\n      CALL PENUP\n      PAUSE 2\n      END\n";
  const auto l = sds::toolchain::build_program(
      {main_f, src / "listings/penup.f", src / "listings/pendown.f", src / "listings/dacon.s"},
      src / "fortran" / "runtime", 8192);
  ASSERT_TRUE(l.ok());
  std::ostringstream out, err;
  sds::Machine m(out, err);
  m.set_echo_typewriter(false);
  sds::loader::load_image(l.image, m.cpu());
  auto& plotter = m.dac().plotter();
  for (bool down : {true, false}) {
    const double called = m.cpu().seconds();
    ASSERT_EQ(m.cpu().run(2000000).reason, sds::StopReason::Halt) << err.str();  // PAUSE
    const double now = m.cpu().seconds();
    EXPECT_TRUE(plotter.ready(now)) << (down ? "PENDOWN" : "PENUP") << " returned at " << now;
    EXPECT_EQ(plotter.pen_down(), down);
    EXPECT_LT(now - called, 0.040);  // the count is the pen's time, not much more
  }
}
