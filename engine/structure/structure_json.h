// JSON readers for the structural model types. Every reader validates what it returns and throws
// ew::InputError naming the JSON path (`model.masses[3].mass: expected a positive number, got -2`).
//
// Lumped network:
//   {"parameters": [{"name": "m", "value": 0.894},
//                   {"name": "k", "of": "m", "center": 1, "coefficients": [900, 700, -2000]}],
//    "masses":  [{"name": "m1", "mass": "m", "position": [0, 0]}, {"mass": 0.894}],
//    "springs": [{"i": 0, "j": 1, "k": "k"}, {"i": 1, "j": "ground", "k": 98900}],
//    "dampers": [{"i": 0, "j": 1, "c": 0.3}]}
//   A value is a number or the name of a parameter; "of" makes a parameter the Taylor polynomial
//   of thesis A eq. (2-14) in another one. "position" [x, y] is where drawings put a mass (no
//   physics; default: mass i at (i, 0)).
// Beam:
//   {"elements": [{"length": 3, "rhoA": 1.4, "EJ": 27}, …],
//    "supports": [{"node": 3, "kind": "clamped" | "pinned" | "free"}],
//    "masses":   [{"node": 0, "mass": 1, "rotational_inertia": 0}],
//    "springs":  [{"node": 0, "translational": 0, "rotational": 0}]}
// Block with a hole (all optional, defaults of Table 6-1 and §6-2):
//   {"Lx": 0.6, "Ly": 0.3, "depth": 0.6, "rho": 7000, "E": 210e9, "nu": 0.33,
//    "Hx_percent": 50, "Hy_percent": 5, "nx": 201, "ny": 401,
//    "sensor": "top_right" | "right_edge" | "node", "sensor_height": 0.051,
//    "sensor_at": [x, y] (m, with "node"), "actuator_at": [x, y] (m; default: middle of the left
//    edge)}; the force acts in x and the sensor measures u, as in thesis A figures 6-1 and 6-8.
#pragma once

#include "core/json_reader.h"
#include "structure/beam.h"
#include "structure/block_with_hole.h"
#include "structure/lumped.h"

namespace ew::structure {

LumpedNetwork ParseLumped(const io::JsonReader& in);
BeamModel ParseBeam(const io::JsonReader& in);
BlockWithHoleSpec ParseBlockWithHole(const io::JsonReader& in);

}  // namespace ew::structure
