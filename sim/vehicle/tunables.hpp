// What play's tuning panel offers of a vehicle's parameters: those the parameter table marks
// live (seed 000's authors tuned these by trial, sec. 4.1-4.5: the steering gains of eq. 3,
// the stabiliser's springs and dampers, the rider's mount, the thrust point), each element of
// a vector by itself ("rider.spring_n_per_m[2]"), within the table's range.
#pragma once

#include <string>
#include <vector>

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

std::vector<Tunable> vehicle_tunables(const VehicleParams& params);
// Sets one (false: not a live key, or the value outside its range or not a number).
bool set_vehicle_tunable(VehicleParams& params, const std::string& key, double value);

}  // namespace singletrack
