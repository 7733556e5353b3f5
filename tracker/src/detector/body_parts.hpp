#pragma once
// Body-part labels of FrameTruth::part_colour, as numbers. They are sim::BodyPart's values
// (sim/include/mvskel/sim/mesh.hpp); the tracker does not link the simulator, so they are mirrored
// here and a test (tests/detector/simulated_backend_test.cpp) pins them to sim::BodyPart.
#include <cstdint>

#include "mvskel/core/joints.hpp"

namespace mvskel::detail {

enum PartLabel : std::uint8_t {
  kPartNone = 0, kPartHead, kPartNeck, kPartTorso, kPartPelvis,
  kPartRUpperArm, kPartRForearm, kPartRHand, kPartLUpperArm, kPartLForearm, kPartLHand,
  kPartRThigh, kPartRShin, kPartRFoot, kPartLThigh, kPartLShin, kPartLFoot,
  kPartCount
};

// Bit mask over PartLabel of the body parts a CNN may confuse with joint j when another person's
// limb covers it: the segments that meet at that joint, of either side (a CNN does not know whose
// or which side's forearm it sees).
inline std::uint32_t similar_parts_mask(Joint j) {
  const auto bit = [](PartLabel p) { return std::uint32_t{1} << p; };
  switch (j) {
    case Joint::Head: return bit(kPartHead);
    case Joint::Neck: return bit(kPartNeck) | bit(kPartHead) | bit(kPartTorso);
    case Joint::RShoulder: case Joint::LShoulder:
      return bit(kPartTorso) | bit(kPartRUpperArm) | bit(kPartLUpperArm);
    case Joint::RElbow: case Joint::LElbow:
      return bit(kPartRUpperArm) | bit(kPartLUpperArm) | bit(kPartRForearm) | bit(kPartLForearm);
    case Joint::RWrist: case Joint::LWrist:
      return bit(kPartRForearm) | bit(kPartLForearm) | bit(kPartRHand) | bit(kPartLHand);
    case Joint::RHip: case Joint::LHip:
      return bit(kPartPelvis) | bit(kPartRThigh) | bit(kPartLThigh);
    case Joint::RKnee: case Joint::LKnee:
      return bit(kPartRThigh) | bit(kPartLThigh) | bit(kPartRShin) | bit(kPartLShin);
    case Joint::RAnkle: case Joint::LAnkle:
      return bit(kPartRShin) | bit(kPartLShin) | bit(kPartRFoot) | bit(kPartLFoot);
    case Joint::Chest: return bit(kPartTorso);
  }
  return 0;
}

}  // namespace mvskel::detail
