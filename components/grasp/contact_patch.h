// The contact patch of a soft fingertip on a box's edge or corner (grasp.classifier's
// `patch_radius_m`; docs/grasp.md, the classifier's options).
//
// The contact solver reports one point and one normal per touching pair: a fingertip capsule on
// a box's edge gets the capsule's normal there, half way between the two faces. A fingertip of
// skin is soft: pressed onto an edge it flattens into a patch of radius a (about 5 mm, the
// radius behind the soft fingers' torsion, docs/grasp.md "Conventions") and touches every face
// within a of the point, pushing on each along that face's normal. patch_contacts turns a contact
// on a box whose point lies within a of two or three faces (an edge or a corner, each face's
// rectangle grown by a) into the contact itself plus one contact per such face, at the point
// projected onto the face, with the face's inward normal and the contact's friction and torsion;
// every other contact (one face within a, or a shape other than a box) comes back unchanged. a = 0
// turns the patch off.
#pragma once

#include <vector>

#include "components/grasp/analysis.h"
#include "components/physics/scene.h"
#include "components/physics/types.h"

namespace tactus::grasp {

// Appends to `out` the contacts of `contact` on `body` (its shape about its centre of mass, as
// physics.ode builds it) in `state`, with a patch of radius patch_radius_m (≥ 0): the contact
// itself, then its faces, if any.
void patch_contacts(const GraspContact& contact, const physics::Body& body,
                    const physics::BodyState& state, double patch_radius_m,
                    std::vector<GraspContact>& out);

}  // namespace tactus::grasp
