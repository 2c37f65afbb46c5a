// annotate.h — a picture that explains itself: the emulated paper or tube (a PNG the
// D-A converter's picture writer made) copied pixel for pixel into a larger picture
// whose margins carry the caption, the axis names and the scale.
//
//   Annotation a;
//   a.title = "Figure E7";
//   a.caption = "Diesel Pressure (P_d) vs. Stroke (Scale: 200 p.s.i. per inch)";
//   a.x = {"stroke Y(1)", "in", 1, 0};      // 1 in per inch, zero at the left edge
//   a.y = {"diesel pressure P_d", "psi", 200, 0};
//   std::string e;
//   Origin at;
//   annotate_picture("figure-E7.png", a, "figure-E7-annotated.png", e, &at);
//   // figure-E7-annotated.png: the tube's pixels at (at.x, at.y), ticks every inch labelled
//   // 0 ... 10 in and 0 ... 2000 psi, the caption above, the axis names beside.
//
// The emulated picture is never redrawn: its pixels are copied unscaled at an integer
// offset (returned in `at`), so the annotated picture holds it unchanged and the
// emulated file itself stays as the device wrote it.
//
// Known inaccuracies: text uses Cairo's toy font API; PNG in, PNG out only.
#pragma once

#include <string>
#include <vector>

namespace sds::render {

// One axis of the emulated picture: what it shows, in which unit, how many units an
// inch of paper is, and where the variable is zero (inches from the left / bottom edge).
// per_inch == 0: the axis has no scale (only the name is drawn).
struct Axis {
  std::string name;
  std::string unit;
  double per_inch = 0;
  double zero_in = 0;
};

struct Annotation {
  std::string title;    // "Figure E7"
  std::string caption;  // the memo's caption
  Axis x, y;
  double inches = 10;   // the emulated picture's width in inches (its pixels / inches = pixels an inch)
  std::vector<std::string> notes;  // lines under the picture (how it was made)
};

// Where the emulated picture's upper left pixel sits in the annotated one.
struct Origin {
  int x = 0, y = 0;
};

// Reads the PNG `emulated`, writes `annotated` (PNG) with the emulated pixels at `*at`;
// false with `error` when either file fails.
bool annotate_picture(const std::string& emulated, const Annotation& a, const std::string& annotated,
                      std::string& error, Origin* at = nullptr);

}  // namespace sds::render
