// Edits of a structural model's JSON ("model" object of a project, docs/schema.md) that keep the
// rest of it consistent: removing a mass renumbers the springs, dampers, actuators and sensors
// that refer to later masses and drops those that referred to it, with their input/output
// names; removing a beam element does the same for the nodes. The structure editors of the UI
// make their changes through these, then validate the whole project (ew::ParseProject), so an
// edit never leaves the document in a state the editor cannot show. None of these validates
// values: that is the parser's job, whose message names the field.
#pragma once

#include <string>

#include "core/json_reader.h"

namespace ew::io {

// ---- lumped networks ("type": "lumped", model.network) ----

/// Appends a mass; `position` [x, y] only if finite.
void AddLumpedMass(Json& model, const std::string& name, double mass, double x, double y);
/// Removes mass i: links touching it go, later indices shift down; actuators and sensors on it go
/// (with their names), later ones shift down.
void RemoveLumpedMass(Json& model, int i);
/// `kind` is "springs" (value key "k") or "dampers" ("c"); j = -1 links to the ground.
void AddLumpedLink(Json& model, const std::string& kind, int i, int j, double value);
void RemoveLumpedLink(Json& model, const std::string& kind, int index);
/// A unit force on mass i (model.modal.actuators) on or off; input_names, if present, follow.
void SetLumpedActuator(Json& model, int i, bool on);
/// A displacement sensor on mass i (model.modal.sensors) on or off; output_names follow.
void SetLumpedSensor(Json& model, int i, bool on);

// ---- beams ("type": "beam", model.beam) ----

/// Appends a copy of the last element (or a 1 m element of ρA = EJ = 1 if there is none).
void AddBeamElement(Json& model);
/// Removes element e and its far node e+1: later elements join up, supports, masses and springs
/// on node e+1 go, later nodes shift down, and so do the dofs of actuators and sensors.
void RemoveBeamElement(Json& model, int e);
/// kind "free" removes the node's support entry.
void SetBeamSupport(Json& model, int node, const std::string& kind);
/// Lumped mass and rotational inertia at a node; both 0 removes the entry.
void SetBeamNodeMass(Json& model, int node, double mass, double rotational_inertia);
/// Springs to ground at a node; both 0 removes the entry.
void SetBeamNodeSpring(Json& model, int node, double translational, double rotational);
/// A force on / a sensor of the deflection w of a node (dof 2·node) on or off.
void SetBeamActuator(Json& model, int node, bool on);
void SetBeamSensor(Json& model, int node, bool on);

// ---- block with a hole ("type": "block_with_hole", model.block) ----

/// The force (in x) at the node at (x, y) m.
void SetBlockActuatorAt(Json& model, double x, double y);
/// The displacement sensor (u) at the node at (x, y) m ("sensor": "node").
void SetBlockSensorAt(Json& model, double x, double y);

}  // namespace ew::io
