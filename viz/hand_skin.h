// The skinned hand: the generic hand mesh of models/assets/hand/ (MIT licence, Amazon; see its
// ATTRIBUTION.md) fitted once to the 22-DOF hand model and posed by its link frames, for the
// renderer to draw instead of the collision proxies.
//
// ASSET (left.glb, right.glb: glTF 2 read with assimp's importer)
//  One mesh of 1,360 vertices and 2,314 triangles with normals, 25 bones named as OpenXR's
//  XR_EXT_hand_tracking joints (hyphens, "pinky" for little, no palm), each with its inverse bind
//  matrix; up to four weights a vertex. Metres. Every bone frame follows OpenXR, as our links do:
//  origin at the joint at the base of its bone, -Z toward the fingertip, +Y out of the back of
//  the hand. The asset's bind pose is relaxed (fingers a little curled and spread, thumb turned
//  toward the palm); ours at rest is flat.
//
// BONE MAP (every weighted asset bone goes to exactly one link; weights are summed per link and
//  scaled to sum to 1 at each vertex)
//   asset bone                                       LinkId                        fit
//   wrist, {index,middle,ring}-finger-metacarpal     kPalm                         palm
//   pinky-finger-metacarpal                          kLittleMetacarpal             palm
//   thumb-metacarpal, thumb-phalanx-{proximal,       kThumb{Metacarpal,Proximal,   bone
//     distal}                                          Distal}
//   {index,middle,ring,pinky}-finger-phalanx-        k{Index,Middle,Ring,Little}   bone
//     {proximal,intermediate,distal}                   {Proximal,Intermediate,Distal}
//   thumb-tip, {index,middle,ring,pinky}-finger-tip  none: they carry no weight and the fit
//                                                    does not use them (they sit halfway along
//                                                    the distal phalanx, 12-15 mm from its
//                                                    joint, where the skin reaches 22-25 mm)
//  The asset has no forearm: its mesh ends 2 cm proximal of the wrist joint in a flat cap, and
//  that stub is part of the palm (wrist flexion turns it with the hand). The ring metacarpal is
//  rigid in our palm, so its skin is too; the pinky metacarpal's turns with the palm arch.
//
// FIT (the asset to the model at rest, every joint angle 0; computed once, in H)
//  The asset's wrist joint frame is taken as H (both are OpenXR wrist frames, so the side's
//  mirroring comes with it). Then each vertex gets, for each of its links, fixed coordinates
//  u_l in that link's frame and its normal m_l there:
//  - palm fit (palm, little metacarpal): in H, x' = a x + b, y' = a y, z' = c z, where a and b
//    put the asset's index and pinky MCP joints (the bases of their proximal phalanges) on ours
//    across the hand and c their mean depth on ours; u_l is that point in link l's rest frame.
//  - bone fit (thumb and finger bones): u_l is the vertex in the asset bone's bind frame scaled
//    by a across the bone and by k_l along it, where k_l = our bone's length / the asset's
//    (joint to the next joint; for a distal bone, to the farthest skin along the bone, the
//    fingertip, as ours ends at the fingertip). So every skin segment lies on its bone, straight
//    at rest like ours, and neighbouring segments meet at our joints; where the asset's rest
//    angles differ from ours (the relaxed curl and spread, the thumb's turn) the blend in
//    between bends the skin as posing does.
//  - normals through each fit's inverse transpose, unit length.
//
// POSING (linear blend skinning, per pose() call; X_W_l is link l's frame in W)
//    v_W = sum_l w_l X_W_l u_l,    n_W = (sum_l w_l R_W_l m_l) / |...|
//  With the model's rest link frames the skin sits on the proxies (the proxies' sizes follow the
//  same length and breadth): a phalanx's skin within 5 mm of its capsule's surface, a finger's
//  distal pad within 2.5 mm, the thenar up to 13 mm outside the thumb metacarpal's. Everything is
//  computed at construction in flat arrays; pose() allocates nothing.
//
// LIMITS (of linear blend skinning from the asset's rest to ours)
//  Skin bent far from the asset's rest folds a little: the palmar creases of a fist (about 2 %
//  of the triangles turn inside out) and the web between thumb and index while the thumb is
//  adducted (17 triangles at rest, none from 20-40 deg of abduction on). The palm is meatier
//  than the palm box (thenar up to 2 cm outside it).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/devices/types.h"
#include "components/hand/hand_model.h"
#include "viz/draw.h"

namespace tactus::viz {

class HandSkin {
 public:
  // Loads the asset (the file for dims.side: right.glb or left.glb) and fits it to a HandModel
  // of these dimensions. Throws SpecError if the file cannot be read, has no skinned mesh with
  // normals, lacks a bone of the map, weights a bone outside it, or is the other side's hand.
  HandSkin(const std::string& glb_path, const hand::HandDimensions& dims);

  int vertices() const { return static_cast<int>(first_.size()) - 1; }
  int triangles() const { return static_cast<int>(corners_.size() / 3); }
  // The weight of `link` (hand::LinkId) at vertex v, 0..1; the weights of a vertex sum to 1.
  double weight(int v, int link) const;

  // Poses the skin: X_W_links holds every link frame in W in LinkId order (hand.kinematics'
  // `links`, or HandModel::link_pose for H). Returns the triangles in W (metres) with unit
  // normals, three vertices each, counter-clockwise around the outward normal; the reference
  // stays valid and is overwritten by the next call. Throws std::invalid_argument unless
  // there are hand::kLinkCount frames.
  const DrawMesh& pose(const std::vector<devices::Pose>& X_W_links);
  // Vertex v as the last pose() placed it, in double precision: position in W (m), unit normal.
  std::array<double, 3> vertex_W_m(int v) const;
  std::array<double, 3> normal_W(int v) const;

 private:
  // One link's share of a vertex: u and m are its rest coordinates in the link's frame.
  struct Influence {
    int link;
    double weight;
    std::array<double, 3> u_m, m;
  };
  std::vector<int> first_;  // vertex v's influences: [first_[v], first_[v + 1]), heaviest first
  std::vector<Influence> influences_;
  std::vector<int> corners_;  // three vertex indices per triangle
  // pose()'s results and scratch, sized at construction.
  std::array<std::array<double, 12>, hand::kLinkCount> X_W_;  // rotation (row-major), origin
  std::vector<double> xyz_W_m_, n_W_;
  DrawMesh mesh_;
};

}  // namespace tactus::viz
