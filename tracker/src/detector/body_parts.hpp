#pragma once
// Which body parts (core::BodyPart, the labels of FrameTruth::part_colour) a CNN may take for a
// joint, for the simulated detector's snapping of occluded joints onto another person's limb.
#include <cstdint>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector::detail {

// Bit mask over core::BodyPart of the body parts a CNN may confuse with joint j when another
// person's limb covers it: the segments that meet at that joint, of either side (a CNN does not
// know whose or which side's forearm it sees).
inline std::uint32_t similar_parts_mask(core::Joint j) {
  using core::BodyPart;
  const auto bit = [](BodyPart p) { return std::uint32_t{1} << static_cast<int>(p); };
  switch (j) {
    case core::Joint::Head: return bit(BodyPart::Head);
    case core::Joint::Neck: return bit(BodyPart::Neck) | bit(BodyPart::Head) | bit(BodyPart::Torso);
    case core::Joint::RShoulder: case core::Joint::LShoulder:
      return bit(BodyPart::Torso) | bit(BodyPart::RUpperArm) | bit(BodyPart::LUpperArm);
    case core::Joint::RElbow: case core::Joint::LElbow:
      return bit(BodyPart::RUpperArm) | bit(BodyPart::LUpperArm) | bit(BodyPart::RForearm) | bit(BodyPart::LForearm);
    case core::Joint::RWrist: case core::Joint::LWrist:
      return bit(BodyPart::RForearm) | bit(BodyPart::LForearm) | bit(BodyPart::RHand) | bit(BodyPart::LHand);
    case core::Joint::RHip: case core::Joint::LHip:
      return bit(BodyPart::Pelvis) | bit(BodyPart::RThigh) | bit(BodyPart::LThigh);
    case core::Joint::RKnee: case core::Joint::LKnee:
      return bit(BodyPart::RThigh) | bit(BodyPart::LThigh) | bit(BodyPart::RShin) | bit(BodyPart::LShin);
    case core::Joint::RAnkle: case core::Joint::LAnkle:
      return bit(BodyPart::RShin) | bit(BodyPart::LShin) | bit(BodyPart::RFoot) | bit(BodyPart::LFoot);
    case core::Joint::Chest: return bit(BodyPart::Torso);
  }
  return 0;
}

}  // namespace mvskel::tracker::detector::detail
