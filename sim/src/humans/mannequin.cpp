// The default body: a procedural mannequin of closed, smooth tubes and ellipsoids built around the
// rest skeleton (torso, pelvis, neck, head, arms with hands, legs, feet), skinned to the clip's
// bones with ring weights that blend across every joint. Sizes are adult proportions for a 1.75 m
// person scaled by height (and `girth` for thickness); colours from the person's Appearance.
#include <algorithm>
#include <map>

#include "humans/tube_mesh.hpp"

namespace mvskel::sim::humans {
namespace {

struct Builder {
  const HumanModel& m;
  SkinnedBody body;
  std::map<int, int> skin_of_bone;

  int skin(int bone) {
    auto it = skin_of_bone.find(bone);
    if (it != skin_of_bone.end()) return it->second;
    const int id = static_cast<int>(body.skin_bones.size());
    body.skin_bones.push_back(bone);
    body.inverse_bind.push_back(m.rest_global_body[bone].inverse());
    skin_of_bone[bone] = id;
    return id;
  }
  Eigen::Vector3d origin(int bone) const { return m.rest_global_body[bone].translation(); }
};

int common_ancestor(const Skeleton& s, int a, int b) {
  std::vector<bool> up(s.size(), false);
  for (int x = a; x >= 0; x = s.parent[x]) up[x] = true;
  for (int x = b; x >= 0; x = s.parent[x])
    if (up[x]) return x;
  return 0;
}

}  // namespace

SkinnedBody build_mannequin(const HumanModel& m) {
  Builder B{m, {}, {}};
  const RestLandmarks L = rest_landmarks(m);
  const auto J = [&](core::Joint j) { return L.joint[core::index(j)]; };
  const auto bone = [&](core::Joint j) { return m.joint_bone[core::index(j)]; };
  const double s = L.size, g = m.spec.body.girth;
  const Appearance& look = m.spec.appearance;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), fwd = Eigen::Vector3d::UnitX();
  const double spacing = 0.035 * s;
  const Skeleton& sk = m.clip.skeleton;

  // --- Torso and pelvis: one tube up the spine chain, elliptical, widest at hips and chest.
  {
    const int pelvis = common_ancestor(sk, bone(core::Joint::RHip), bone(core::Joint::LHip));
    std::vector<int> chain;
    for (int x = bone(core::Joint::Neck); x >= 0; x = sk.parent[x]) {
      chain.push_back(x);
      if (x == pelvis) break;
    }
    std::reverse(chain.begin(), chain.end());
    const Eigen::Vector3d hip_c = 0.5 * (J(core::Joint::RHip) + J(core::Joint::LHip));
    const Eigen::Vector3d neck = J(core::Joint::Neck);
    const Eigen::Vector3d bottom = hip_c - up * 0.08 * s, top = neck + up * 0.04 * s;
    // The chain as a polyline in height, for the spine's curve.
    std::vector<Eigen::Vector3d> line = {bottom, hip_c};
    for (int b : chain)
      if (B.origin(b).z() > line.back().z() + 0.01 * s && B.origin(b).z() < neck.z() - 0.01 * s) line.push_back(B.origin(b));
    line.push_back(neck);
    line.push_back(top);
    const auto along = [&](double z) {
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
        if (z <= line[i + 1].z() || i + 2 == line.size()) {
          const double u = std::clamp((z - line[i].z()) / std::max(1e-9, line[i + 1].z() - line[i].z()), 0.0, 1.0);
          return Eigen::Vector3d(line[i] + u * (line[i + 1] - line[i]));
        }
      return line.back();
    };
    const double z0 = bottom.z(), z1 = top.z();
    const double f_hip = (hip_c.z() - z0) / (z1 - z0), f_sh = (neck.z() - z0) / (z1 - z0);
    const double w_hip = 0.5 * (J(core::Joint::LHip) - J(core::Joint::RHip)).norm() + 0.07 * s * g;
    const double w_sh = 0.5 * (J(core::Joint::LShoulder) - J(core::Joint::RShoulder)).norm();
    // Profile (fraction of height, half-width, half-depth): hips, waist, chest, shoulders.
    const double f_belt = f_hip + 0.22 * (f_sh - f_hip);
    const std::vector<std::array<double, 3>> profile = {
        {0.0, 0.8 * w_hip, 0.08 * s * g},
        {f_hip, w_hip, 0.10 * s * g},
        {f_belt, 0.92 * w_hip, 0.095 * s * g},
        {f_hip + 0.45 * (f_sh - f_hip), 0.85 * w_hip, 0.09 * s * g},
        {f_hip + 0.8 * (f_sh - f_hip), 0.85 * w_sh + 0.02 * s * g, 0.11 * s * g},
        {f_sh, 0.8 * w_sh + 0.02 * s * g, 0.085 * s * g},
        {1.0, 0.35 * w_sh, 0.05 * s * g}};
    std::vector<double> zs;
    for (const auto& p : profile) zs.push_back(z0 + p[0] * (z1 - z0));
    for (int b : chain)
      if (B.origin(b).z() > z0 && B.origin(b).z() < z1) zs.push_back(B.origin(b).z());
    std::sort(zs.begin(), zs.end());
    zs.erase(std::unique(zs.begin(), zs.end(), [&](double a, double b) { return b - a < 0.01 * s; }), zs.end());
    // Each height is driven by the highest chain bone that starts at or below it.
    const auto driver = [&](double z) {
      int d = chain.front();
      for (int b : chain)
        if (B.origin(b).z() <= z + 1e-6) d = b;
      return d;
    };
    Tube t;
    t.ref = fwd;
    t.around = 24;
    t.ring_spacing_m = spacing;
    for (double z : zs) {
      const double f = (z - z0) / (z1 - z0);
      std::size_t i = 1;
      while (i + 1 < profile.size() && profile[i][0] < f) ++i;
      const auto& a = profile[i - 1];
      const auto& b = profile[i];
      const double u = std::clamp((f - a[0]) / std::max(1e-9, b[0] - a[0]), 0.0, 1.0);
      TubeKey k;
      k.p = along(z);
      k.ry = (1 - u) * a[1] + u * b[1];
      k.rx = (1 - u) * a[2] + u * b[2];
      t.keys.push_back(k);
    }
    for (std::size_t i = 0; i + 1 < t.keys.size(); ++i) {
      const double zmid = 0.5 * (t.keys[i].p.z() + t.keys[i + 1].p.z());
      const bool lower = (zmid - z0) / (z1 - z0) < f_belt;
      t.segments.push_back({B.skin(driver(t.keys[i].p.z() + 1e-4)),
                            lower ? core::BodyPart::Pelvis : core::BodyPart::Torso,
                            lower ? look.trousers : look.shirt});
      if (i > 0 && t.segments[i].skin_bone != t.segments[i - 1].skin_bone) t.keys[i].blend_m = 0.05 * s;
    }
    append_tube(t, B.body);
  }

  // --- Neck: from the shoulders' level to the skull base, blending neck bone -> head bone.
  {
    Tube t;
    t.ref = fwd;
    t.around = 12;
    t.ring_spacing_m = spacing;
    const double r = 0.05 * s * g;
    t.keys = {{J(core::Joint::Neck) - up * 0.03 * s, r, r, 0.0}, {L.head_base, 0.9 * r, 0.9 * r, 0.03 * s},
              {L.head_base + up * 0.04 * s, 0.9 * r, 0.9 * r, 0.0}};
    t.segments = {{B.skin(bone(core::Joint::Neck)), core::BodyPart::Neck, look.skin},
                  {B.skin(m.face_bone), core::BodyPart::Neck, look.skin}};
    append_tube(t, B.body);
  }

  // --- Head: an ellipsoid behind and above the nose (HEAD), rigid to the face bone; hair on the
  // crown and back of the head.
  {
    // The crown at the rig's head top (so the body is height_m tall), kept 8-14.5 cm above the
    // nose so that a rig with an odd head end still gets a head-sized head.
    const double top_z =
        std::clamp(L.head_top.z(), J(core::Joint::Head).z() + 0.08 * s, J(core::Joint::Head).z() + 0.145 * s);
    Eigen::Vector3d centre = J(core::Joint::Head) - fwd * 0.085 * s;
    centre.z() = top_z - 0.115 * s;
    const std::size_t first = B.body.rest.positions_m.size();
    append_ellipsoid(centre, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.10, 0.08, 0.115) * s, 16, 24,
                     B.skin(m.face_bone), core::BodyPart::Head, look.skin, B.body);
    for (std::size_t v = first; v < B.body.rest.positions_m.size(); ++v) {
      const Eigen::Vector3d d = B.body.rest.positions_m[v].cast<double>() - centre;
      if (d.z() > 0.045 * s || (d.x() < -0.03 * s && d.z() > -0.05 * s)) B.body.rest.colours[v] = look.hair;
    }
  }

  // --- Arms: shoulder -> elbow -> wrist -> hand tip; short sleeves; flat hands.
  for (const bool right : {true, false}) {
    const core::Joint sh = right ? core::Joint::RShoulder : core::Joint::LShoulder,
                      el = right ? core::Joint::RElbow : core::Joint::LElbow,
                      wr = right ? core::Joint::RWrist : core::Joint::LWrist;
    const Eigen::Vector3d dir = (J(wr) - J(el)).normalized();
    Tube t;
    t.ref = fwd;
    t.around = 16;
    t.ring_spacing_m = spacing;
    const double gs = s * g;
    t.keys = {{J(sh), 0.052 * gs, 0.052 * gs, 0.0},
              {0.5 * (J(sh) + J(el)), 0.046 * gs, 0.046 * gs, 0.0},
              {J(el), 0.038 * gs, 0.038 * gs, 0.05 * s},
              {J(wr), 0.028 * gs, 0.025 * gs, 0.02 * s},
              {J(wr) + dir * 0.08 * s, 0.045 * gs, 0.018 * gs, 0.0},
              {J(wr) + dir * 0.17 * s, 0.03 * gs, 0.012 * gs, 0.0}};
    const int b_sh = B.skin(bone(sh)), b_el = B.skin(bone(el)), b_wr = B.skin(bone(wr));
    const core::BodyPart upper = right ? core::BodyPart::RUpperArm : core::BodyPart::LUpperArm;
    const core::BodyPart fore = right ? core::BodyPart::RForearm : core::BodyPart::LForearm;
    const core::BodyPart hand = right ? core::BodyPart::RHand : core::BodyPart::LHand;
    t.segments = {{b_sh, upper, look.shirt}, {b_sh, upper, look.skin}, {b_el, fore, look.skin},
                  {b_wr, hand, look.skin}, {b_wr, hand, look.skin}};
    append_tube(t, B.body);
  }

  // --- Legs: hip -> knee -> ankle in trousers.
  for (const bool right : {true, false}) {
    const core::Joint hp = right ? core::Joint::RHip : core::Joint::LHip,
                      kn = right ? core::Joint::RKnee : core::Joint::LKnee,
                      an = right ? core::Joint::RAnkle : core::Joint::LAnkle;
    Tube t;
    t.ref = fwd;
    t.around = 16;
    t.ring_spacing_m = spacing;
    const double gs = s * g;
    t.keys = {{J(hp), 0.085 * gs, 0.085 * gs, 0.0},
              {0.5 * (J(hp) + J(kn)), 0.068 * gs, 0.068 * gs, 0.0},
              {J(kn), 0.05 * gs, 0.05 * gs, 0.06 * s},
              {J(kn) + 0.3 * (J(an) - J(kn)), 0.052 * gs, 0.052 * gs, 0.0},
              {J(an), 0.036 * gs, 0.036 * gs, 0.0}};
    const int b_hp = B.skin(bone(hp)), b_kn = B.skin(bone(kn));
    const core::BodyPart thigh = right ? core::BodyPart::RThigh : core::BodyPart::LThigh;
    const core::BodyPart shin = right ? core::BodyPart::RShin : core::BodyPart::LShin;
    t.segments = {{b_hp, thigh, look.trousers}, {b_hp, thigh, look.trousers}, {b_kn, shin, look.trousers},
                  {b_kn, shin, look.trousers}};
    append_tube(t, B.body);
  }

  // --- Feet: heel -> ball -> toe tip on the sole, rigid to the ankle bone.
  for (const bool right : {true, false}) {
    const Eigen::Vector3d heel = right ? L.r_heel : L.l_heel, toe = right ? L.r_toe : L.l_toe;
    const Eigen::Vector3d dir = (toe - heel).normalized();
    const double h = 0.035 * s;  // half-height of the shoe: its axis is this far above the sole
    Tube t;
    t.ref = up;
    t.around = 12;
    t.ring_spacing_m = spacing;
    t.cap_rings = 3;
    const double w = 0.045 * s * g;
    const Eigen::Vector3d lift = up * h;
    t.keys = {{heel + dir * h + lift, h, 0.8 * w, 0.0},
              {toe - dir * 0.06 * s + lift, 0.9 * h, w, 0.0},
              {toe - dir * 0.6 * h + up * 0.7 * h, 0.6 * h, 0.8 * w, 0.0}};
    const int b = B.skin(bone(right ? core::Joint::RAnkle : core::Joint::LAnkle));
    const core::BodyPart foot = right ? core::BodyPart::RFoot : core::BodyPart::LFoot;
    t.segments = {{b, foot, look.shoes}, {b, foot, look.shoes}};
    append_tube(t, B.body);
  }

  finish_normals(B.body.rest);
  return std::move(B.body);
}

}  // namespace mvskel::sim::humans
