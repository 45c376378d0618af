// Indicators the HUD shows (seed 001 sec. 2.7 and 3.3), computed in the simulation.
#pragma once

namespace singletrack {

struct IndicatorColour {
  double r = 0, g = 0, b = 0;  // 0..1
};

// Green at 0 (fresh, safe), through yellow at 0.5, to red at 1 and beyond.
IndicatorColour indicator_colour(double value);

// The lean danger itself is probe/crash_rules.hpp: lean_danger_from_lean / _from_bank.

}  // namespace singletrack
