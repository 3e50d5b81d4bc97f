// Rigid analytic walls: infinite planes (platens) and the inner face of a vertical cylinder
// (the lateral membrane), each with its contact law, prescribed motion or servo control.
#pragma once

#include <limits>
#include <optional>

#include "demcal/dem/contact_law.hpp"
#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

// Servo law of DESIGN.md §4: v = G (sigma_measured - sigma_target), G = a A / (k_wall dt),
// velocity capped at max_speed; positive v moves the wall into the specimen.
struct Servo {
  bool enabled = false;
  double target_stress = 0.0;  // Pa, compression positive
  double gain_factor = 0.5;    // a
  double max_speed = 0.1;      // m/s
  // Guard: the run stops when the wall's stress stays further than `tolerance` (relative)
  // from the target for more than `max_steps_off` consecutive steps; 0 turns it off.
  double tolerance = 0.05;
  long max_steps_off = 0;
  // The stress the guard holds the wall to; NaN: target_stress. A caller whose own integral
  // action shifts target_stress (the triaxial test's lateral servo while shearing) puts its
  // real goal here, so that the setpoint's standing shift is not taken for a wall off its
  // stress (until session 27 a full-scale test at 0.2 MPa stopped so, with sigma_3 held
  // within 0.2 %).
  double guard_stress = std::numeric_limits<double>::quiet_NaN();
};

struct PlaneWall {
  Vec3 point;            // a point on the plane
  Vec3 normal{0, 0, 1};  // unit, pointing into the specimen
  double speed = 0.0;    // prescribed velocity along the normal (m/s), positive inward
  // A change of prescribed speed spread over time: with accel > 0 (m/s^2) and the servo off,
  // each step moves speed toward target_speed by at most accel dt. 0: speed is used as set.
  double target_speed = 0.0;
  double accel = 0.0;
  LinearLaw law;
  Servo servo;
  double area = 0.0;  // m^2 for the stress; 0 means "pi R^2 of the cylinder" when one exists

  // Outputs of the last step.
  Vec3 force;               // total force the balls exert on the wall
  double normal_force = 0;  // compression positive (balls pushing the wall outward)
  double stiffness = 0;     // sum of kn of its active contacts
  double stress = 0;        // normal_force / area
};

// Inner face of a cylinder with vertical axis through (cx, cy); balls live inside.
struct CylinderWall {
  double cx = 0.0, cy = 0.0;
  double radius = 0.0;
  double speed = 0.0;   // prescribed inward radial speed (m/s), positive shrinks the radius
  double height = 0.0;  // m, for the stress; overridden by the distance of two planes if set
  int height_plane_a = -1, height_plane_b = -1;
  LinearLaw law;
  Servo servo;

  double normal_force = 0;  // sum of radial contact forces, compression positive
  double stiffness = 0;
  double stress = 0;  // normal_force / (2 pi R h)
};

}  // namespace demcal::dem
