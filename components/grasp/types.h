// Port value types of the grasp components. Ports of ObjectGrasp have unit "": its fields are
// flags and counts (none), and epsilon is dimensionless (1: a unit total normal force, torques
// over the object's radius r, grasp/analysis.h).
#pragma once

#include <cstdint>
#include <string_view>

namespace tactus::grasp {

// One object's grasp, as grasp.classifier sees it at an instant.
struct ObjectGrasp {
  static constexpr std::string_view type_name = "grasp.ObjectGrasp";
  int32_t held = 0;           // 1 while the grasp state machine holds the object, else 0
  int32_t force_closure = 0;  // 1 if the hand's contacts are force closed this instant
  double epsilon = 0;         // Ferrari-Canny epsilon of those contacts (0 if not closed)
  int32_t regions = 0;        // bit r set if hand region r touches (1 thumb .. 32 palm)
  int32_t contacts = 0;       // contacts after merging, the grasp's point contacts
  template <class V>
  void visit(V& v) {
    v("held", held);
    v("force_closure", force_closure);
    v("epsilon", epsilon);
    v("regions", regions);
    v("contacts", contacts);
  }
};

}  // namespace tactus::grasp
