// Designs built in code for the physics tests: closed-form shapes, no files involved.
#pragma once

#include <string>

#include "bamboo/design.h"
#include "bamboo/io.h"

namespace bamboo::test {

/// A rectangle [x0, x1] x [-half_chord, half_chord] in wing-local metres.
inline std::vector<Eigen::Vector2d> rectangle(double x0, double x1, double half_chord) {
  return {{x0, -half_chord}, {x1, -half_chord}, {x1, half_chord}, {x0, half_chord}};
}

/// A copter with `count` identical rectangular blades evenly spaced around the stick.
inline Design rotor(int count, double span_m = 0.08, double chord_m = 0.02,
                    double angle_rad = deg_to_rad(20.0)) {
  Design d;
  d.name = "test rotor";
  for (int j = 0; j < count; ++j) {
    Wing w;
    w.outline_m = rectangle(0.0, span_m, chord_m / 2.0);
    w.mounting_direction_rad = 2.0 * kPi * j / count;
    w.mounting_angle_rad = angle_rad;
    d.wings.push_back(w);
  }
  return d;
}

/// An example design from data/designs/ by its file stem, e.g. "classic-two-blade".
inline Design example(const std::string& stem) {
  return read_design_json(
      read_text_file(std::string(BAMBOO_DATA_DIR) + "/designs/" + stem + ".bamboo.json"));
}

}  // namespace bamboo::test
