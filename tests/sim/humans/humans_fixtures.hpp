#pragma once
// Shared set-up for the humans tests: people on the shipped clips and rig maps.
#include <string>

#include "mvskel/sim/humans/human.hpp"

namespace mvskel::sim::humans::testing {

inline const std::string kBvhDir = "/usr/share/assimp/models/BVH/";
inline const std::string kModelsDir = "/usr/share/assimp/models/";
inline const std::string kRigsDir = std::string(MVSKEL_FIXTURES_DIR) + "/../../scenes/rigs/";
inline const std::string kFixtureRigs = std::string(MVSKEL_FIXTURES_DIR) + "/rigs/";

inline PersonSpec cmu_person(const std::string& clip = "01_01.bvh") {
  PersonSpec p;
  p.name = "cmu";
  p.id = 3;
  p.motion.clip = kBvhDir + clip;
  p.motion.rig_map = kRigsDir + "cmu_bvh.yaml";
  p.mark = {"scene.yaml", 12, 5};
  return p;
}

inline PersonSpec boxing_person() {
  PersonSpec p = cmu_person();
  p.motion.clip = kBvhDir + "Boxing_Toes.bvh";
  p.motion.rig_map = kRigsDir + "boxing_toes.yaml";
  return p;
}

}  // namespace mvskel::sim::humans::testing
