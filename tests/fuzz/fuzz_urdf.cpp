// libFuzzer target: URDF text through HandModel::from_urdf_string (scripts/fuzz urdf). A model
// that loads is also driven through forward kinematics and its collision set-up.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "matgrasp/robot/hand.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const matgrasp::HandModel hand = matgrasp::HandModel::from_urdf_string(xml, "fuzz");
    const auto poses = hand.link_poses(hand.open_preshape());
    (void)hand.link_poses(hand.closed_preshape());
    (void)poses;
    (void)hand.collision();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
