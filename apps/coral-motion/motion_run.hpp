#pragma once
/// coral-motion: lines of a case with end B driven by a prescribed motion.
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct MotionRunOptions {
  std::string harmonic;      ///< "surge_amp,heave_amp,period" (m, m, s); empty: none
  std::string motion_file;   ///< time x y z [s, m] (MoorDyn layout); empty: none
  double duration = -1.0;    ///< [s] < 0: whole file / 5 periods
  double dt = 0.02;          ///< [s]
  double axial_damping = 0.0;///< ζ of the element axial mode
  std::string sea_state;     ///< current of this sea state (empty: none)
};

void run_motion(const CommonOptions& common, const MotionRunOptions& opt);

}  // namespace coral::app
