// pictures.h — the D-A converter's pictures drawn with Cairo (render/canvas.h): the XY
// plotter's paper and the memory oscilloscope's face, as PNG, SVG or PDF.
//
//   render::install_pictures();          // from here on `att plot fig.png`, `att scope tube.svg` work
//   std::string e;
//   render::write_plot(dac.plotter().strokes(), "paper.png", e);
//
// The devices (sds_devices) know no Cairo: the D-A converter keeps its samples and the
// pen's strokes and hands them to an io::PictureWriter. install_pictures() makes these
// functions the process's writer; the application and the reproduction install it.
//
// Known inaccuracies: the plotter's pen is a 0.5 mm round line of one colour; the
// oscilloscope's dots do not fade.
#pragma once

#include <string>
#include <vector>

#include "emulator/io/dac.h"

namespace sds::render {

// Strokes (fractions of full scale, zero at the lower left) on 10 x 10 in paper.
bool write_plot(const std::vector<std::vector<io::PlotPoint>>& strokes, const std::string& path,
                std::string& error);
// The memory oscilloscope against time: the samples' volts, ±10 V vertical.
bool write_scope(const std::vector<io::DaSample>& samples, const std::string& path, std::string& error);
// XY traces (inches from the lower left) on the tube's 10 x 10 in face, with its
// graticule and the zero line of the position control at origin_y.
bool write_scope_xy(const std::vector<std::vector<io::PlotPoint>>& traces, double origin_y,
                    const std::string& path, std::string& error);

// Makes the functions above the D-A converter's picture writer (io::set_picture_writer).
void install_pictures();

}  // namespace sds::render
