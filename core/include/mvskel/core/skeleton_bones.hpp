#pragma once
// The bones of the paper's 15-joint model (joints.hpp) as pairs of joints, parent first: what the
// skeleton markers and every drawing of a skeleton connect.
#include <utility>

#include "mvskel/core/joints.hpp"

namespace mvskel::core {

inline constexpr std::pair<Joint, Joint> kSkeletonBones[] = {
    {Joint::Head, Joint::Neck},        {Joint::Neck, Joint::Chest},       {Joint::Neck, Joint::RShoulder},
    {Joint::RShoulder, Joint::RElbow}, {Joint::RElbow, Joint::RWrist},    {Joint::Neck, Joint::LShoulder},
    {Joint::LShoulder, Joint::LElbow}, {Joint::LElbow, Joint::LWrist},    {Joint::Chest, Joint::RHip},
    {Joint::RHip, Joint::RKnee},       {Joint::RKnee, Joint::RAnkle},     {Joint::Chest, Joint::LHip},
    {Joint::LHip, Joint::LKnee},       {Joint::LKnee, Joint::LAnkle}};

}  // namespace mvskel::core
