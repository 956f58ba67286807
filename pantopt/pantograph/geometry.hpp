// PantographGeometry: the hinge layout of a planar (x-z) single-arm pantograph frame, as read from
// a geometry file (data/pantographs/*.toml), and the components whose loads go through the statics.
//
// Conventions: z up, x along the track, positive from the lower arm's base hinge towards the
// knuckle; metres. Each body has a local frame (u along its axis, v perpendicular, v = u turned
// +90 deg from x towards z). Points on a body are given in its local frame:
//  - base:        the global frame itself (fixed);
//  - lower_arm:   origin at its base hinge O, u towards the knuckle K (|OK| = length_m);
//  - upper_arm:   origin at the knuckle K, u towards the head hinge P (|KP| = length_m); it carries
//                 the lever pin C of the lower link;
//  - lower_link:  (push rod) origin at its base hinge B, u towards C;
//  - upper_link:  (balance rod) origin at its pin D on the lower arm, u towards its pin E on the
//                 balance arm;
//  - balance_arm: origin at P, u towards E (|PE| = length_m); it carries the head support S;
//  - panhead:     origin at the contact point (top of the strip, centre), held level; the
//                 suspension point S is support_below_contact_m below it.
// A component (panhead, baffles, upper_arm, ...) is a named load carrier on one body with its load
// reference point: the point its forces are given at and its moment My (about +y) is taken about.
// A frame member's component may give tube_diameter_m: the member is then a round tube along its
// body's u axis from the origin to the body's length (its hinge to hinge span), used by the
// built-in model's frame aerodynamics (frame_aero.hpp).
//
// Example:
//   PantographGeometry g = load_geometry(default_geometry_path());
//   const ComponentSpec& c = g.component("baffles");   // c.body == Body::panhead
#pragma once

#include <string>
#include <vector>

namespace pantopt::pantograph {

enum class Body { base, lower_arm, upper_arm, lower_link, upper_link, balance_arm, panhead };

inline constexpr Body kBodies[] = {Body::base,       Body::lower_arm,  Body::upper_arm,
                                   Body::lower_link, Body::upper_link, Body::balance_arm,
                                   Body::panhead};

std::string to_string(Body body);
// Throws pantopt::Error naming the text and the known bodies.
Body parse_body(const std::string& text);

struct Point2 {
  double x_m = 0.0;
  double z_m = 0.0;
};

// Which of the two circle-circle intersections closes a link: the one to the left or right of the
// directed line from the link's own hinge (B for the lower link, D for the upper link) to the
// centre of the other circle (the knuckle K, the head hinge P), seen with x to the right and z up.
enum class Branch { left, right };

struct ComponentSpec {
  std::string name;
  Body body = Body::base;
  Point2 load_point;             // in the body's local frame
  double tube_diameter_m = 0.0;  // > 0: the member is a round tube of this diameter; 0: not a tube
};

struct PantographGeometry {
  std::string name;
  std::string source;  // file it was read from

  Point2 lower_arm_hinge;   // O, global
  Point2 lower_link_hinge;  // B, global

  double lower_arm_length_m = 0.0;   // |OK|
  Point2 upper_link_pin;             // D, lower-arm frame
  double upper_arm_length_m = 0.0;   // |KP|
  Point2 lever_pin;                  // C, upper-arm frame
  double lower_link_length_m = 0.0;  // |BC|
  Branch lower_link_branch = Branch::right;
  double upper_link_length_m = 0.0;  // |DE|
  Branch upper_link_branch = Branch::right;
  double balance_arm_length_m = 0.0;  // |PE|
  Point2 head_support;                // S, balance-arm frame
  double support_below_contact_m = 0.0;

  double raising_angle_min_rad = 0.0;  // the mechanism's stated range
  double raising_angle_max_rad = 0.0;
  double working_height_m = 0.0;  // contact height above the base (z = 0) for the statics
  double working_range_min_m = 0.0;
  double working_range_max_m = 0.0;
  double head_x_drift_bound_m = 0.0;  // stated bound on the contact's x travel over that range

  std::vector<ComponentSpec> components;

  // Throws pantopt::Error listing the known component names.
  const ComponentSpec& component(const std::string& name) const;
  std::vector<std::string> component_names() const;
  // The member's hinge-to-hinge length (lower_arm |OK|, upper_arm |KP|, lower_link |BC|,
  // upper_link |DE|, balance_arm |PE|); throws pantopt::Error for base and panhead.
  double body_length_m(Body body) const;
};

// Reads and validates a geometry file. Errors name the file, the line and the key at fault.
PantographGeometry load_geometry(const std::string& path);

// data/pantographs/generic-1600.toml under the data folder (PANTOPT_DATA_DIR).
std::string default_geometry_path();

}  // namespace pantopt::pantograph
