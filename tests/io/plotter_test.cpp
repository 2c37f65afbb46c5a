// The D-A converter and XY plotter of docs/DA-CONVERTER.md: a program draws a square,
// the PNG's pixels show it, the emulated time is the pen's travel.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "emulator/machine.h"
#include "render/pictures.h"

using namespace sds;
namespace fs = std::filesystem;

namespace {
// The pictures are drawn by the render layer's writer, as in the application.
const bool kPictures = (render::install_pictures(), true);

Word scaled(double f) { return (static_cast<Word>(std::lround(f * 2048)) & 07777) << 12; }

struct Program {
  std::vector<Word> code;
  std::vector<Word> data;
  Word data_at = 01000;
  Word constant(Word v) {
    data.push_back(v);
    return data_at + static_cast<Word>(data.size() - 1);
  }
  void op(Word w) { code.push_back(w); }
  void point(double x, double y, bool wait = true) {
    op(000210071);                   // EOM 010071: channel 1
    op(001300000 | constant(scaled(x)));  // POT
    op(000210072);                   // EOM 010072: channel 2 -> plotter moves
    op(001300000 | constant(scaled(y)));
    if (wait) {
      const Word here = 0100 + static_cast<Word>(code.size());
      op(004014077);          // SKS 014077: plotter ready?
      op(000100000 | here);   // BRU *-1
    }
  }
  void pen(bool down) {
    op(down ? 000214077 : 000212077);
    const Word here = 0100 + static_cast<Word>(code.size());
    op(004014077);
    op(000100000 | here);
  }
  void load(Cpu& cpu) const {
    for (std::size_t i = 0; i < code.size(); ++i) cpu.memory().write(0100 + static_cast<Word>(i), code[i]);
    for (std::size_t i = 0; i < data.size(); ++i) cpu.memory().write(data_at + static_cast<Word>(i), data[i]);
  }
};

Program square() {
  Program p;
  p.point(0.2, 0.2);
  p.pen(true);
  p.point(0.8, 0.2);
  p.point(0.8, 0.8);
  p.point(0.2, 0.8);
  p.point(0.2, 0.2);
  p.pen(false);
  p.op(0);  // HLT
  return p;
}

struct Pixels {
  cairo_surface_t* s;
  explicit Pixels(const std::string& path) : s(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Pixels() { cairo_surface_destroy(s); }
  bool ok() const { return cairo_surface_status(s) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s); }
  // Brightness 0..255 of the pixel at (x, y), y down.
  int at(int x, int y) const {
    const unsigned char* d = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    const std::uint32_t px = *reinterpret_cast<const std::uint32_t*>(d + y * stride + 4 * x);
    return static_cast<int>(((px >> 16) & 0xff) + ((px >> 8) & 0xff) + (px & 0xff)) / 3;
  }
  // Darkest pixel within r of (x, y): the pen line is 2 px wide.
  int darkest(int x, int y, int r = 2) const {
    int m = 255;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) m = std::min(m, at(x + dx, y + dy));
    return m;
  }
};
}  // namespace

TEST(DaConverter, WordFormatIsATwelveBitFraction) {
  EXPECT_DOUBLE_EQ(io::DaConverter::fraction(040000000), -1.0);
  EXPECT_DOUBLE_EQ(io::DaConverter::fraction(0), 0.0);
  EXPECT_DOUBLE_EQ(io::DaConverter::fraction(037770000), 2047.0 / 2048);
  EXPECT_DOUBLE_EQ(io::DaConverter::fraction(020000000), 0.5);
  EXPECT_DOUBLE_EQ(io::DaConverter::fraction(000007777), 0.0);  // bits 12-23 ignored
}

TEST(DaConverter, ProgramDrawsASquareOnThePlotterPng) {
  const fs::path dir = fs::temp_directory_path() / ("sds_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ostringstream out, err;
  Machine m(out, err);
  ASSERT_TRUE(m.console().execute("att plot " + (dir / "square.png").string())) << err.str();
  ASSERT_TRUE(m.console().execute("att scope " + (dir / "scope.svg").string())) << err.str();
  ASSERT_TRUE(m.console().execute("att dac " + (dir / "da.csv").string())) << err.str();
  Program p = square();
  p.load(m.cpu());
  m.cpu().regs().p = 0100;
  Stop s = m.console().run_machine();
  ASSERT_EQ(s.reason, StopReason::Halt) << out.str();
  // Travel: (0,0) to (0.2,0.2) in 0.1 s, four 6-inch sides at 20 in/s, two pen moves.
  EXPECT_NEAR(m.cpu().seconds(), 0.1 + 0.025 + 4 * 0.3 + 0.025, 0.002);
  ASSERT_EQ(m.dac().plotter().strokes().size(), 1u);
  // One point a corner, however often the program polled the plotter on the way.
  const auto& st = m.dac().plotter().strokes()[0];
  ASSERT_EQ(st.size(), 5u);
  EXPECT_NEAR(st[2].x, 0.8, 1e-3);
  EXPECT_NEAR(st[2].y, 0.8, 1e-3);

  Pixels px((dir / "square.png").string());  // written at the halt
  ASSERT_TRUE(px.ok());
  ASSERT_EQ(px.width(), 1000);
  // On the sides (y up on paper, down in the picture): ink.
  EXPECT_LT(px.darkest(500, 800), 100);  // bottom side, y = 0.2
  EXPECT_LT(px.darkest(500, 200), 100);  // top, y = 0.8
  EXPECT_LT(px.darkest(200, 500), 100);  // left
  EXPECT_LT(px.darkest(800, 500), 100);  // right
  EXPECT_LT(px.darkest(200, 800), 100);  // a corner
  // Inside, outside and the pen-up approach from the origin: paper.
  EXPECT_EQ(px.at(500, 500), 255);
  EXPECT_EQ(px.at(100, 900), 255);
  EXPECT_EQ(px.at(900, 100), 255);
  EXPECT_EQ(px.darkest(150, 850), 255);

  std::ifstream svg(dir / "scope.svg");
  std::string head;
  std::getline(svg, head);
  EXPECT_NE(head.find("<?xml"), std::string::npos);
  std::ifstream csv(dir / "da.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line, "seconds,channel,volts,word");
  // Every row's seconds and volts read back as the very doubles the converter kept.
  const auto& samples = m.dac().samples();
  while (std::getline(csv, line)) {
    ASSERT_LT(static_cast<std::size_t>(rows), samples.size());
    std::istringstream row(line);
    std::string t, ch, v;
    std::getline(row, t, ',');
    std::getline(row, ch, ',');
    std::getline(row, v, ',');
    EXPECT_EQ(std::stod(t), samples[static_cast<std::size_t>(rows)].seconds) << line;
    EXPECT_EQ(std::stod(v), samples[static_cast<std::size_t>(rows)].volts) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 10);  // five points, two channels each
  m.finish();
  fs::remove_all(dir);
}

// A program that does not wait gets rounded corners: the servo turns towards the new
// target from where it is.
TEST(DaConverter, ThePenCutsCornersWhenTheProgramDoesNotWait) {
  io::Plotter p;
  p.pen(0, true);
  p.move_to(0.1, 1.0, 0.0);  // pen down since 0.025 s; heads right at 2 full scales/s
  p.move_to(0.2, 1.0, 1.0);  // at 0.2 s the pen is at x = 0.2 and turns to (1, 1)
  p.complete();
  ASSERT_EQ(p.strokes().size(), 1u);
  const auto& st = p.strokes()[0];
  ASSERT_EQ(st.size(), 3u);
  EXPECT_NEAR(st[1].x, 0.2, 1e-9);
  EXPECT_NEAR(st[1].y, 0.0, 1e-9);
  EXPECT_NEAR(st[2].x, 1.0, 1e-9);
  EXPECT_NEAR(st[2].y, 1.0, 1e-9);
}

TEST(DaConverter, PdfAndErrors) {
  const fs::path dir = fs::temp_directory_path() / ("sds_plot2_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ostringstream out, err;
  Machine m(out, err);
  EXPECT_FALSE(m.console().execute("att plot " + (dir / "x.jpg").string()));
  EXPECT_NE(err.str().find("must end in .png, .svg or .pdf"), std::string::npos);
  ASSERT_TRUE(m.console().execute("att plot " + (dir / "x.pdf").string()));
  m.cpu().memory().write(0100, 001300200);  // POT with nothing alerted
  m.cpu().regs().p = 0100;
  Stop s = m.console().run_machine();
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("POT with no device alerted"), std::string::npos);
  m.finish();
  std::ifstream pdf(dir / "x.pdf");
  std::string head;
  std::getline(pdf, head);
  EXPECT_EQ(head.substr(0, 5), "%PDF-");
  fs::remove_all(dir);
}

// The oscilloscope in XY mode: a dot at every update of channel 6 (horizontal) for
// channels 4 and 5, 1 V an inch, the origin where the position control puts it; the
// erase button clears what was stored before.
TEST(DaConverter, OscilloscopeInXyModeWritesADotAtEachHorizontalUpdate) {
  std::ostringstream out, err;
  Machine m(out, err);
  Program p;
  auto channel = [&](int ch, double volts) {
    p.op(000210070 | static_cast<Word>(ch));     // EOM 01007n
    p.op(001300000 | p.constant(scaled(volts / 10.0)));  // POT
  };
  for (int i = 0; i < 5; ++i) channel(4, 1.0 + i), channel(5, -1.0), channel(6, 2.0 * i);
  p.op(0);  // HLT
  p.load(m.cpu());
  m.cpu().regs().p = 0100;
  ASSERT_EQ(m.console().run_machine().reason, StopReason::Halt) << out.str() << err.str();
  const io::DaConverter& dac = m.dac();
  const auto dots = io::scope_xy_dots(dac.samples(), 0, dac.samples().size(), 4, 5.0);
  ASSERT_EQ(dots.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(dots[static_cast<std::size_t>(i)].x, 2.0 * i, 0.01);
    EXPECT_NEAR(dots[static_cast<std::size_t>(i)].y, 5.0 + 1.0 + i, 0.01);
  }
  // Channel 5 at -1 V, with the origin at the bottom edge: off the face, not written.
  EXPECT_TRUE(io::scope_xy_dots(dac.samples(), 0, dac.samples().size(), 5, 0.0).empty());
  m.dac().erase_scope();
  EXPECT_EQ(dac.scope_erased_at(), dac.samples().size());
  const fs::path png = fs::temp_directory_path() / ("sds_scope_xy_" + std::to_string(::getpid()) + ".png");
  std::string e;
  ASSERT_TRUE(render::write_scope_xy({dots}, 5.0, png.string(), e)) << e;
  Pixels px(png.string());
  ASSERT_TRUE(px.ok());
  EXPECT_EQ(px.width(), 1000);
  EXPECT_GT(px.at(200, 300), 100);  // the dot at (2 in, 7 in): green
  EXPECT_EQ(px.at(550, 550), 0);    // the face between graticule lines: black
  fs::remove(png);
}

// `set dac scope=xy origin=5 erase` from the console.
TEST(DaConverter, ConsoleSetsTheOscilloscopeMode) {
  std::ostringstream out, err;
  Machine m(out, err);
  EXPECT_TRUE(m.console().execute("set dac scope=xy origin=5 erase")) << err.str();
  EXPECT_EQ(m.dac().scope_mode, io::ScopeMode::XY);
  EXPECT_DOUBLE_EQ(m.dac().scope_origin_y, 5.0);
  EXPECT_TRUE(m.console().execute("set dac scope=time"));
  EXPECT_EQ(m.dac().scope_mode, io::ScopeMode::Time);
  EXPECT_FALSE(m.console().execute("set dac scope=polar"));
}
