// The solids make_models builds its models from, appended to a glTF primitive: capped cylinders
// (optionally skinned), tori (tyres and rims) and boxes. Metres, Singletrack's z-up frame.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "gltf_writer.hpp"

namespace singletrack::tools {

using V3 = std::array<double, 3>;

V3 sub(V3 a, V3 b);
V3 add(V3 a, V3 b);
V3 scale(V3 a, double s);
double length(V3 a);

// Four joint indices and four weights for a vertex at t along a cylinder (0 at a, 1 at b).
using WeighFn = std::function<void(double t, std::uint16_t* joints, float* weights)>;

// Every shape writes normals with its vertices, so that shapes may share a primitive.
// A capped cylinder from a to b of radius r with `sides` sides; with `weigh`, skinned.
void cylinder(GltfPrimitive& p, V3 a, V3 b, double r, int sides, const WeighFn& weigh = nullptr);
// A torus about the y axis through `centre` (a wheel's plane is x-z): ring radius `major`,
// section radius `minor`.
void torus(GltfPrimitive& p, V3 centre, double major, double minor, int ring, int section);
// An axis-aligned box.
void box(GltfPrimitive& p, V3 centre, V3 half_extents);

}  // namespace singletrack::tools
