// dac.h — the 6-channel D-A converter, the XY plotter on channels 1-2 and the memory
// oscilloscope, as defined in docs/DA-CONVERTER.md (not a historical interface).
//
//   DaConverter dac;  io.add(&dac);              // units 071-076 channels, 077 plotter
//   // EOM 014077 (pen down) / EOM 010071 / POT X / EOM 010072 / POT Y / SKS 014077
//   dac.plotter().strokes()                       // the ink on the paper, 0..1 units
//   dac.attach_plot("fig.png"); dac.render();      // PNG (or .svg, .pdf) by the PictureWriter
//   dac.attach_csv("da.csv");                      // seconds,channel,volts,word
//   dac.scope_mode = ScopeMode::XY; dac.erase_scope();  // the storage tube in XY
//
// POT word: bits 0-11 a 12-bit two's-complement fraction of full scale (±10 V).
// Channel 1 latches X; channel 2 loads Y and sends (X,Y) to the plotter, whose pen
// slews at 20 in/s over 10 x 10 in paper with zero at the lower left; pen up/down
// takes 25 ms; a D-A channel settles in 20 us (a POT to it before then waits).
//
// Pictures: the converter keeps the pen's strokes and the samples; an io::PictureWriter
// draws them into files (render/pictures.h installs the Cairo one). Without a writer,
// `att plot` and `att scope` answer that pictures are not available in this build.
//
// Known inaccuracies: all of it is a plausible definition (the lab's hardware is
// unknown); the pen has no acceleration limit or overshoot; pictures are rendered at
// stops, not continuously.
#pragma once

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "emulator/io/io_system.h"

namespace sds::io {

struct PlotPoint {
  double x, y;
};

// The XY recorder: a servo pen following a target, in emulated seconds.
class Plotter {
 public:
  void move_to(double t, double x, double y);  // new target (fractions of full scale)
  void pen(double t, bool down);               // takes effect pen_seconds later
  bool ready(double t);                        // at its target and the pen settled
  void advance(double t);                      // move the pen up to time t
  void complete();                             // let every motion finish
  // Time at which ready() becomes true, given no new commands.
  double ready_time() const;
  const std::vector<std::vector<PlotPoint>>& strokes() const { return strokes_; }
  std::size_t points() const { return points_; }  // in all strokes
  PlotPoint position() const { return pos_; }
  bool pen_down() const { return down_; }
  void clear();

  double inches_per_second = 20.0;
  double paper_inches = 10.0;
  double pen_seconds = 0.025;

 private:
  void step_to(double t);
  void mark();  // add the pen's position to the current stroke (pen down)
  PlotPoint pos_{0, 0}, target_{0, 0};
  double t_ = 0;
  bool down_ = false;
  bool pen_pending_ = false, pen_next_ = false;
  double pen_at_ = 0;
  std::vector<std::vector<PlotPoint>> strokes_;
  std::size_t points_ = 0;
};

struct DaSample {
  double seconds;
  int channel;
  double volts;
  Word word;
};

// The memory oscilloscope's sweep: channels 4-6 against emulated time, or XY: a dot at
// every update of channel 6 (the horizontal deflection) for channels 4 and 5 vertically,
// 1 V an inch on a 10 x 10 in face, as the memo's Figures E5-E10 (phase plane, pressure
// against stroke) were taken (docs/DA-CONVERTER.md).
enum class ScopeMode { Time, XY };

class DaConverter final : public Device {
 public:
  // What one run may keep for its pictures (docs/LIMITS.md): 4,000,000 samples (128 MB,
  // some 1,300 engine cycles of the memo's program) and 1,000,000 points of ink on the
  // plotter's paper (16 MB; a point needs a POT to channel 2). The next POT beyond either stops the machine with an I/O
  // error naming the limit; what was kept (and the CSV file) is complete up to then.
  static constexpr std::size_t kMaxDaSamples = 4'000'000;
  static constexpr std::size_t kMaxPlotPoints = 1'000'000;
  DaConverter() : Device("DAC") {}
  bool has_unit(unsigned u) const override { return u >= 071 && u <= 077; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle) override {}
  IoStatus command(Word inst, Cycle now) override;
  IoStatus test(Word inst, unsigned cond, Cycle now, bool& skip) override;
  IoStatus pot(Word value, Cycle now) override;
  void flush() override;
  void finish() override;

  static double fraction(Word w);  // bits 0-11 as a fraction of full scale
  Plotter& plotter() { return plotter_; }
  const std::vector<DaSample>& samples() const { return samples_; }
  double volts(int channel) const { return volts_.at(static_cast<std::size_t>(channel)); }

  bool attach_csv(const std::string& path, std::string& error);
  bool attach_plot(const std::string& path, std::string& error);
  bool attach_scope(const std::string& path, std::string& error);
  void detach_csv();
  void detach_plot();
  void detach_scope();
  // Renders the attached plot/scope pictures now (also done by flush()).
  bool render(std::string* error = nullptr);
  std::string describe() const;

  double settle_seconds = 20e-6;
  ScopeMode scope_mode = ScopeMode::Time;
  double scope_origin_y = 0;  // XY: where 0 V is, inches above the face's lower edge
  // The storage tube's erase button: the picture shows the samples from here on.
  void erase_scope() { scope_from_ = samples_.size(); }
  std::size_t scope_erased_at() const { return scope_from_; }

 private:
  int channel_ = 0;  // alerted channel 1-6
  std::array<double, 7> volts_{};
  std::array<Cycle, 7> settled_{};
  double x_latch_ = 0;
  Plotter plotter_;
  std::vector<DaSample> samples_;
  std::string render_one(bool plot) const;
  void rendered(const std::string& error);  // a picture that failed: the write error
  std::ofstream csv_;
  std::string csv_path_, plot_path_, scope_path_;
  std::size_t scope_from_ = 0;
  Cycle last_now_ = 0;
};

// Where the pictures go: PNG, SVG or PDF files by the file's extension.
class PictureWriter {
 public:
  virtual ~PictureWriter() = default;
  // Strokes (fractions of full scale, zero at the lower left) on 10 x 10 in paper.
  virtual bool plot(const std::vector<std::vector<PlotPoint>>& strokes, const std::string& path,
                    std::string& error) const = 0;
  // The memory oscilloscope against time: samples, ±10 V vertical.
  virtual bool scope(const std::vector<DaSample>& samples, const std::string& path, std::string& error) const = 0;
  // XY traces (inches) on the tube's face, with its graticule and the zero line.
  virtual bool scope_xy(const std::vector<std::vector<PlotPoint>>& traces, double origin_y, const std::string& path,
                        std::string& error) const = 0;
};
// The process's picture writer: nullptr until one is installed (render::install_pictures).
const PictureWriter* picture_writer();
void set_picture_writer(const PictureWriter* writer);

// XY: the dots samples[from, to) write for `vertical_channel` (4 or 5), one at each update
// of channel 6, in inches from the face's lower left (0 V of the vertical at origin_y);
// dots off the 10 x 10 in face are not written.
std::vector<PlotPoint> scope_xy_dots(const std::vector<DaSample>& samples, std::size_t from, std::size_t to,
                                     int vertical_channel, double origin_y);

}  // namespace sds::io
