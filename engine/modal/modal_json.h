// JSON reader for modal-analysis options:
//   {"num_modes": 8, "method": "auto" | "dense" | "shift_invert", "shift": -1e6,
//    "dense_limit": 600, "ncv": 0, "max_iterations": 1000, "tolerance": 1e-10,
//    "rigid_body_tolerance": 1e-12,
//    "linear_solver": "auto" | "supernodal_llt" | "simplicial_ldlt" | "cholmod_supernodal"}
#pragma once

#include "core/json_reader.h"
#include "modal/modal_analysis.h"

namespace ew::modal {

/// Throws ew::InputError naming the path of the offending field.
ModalOptions ParseModalOptions(const io::JsonReader& in);

}  // namespace ew::modal
