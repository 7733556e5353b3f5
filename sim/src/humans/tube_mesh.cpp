// Tubes and ellipsoids for the procedural mannequin (see tube_mesh.hpp).
#include "humans/tube_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mvskel::sim::humans {
namespace {

struct Ring {
  Eigen::Vector3d c, t;
  double rx, ry;
  SkinInfluence influence;
  core::BodyPart part;
  Rgb8 colour;
};

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

SkinInfluence blend(int bone_a, int bone_b, double w_b) {
  SkinInfluence inf;
  if (bone_a == bone_b || w_b <= 0.0 || w_b >= 1.0) {
    inf.bone[0] = static_cast<std::uint16_t>(w_b >= 1.0 ? bone_b : bone_a);
    inf.weight[0] = 1.0f;
    return inf;
  }
  inf.bone = {static_cast<std::uint16_t>(bone_a), static_cast<std::uint16_t>(bone_b), 0, 0};
  inf.weight = {static_cast<float>(1.0 - w_b), static_cast<float>(w_b), 0.0f, 0.0f};
  return inf;
}

// Ring frame: u towards ref (orthogonalised against t), v = t x u.
void frame(const Eigen::Vector3d& t, const Eigen::Vector3d& ref, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  u = ref - ref.dot(t) * t;
  if (u.norm() < 1e-6) u = t.unitOrthogonal();
  u.normalize();
  v = t.cross(u);
}

std::uint32_t add_vertex(SkinnedBody& body, const Eigen::Vector3d& p, const SkinInfluence& inf, core::BodyPart part,
                         Rgb8 colour) {
  body.rest.positions_m.push_back(p.cast<float>());
  body.rest.normals.push_back(Eigen::Vector3f::UnitZ());
  body.rest.colours.push_back(colour);
  body.rest.parts.push_back(part);
  body.influence.push_back(inf);
  return static_cast<std::uint32_t>(body.rest.positions_m.size() - 1);
}

void add_tri(SkinnedBody& body, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  body.rest.indices.insert(body.rest.indices.end(), {a, b, c});
}

}  // namespace

void append_tube(const Tube& tube, SkinnedBody& body) {
  const std::size_t nk = tube.keys.size();
  std::vector<double> arc(nk, 0.0);
  for (std::size_t k = 1; k < nk; ++k) arc[k] = arc[k - 1] + (tube.keys[k].p - tube.keys[k - 1].p).norm();

  // Rings along the polyline, spaced at most ring_spacing_m apart, one on every key.
  std::vector<Ring> rings;
  for (std::size_t s = 0; s + 1 < nk; ++s) {
    const TubeKey& a = tube.keys[s];
    const TubeKey& b = tube.keys[s + 1];
    const double len = arc[s + 1] - arc[s];
    if (len < 1e-9) continue;
    const Eigen::Vector3d dir = (b.p - a.p) / len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / tube.ring_spacing_m)));
    for (int i = (rings.empty() ? 0 : 1); i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const double s_arc = arc[s] + u * len;
      Ring r;
      r.c = a.p + u * (b.p - a.p);
      r.t = dir;
      if (i == n && s + 2 < nk) {  // interior key: the mean of both directions
        const Eigen::Vector3d next = tube.keys[s + 2].p - b.p;
        if (next.norm() > 1e-9) r.t = (dir + next.normalized()).normalized();
      }
      r.rx = (1 - u) * a.rx + u * b.rx;
      r.ry = (1 - u) * a.ry + u * b.ry;
      // Which segment's bone, and the blend with the neighbouring segment across a key.
      std::size_t seg = s;
      if (i == n && s + 2 < nk) seg = s + 1;
      int bone_a = tube.segments[seg].skin_bone, bone_b = bone_a;
      double w_b = 0.0;
      for (std::size_t k = 1; k + 1 < nk; ++k) {
        const double bw = tube.keys[k].blend_m;
        if (bw <= 0.0 || std::abs(s_arc - arc[k]) >= bw) continue;
        bone_a = tube.segments[k - 1].skin_bone;
        bone_b = tube.segments[k].skin_bone;
        w_b = smoothstep((s_arc - (arc[k] - bw)) / (2.0 * bw));
      }
      r.influence = blend(bone_a, bone_b, w_b);
      r.part = tube.segments[seg].part;
      r.colour = tube.segments[seg].colour;
      rings.push_back(r);
    }
  }
  if (rings.size() < 2) return;

  // Caps: rings shrinking on a quarter circle to a pole, with the end ring's attributes.
  const auto cap = [&](const Ring& end, double sign) {
    std::vector<Ring> out;
    const double depth = 0.5 * (end.rx + end.ry);
    for (int i = 1; i < tube.cap_rings; ++i) {
      const double phi = 0.5 * std::numbers::pi * i / tube.cap_rings;
      Ring r = end;
      r.c = end.c + sign * depth * std::sin(phi) * end.t;
      r.rx = end.rx * std::cos(phi);
      r.ry = end.ry * std::cos(phi);
      out.push_back(r);
    }
    return std::make_pair(out, Eigen::Vector3d(end.c + sign * depth * end.t));
  };
  auto [start_rings, start_pole] = cap(rings.front(), -1.0);
  auto [end_rings, end_pole] = cap(rings.back(), +1.0);
  std::vector<Ring> all(start_rings.rbegin(), start_rings.rend());
  all.insert(all.end(), rings.begin(), rings.end());
  all.insert(all.end(), end_rings.begin(), end_rings.end());

  const int m = tube.around;
  std::vector<std::uint32_t> first(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Ring& r = all[i];
    Eigen::Vector3d u, v;
    frame(r.t, tube.ref, u, v);
    for (int k = 0; k < m; ++k) {
      const double th = 2.0 * std::numbers::pi * k / m;
      const std::uint32_t id =
          add_vertex(body, r.c + r.rx * std::cos(th) * u + r.ry * std::sin(th) * v, r.influence, r.part, r.colour);
      if (k == 0) first[i] = id;
    }
  }
  // Quads between rings: (a, b, c) and (b, d, c) face outwards (d(theta) x d(s) points out).
  for (std::size_t i = 0; i + 1 < all.size(); ++i)
    for (int k = 0; k < m; ++k) {
      const std::uint32_t a = first[i] + k, b = first[i] + (k + 1) % m;
      const std::uint32_t c = first[i + 1] + k, d = first[i + 1] + (k + 1) % m;
      add_tri(body, a, b, c);
      add_tri(body, b, d, c);
    }
  const Ring& r0 = all.front();
  const Ring& r1 = all.back();
  const std::uint32_t p0 = add_vertex(body, start_pole, r0.influence, r0.part, r0.colour);
  const std::uint32_t p1 = add_vertex(body, end_pole, r1.influence, r1.part, r1.colour);
  const std::uint32_t last = first.back();
  for (int k = 0; k < m; ++k) {
    add_tri(body, p0, first.front() + (k + 1) % m, first.front() + k);
    add_tri(body, p1, last + k, last + (k + 1) % m);
  }
}

void append_ellipsoid(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& half,
                      int rings, int around, int skin_bone, core::BodyPart part, Rgb8 colour, SkinnedBody& body) {
  SkinInfluence inf;
  inf.bone[0] = static_cast<std::uint16_t>(skin_bone);
  inf.weight[0] = 1.0f;
  // Latitude rings from bottom to top around R's third axis, poles separate.
  const auto at = [&](double lat, double lon) {
    const Eigen::Vector3d unit(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    return Eigen::Vector3d(centre + R * unit.cwiseProduct(half));
  };
  std::vector<std::uint32_t> first;
  for (int i = 1; i < rings; ++i) {
    const double lat = -0.5 * std::numbers::pi + std::numbers::pi * i / rings;
    for (int k = 0; k < around; ++k) {
      const std::uint32_t id = add_vertex(body, at(lat, 2.0 * std::numbers::pi * k / around), inf, part, colour);
      if (k == 0) first.push_back(id);
    }
  }
  // Going up in latitude is d(s); longitude (x towards y) is d(theta): a, b, c as in tubes.
  for (std::size_t i = 0; i + 1 < first.size(); ++i)
    for (int k = 0; k < around; ++k) {
      const std::uint32_t a = first[i] + k, b = first[i] + (k + 1) % around;
      const std::uint32_t c = first[i + 1] + k, d = first[i + 1] + (k + 1) % around;
      add_tri(body, a, b, c);
      add_tri(body, b, d, c);
    }
  const std::uint32_t south = add_vertex(body, at(-0.5 * std::numbers::pi, 0.0), inf, part, colour);
  const std::uint32_t north = add_vertex(body, at(0.5 * std::numbers::pi, 0.0), inf, part, colour);
  for (int k = 0; k < around; ++k) {
    add_tri(body, south, first.front() + (k + 1) % around, first.front() + k);
    add_tri(body, north, first.back() + k, first.back() + (k + 1) % around);
  }
}

void finish_normals(TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> acc(mesh.positions_m.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3f n = (mesh.positions_m[b] - mesh.positions_m[a]).cross(mesh.positions_m[c] - mesh.positions_m[a]);
    acc[a] += n;
    acc[b] += n;
    acc[c] += n;
  }
  mesh.normals.resize(acc.size());
  for (std::size_t v = 0; v < acc.size(); ++v)
    mesh.normals[v] = acc[v].norm() > 0 ? acc[v].normalized() : Eigen::Vector3f::UnitZ();
}

}  // namespace mvskel::sim::humans
