// make_human and the ground-truth queries: load clip + rig, set up the clip -> body frame
// (units, axes, height, floor), build the body, and pose bones at scene times.
#include "mvskel/sim/humans/human.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "humans/human_model.hpp"

namespace mvskel::sim::humans {
namespace {

// Anthropometric ratios (Drillis & Contini 1966 via Winter, "Biomechanics and Motor Control of
// Human Movement", fig. 4.1): ankle height 0.039 H; we use the lateral malleolus, 0.045 H, as the
// ankle joint's height above the sole. Heel 5 cm behind the ankle, toes 15 cm ahead when the rig
// map gives no toe bone (foot length 0.152 H).
constexpr double kAnkleHeightPerH = 0.045;
constexpr double kHeelBackPerH = 0.05 / 1.75;
constexpr double kToeAheadPerH = 0.15 / 1.75;
constexpr double kFloorSampleHz = 30.0;  // the clip is scanned at this rate for its lowest instant

std::string bone_list(const Skeleton& s) {
  std::string out;
  for (int i = 0; i < s.size() && i < 60; ++i) out += (i ? ", " : "") + s.names[i];
  return out;
}

int resolve(const Skeleton& s, const BonePoint& p, const std::string& what, const MotionClip& clip) {
  const int b = s.find(p.bone);
  if (b < 0)
    throw core::InputError(p.mark, "bone '" + p.bone + "' (" + what + ") is not in motion clip '" +
                                 clip.file.string() + "' (its bones: " + bone_list(s) + ")");
  return b;
}

bool rig_fits(const RigMap& rig, const Skeleton& s) {
  for (const auto& j : rig.joints)
    if (s.find(j.bone) < 0) return false;
  return s.find(rig.face_bone) >= 0;
}

RigMap choose_rig_map(const PersonSpec& spec, const MotionClip& clip) {
  if (!spec.motion.rig_map.empty()) {
    if (!std::filesystem::is_regular_file(spec.motion.rig_map))
      throw core::InputError(spec.mark, "rig map '" + spec.motion.rig_map.string() + "' does not exist");
    return load_rig_map(spec.motion.rig_map);
  }
  const auto dir = default_rigs_dir();
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      // The folder also holds body landmark files (human_zae_landmarks.yaml), another format.
      if (e.path().extension() == ".yaml" && !e.path().stem().string().ends_with("_landmarks")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    RigMap rig = load_rig_map(f);
    if (rig_fits(rig, clip.skeleton)) return rig;
  }
  throw core::InputError(spec.mark, "no rig map in '" + dir.string() + "' fits the bones of motion clip '" +
                                  clip.file.string() + "': give motion.rig_map");
}

// Clip axes -> body axes (rows: forward, left = up x forward, up).
Eigen::Matrix3d body_axes(const RigMap& rig) {
  Eigen::Matrix3d a;
  a.row(0) = rig.forward_clip.transpose();
  a.row(1) = rig.up_clip.cross(rig.forward_clip).transpose();
  a.row(2) = rig.up_clip.transpose();
  return a;
}

// A point given in body-frame metres (at the clip's own size) relative to a bone's origin, as a
// point in the bone's frame in clip units.
Eigen::Vector3d to_bone_local(const HumanModel& m, const std::vector<Eigen::Affine3d>& rest_global_clip,
                              int bone, const Eigen::Vector3d& offset_m) {
  const Eigen::Vector3d offset_clip = body_axes(m.rig).transpose() * offset_m / m.unit_scale_m;
  return rest_global_clip[bone].linear().inverse() * offset_clip;
}

int find_root_bone(const MotionClip& clip) {
  int best = -1;
  for (const BoneTrack& t : clip.tracks)
    if (t.position.size() > 1 && (best < 0 || t.bone < best)) best = t.bone;
  return best >= 0 ? best : 0;
}

}  // namespace

RestLandmarks rest_landmarks(const HumanModel& m) {
  RestLandmarks r;
  r.size = m.spec.body.height_m / 1.75;
  const auto& g = m.rest_global_body;
  for (int j = 0; j < core::kNumJoints; ++j) r.joint[j] = g[m.joint_bone[j]] * m.joint_local[j];
  r.head_base = g[m.face_bone].translation();
  const double H = m.spec.body.height_m;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), fwd = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Affine3d> rest_clip;
  compose_global(m.clip.skeleton, m.clip.skeleton.rest_local, rest_clip);
  const auto landmark = [&](const std::optional<BonePoint>& p, const Eigen::Vector3d& fallback) {
    if (!p) return fallback;
    const int b = m.clip.skeleton.find(p->bone);
    return Eigen::Vector3d(g[b] * to_bone_local(m, rest_clip, b, p->offset_m));
  };
  r.head_top = landmark(m.rig.head_top, r.joint[core::index(core::Joint::Head)] + up * 0.12 * r.size);
  for (const bool right : {true, false}) {
    const Eigen::Vector3d ankle = r.joint[core::index(right ? core::Joint::RAnkle : core::Joint::LAnkle)];
    const double sole_z = ankle.z() - kAnkleHeightPerH * H;
    Eigen::Vector3d toe = landmark(right ? m.rig.r_toe : m.rig.l_toe, ankle + fwd * kToeAheadPerH * H);
    toe.z() = sole_z;
    Eigen::Vector3d heel = ankle - fwd * kHeelBackPerH * H;
    heel.z() = sole_z;
    (right ? r.r_toe : r.l_toe) = toe;
    (right ? r.r_heel : r.l_heel) = heel;
  }
  return r;
}

void pose_bones(const HumanModel& m, double t_s, BonePose& out) {
  const double tc = clip_time_s(m.spec.motion, m.clip.duration_s, t_s);
  sample_local(m.clip, tc, out.local);
  compose_global(m.clip.skeleton, out.local, out.global);
  const Placement& pl = m.spec.placement;
  const Eigen::Vector3d root_body = m.T_body_clip * out.global[m.root_bone].translation();
  Eigen::Vector2d xy = pl.xy_m;
  double heading = pl.heading_deg * std::numbers::pi / 180.0;
  Eigen::Vector2d remove_xy = pl.keep_root_translation ? m.root_start_xy : root_body.head<2>();
  if (!pl.path.empty()) {
    xy = path_xy(pl.path, t_s);
    heading += path_heading_rad(pl.path, t_s);
    remove_xy = root_body.head<2>();
  }
  Eigen::Affine3d T_world_body = Eigen::Affine3d::Identity();
  T_world_body.translate(Eigen::Vector3d(xy.x(), xy.y(), 0.0))
      .rotate(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()))
      .translate(Eigen::Vector3d(-remove_xy.x(), -remove_xy.y(), 0.0));
  out.T_world_clip = T_world_body * m.T_body_clip;
}

Human make_human(const PersonSpec& spec) {
  if (!(spec.body.height_m > 0.3 && spec.body.height_m < 3.0))
    throw core::InputError(spec.mark, "body height_m must be in (0.3, 3) m");
  if (!(spec.body.girth > 0.2 && spec.body.girth < 5.0))
    throw core::InputError(spec.mark, "body girth must be in (0.2, 5)");
  if (!(spec.motion.speed >= 0.0)) throw core::InputError(spec.mark, "motion speed must be >= 0");
  for (std::size_t i = 1; i < spec.placement.path.size(); ++i)
    if (!(spec.placement.path[i].t_s > spec.placement.path[i - 1].t_s))
      throw core::InputError(spec.mark, "path waypoint times must increase");

  auto m = std::make_shared<HumanModel>();
  m->spec = spec;
  m->clip = load_motion_clip(spec.motion.clip, spec.mark);
  m->rig = choose_rig_map(spec, m->clip);
  drop_leading_frames(m->clip, m->rig.reference_frames, spec.mark);
  const Skeleton& sk = m->clip.skeleton;
  for (int j = 0; j < core::kNumJoints; ++j)
    m->joint_bone[j] =
        resolve(sk, m->rig.joints[j], "joint " + std::string(core::joint_name(static_cast<core::Joint>(j))), m->clip);
  m->face_bone = resolve(sk, {m->rig.face_bone, {}, m->rig.face_mark}, "face", m->clip);
  for (const auto* lm : {&m->rig.head_top, &m->rig.r_toe, &m->rig.l_toe})
    if (*lm) resolve(sk, **lm, "landmark", m->clip);
  m->root_bone = find_root_bone(m->clip);
  m->unit_scale_m = spec.motion.unit_scale > 0.0 ? spec.motion.unit_scale : m->rig.unit_scale_m;

  std::vector<Eigen::Affine3d> rest_clip;
  compose_global(sk, sk.rest_local, rest_clip);
  for (int j = 0; j < core::kNumJoints; ++j)
    m->joint_local[j] = to_bone_local(*m, rest_clip, m->joint_bone[j], m->rig.joints[j].offset_m);
  for (int i = 0; i < kNumFacePoints; ++i) m->face_local[i] = to_bone_local(*m, rest_clip, m->face_bone, m->rig.face_offsets_m[i]);

  // Standing height of the rest skeleton at the clip's own size: head top above the hip centre,
  // plus the legs' lengths (rest poses often splay the legs), plus the ankle's height, which is
  // kAnkleHeightPerH of the whole: H = (upper + legs) / (1 - kAnkleHeightPerH).
  const auto set_frame = [&](double scale, double floor_z) {
    m->T_body_clip = Eigen::Affine3d::Identity();
    m->T_body_clip.translate(Eigen::Vector3d(0, 0, floor_z));
    m->T_body_clip.linear() = scale * body_axes(m->rig);
    m->rest_global_body.resize(rest_clip.size());
    for (std::size_t i = 0; i < rest_clip.size(); ++i) m->rest_global_body[i] = m->T_body_clip * rest_clip[i];
  };
  set_frame(m->unit_scale_m, 0.0);
  {
    const RestLandmarks r = rest_landmarks(*m);
    const auto& p = r.joint;
    const Eigen::Vector3d hip_centre = 0.5 * (p[core::index(core::Joint::RHip)] + p[core::index(core::Joint::LHip)]);
    const double legs = 0.5 * ((p[core::index(core::Joint::RHip)] - p[core::index(core::Joint::RKnee)]).norm() +
                               (p[core::index(core::Joint::RKnee)] - p[core::index(core::Joint::RAnkle)]).norm() +
                               (p[core::index(core::Joint::LHip)] - p[core::index(core::Joint::LKnee)]).norm() +
                               (p[core::index(core::Joint::LKnee)] - p[core::index(core::Joint::LAnkle)]).norm());
    m->clip_standing_height_m = (r.head_top.z() - hip_centre.z() + legs) / (1.0 - kAnkleHeightPerH);
  }
  if (!(m->clip_standing_height_m > 1e-3))
    throw core::InputError(spec.mark, "the rest skeleton of '" + spec.motion.clip.string() +
                                          "' has no height (check the rig map's up axis)");
  m->height_scale = spec.body.height_m / m->clip_standing_height_m;
  set_frame(m->unit_scale_m * m->height_scale, 0.0);

  // Floor: the feet's soles (heel and toe points carried by the ankle bones) touch z = 0 at the
  // clip's lowest instant, so a clip that jumps leaves the floor rather than sinking into it.
  {
    const RestLandmarks r = rest_landmarks(*m);
    const int ra = m->joint_bone[core::index(core::Joint::RAnkle)],
              la = m->joint_bone[core::index(core::Joint::LAnkle)];
    const std::array<std::pair<int, Eigen::Vector3d>, 4> soles = {{
        {ra, m->rest_global_body[ra].inverse() * r.r_heel}, {ra, m->rest_global_body[ra].inverse() * r.r_toe},
        {la, m->rest_global_body[la].inverse() * r.l_heel}, {la, m->rest_global_body[la].inverse() * r.l_toe}}};
    double lowest = 1e300;
    std::vector<Eigen::Affine3d> local, global;
    const int n = std::max(1, static_cast<int>(std::ceil(m->clip.duration_s * kFloorSampleHz)));
    for (int k = 0; k <= n; ++k) {
      sample_local(m->clip, m->clip.duration_s * k / n, local);
      compose_global(sk, local, global);
      for (const auto& [bone, p] : soles) lowest = std::min(lowest, (m->T_body_clip * (global[bone] * p)).z());
    }
    set_frame(m->unit_scale_m * m->height_scale, -lowest);
  }
  {
    std::vector<Eigen::Affine3d> local, global;
    sample_local(m->clip, clip_time_s(spec.motion, m->clip.duration_s, 0.0), local);
    compose_global(sk, local, global);
    m->root_start_xy = (m->T_body_clip * global[m->root_bone].translation()).head<2>();
  }

  switch (spec.body.kind) {
    case BodyKind::Mannequin: m->body = build_mannequin(*m); break;
    case BodyKind::Asset: m->body = build_asset_body(*m); break;
    case BodyKind::Human: m->body = build_human_zae_body(*m); break;
  }
  Human h;
  h.person_id = spec.id;
  h.name = spec.name;
  h.model = std::move(m);
  return h;
}

namespace {
BonePose& scratch_pose() {
  thread_local BonePose pose;
  return pose;
}
}  // namespace

static RetargetPose& scratch_retarget() {
  thread_local RetargetPose pose;
  return pose;
}

core::PersonPose pose_at(const Human& human, double t_s) {
  const HumanModel& m = *human.model;
  BonePose& pose = scratch_pose();
  pose_bones(m, t_s, pose);
  core::PersonPose out;
  out.person_id = human.person_id;
  if (m.retarget) {
    RetargetPose& rp = scratch_retarget();
    retarget_pose(m, pose, rp);
    out.p_world_m = rp.joint_world;
    return out;
  }
  for (int j = 0; j < core::kNumJoints; ++j) out.p_world_m[j] = carried_point(pose, m.joint_bone[j], m.joint_local[j]);
  return out;
}

std::vector<core::PersonPose> poses_at(const std::vector<Human>& humans, double t_s) {
  std::vector<core::PersonPose> poses;
  poses.reserve(humans.size());
  for (const Human& h : humans) poses.push_back(pose_at(h, t_s));
  return poses;
}

std::array<Eigen::Vector3d, 17> coco17_at(const Human& human, double t_s) {
  const HumanModel& m = *human.model;
  const core::PersonPose p = pose_at(human, t_s);
  BonePose& pose = scratch_pose();  // still holds t_s's bones
  std::array<Eigen::Vector3d, 17> out{};
  for (int i = 0; i < kNumFacePoints; ++i)
    out[i] = m.retarget ? scratch_retarget().face_world[i] : carried_point(pose, m.face_bone, m.face_local[i]);
  for (int c = kNumFacePoints; c < 17; ++c) out[c] = p.p_world_m[core::index(*core::coco17_to_paper(c))];
  return out;
}

void pose_mesh(const Human& human, double t_s, TriangleMesh& out) {
  BonePose& pose = scratch_pose();
  pose_bones(*human.model, t_s, pose);
  if (human.model->retarget) {
    RetargetPose& rp = scratch_retarget();
    retarget_pose(*human.model, pose, rp);
    skin_with(human.model->body, rp.skin.data(), out);
    return;
  }
  skin_body(human.model->body, pose, out);
}

std::vector<BoneSegment> bone_segments_at(const Human& human, double t_s) {
  const HumanModel& m = *human.model;
  BonePose& pose = scratch_pose();
  pose_bones(m, t_s, pose);
  if (m.retarget) {
    RetargetPose& rp = scratch_retarget();
    retarget_pose(m, pose, rp);
    return rp.segments;
  }
  std::vector<BoneSegment> out;
  for (int i = 0; i < m.clip.skeleton.size(); ++i) {
    const int p = m.clip.skeleton.parent[i];
    if (p < 0) continue;
    out.push_back({pose.T_world_clip * pose.global[p].translation(), pose.T_world_clip * pose.global[i].translation()});
  }
  return out;
}

HumanInfo describe(const Human& human) {
  const HumanModel& m = *human.model;
  HumanInfo i;
  i.clip_duration_s = m.clip.duration_s;
  i.clip_key_rate_hz = m.clip.key_rate_hz;
  i.unit_scale_m = m.unit_scale_m;
  i.clip_standing_height_m = m.clip_standing_height_m;
  i.height_scale = m.height_scale;
  i.vertex_count = static_cast<int>(m.body.rest.positions_m.size());
  i.triangle_count = static_cast<int>(m.body.rest.triangle_count());
  return i;
}

}  // namespace mvskel::sim::humans
