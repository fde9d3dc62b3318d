#include "components/physics/anchor.h"

#include <cmath>

namespace tactus::physics {
namespace {

using Vec = std::array<double, 3>;
using Mat = std::array<double, 9>;

struct Frame {
  Vec p{};
  Mat R{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

// A body's frame in W; static geometry (null) is W itself.
Frame frame_of(dBodyID b) {
  Frame f;
  if (!b) return f;
  const dReal* p = dBodyGetPosition(b);
  const dReal* R = dBodyGetRotation(b);  // 3 × 4, row-major
  for (int r = 0; r < 3; ++r) {
    f.p[r] = p[r];
    for (int c = 0; c < 3; ++c) f.R[3 * r + c] = R[4 * r + c];
  }
  return f;
}

Vec times(const Mat& R, const Vec& v) {
  Vec y{};
  for (int r = 0; r < 3; ++r) y[r] = R[3 * r] * v[0] + R[3 * r + 1] * v[1] + R[3 * r + 2] * v[2];
  return y;
}
Vec times_transposed(const Mat& R, const Vec& v) {
  Vec y{};
  for (int c = 0; c < 3; ++c) y[c] = R[c] * v[0] + R[3 + c] * v[1] + R[6 + c] * v[2];
  return y;
}

// The anchored body: the pair's dynamic body of g1, else g2's; the other is its reference.
std::pair<dBodyID, dBodyID> roles(dBodyID b1, dBodyID b2) {
  return b1 ? std::pair{b1, b2} : std::pair{b2, dBodyID{nullptr}};
}

// Where the anchored body's material point now at c would be at the anchored pose (fa, fr:
// the bodies' frames now), to c, along the surface (normal n).
Vec slip(const Frame& fa, const Frame& fr, const std::array<double, 3>& p_anchor,
         const std::array<double, 9>& R_anchor, const dReal* c, const dReal* n) {
  const Vec local = times_transposed(fa.R, {c[0] - fa.p[0], c[1] - fa.p[1], c[2] - fa.p[2]});
  const Vec in_ref = times(R_anchor, local);
  const Vec back =
      times(fr.R, {p_anchor[0] + in_ref[0], p_anchor[1] + in_ref[1], p_anchor[2] + in_ref[2]});
  Vec s{};
  for (int k = 0; k < 3; ++k) s[k] = c[k] - (fr.p[k] + back[k]);
  const double sn = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
  for (int k = 0; k < 3; ++k) s[k] -= sn * n[k];
  return s;
}

double norm(const Vec& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// The anchored body's pose in the reference's frame: Rᵣᵀ (p_a − p_r) and Rᵣᵀ R_a.
void relative_pose(const Frame& fa, const Frame& fr, Vec& p, Mat& R) {
  p = times_transposed(fr.R, {fa.p[0] - fr.p[0], fa.p[1] - fr.p[1], fa.p[2] - fr.p[2]});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      R[3 * r + c] = fr.R[r] * fa.R[c] + fr.R[3 + r] * fa.R[3 + c] + fr.R[6 + r] * fa.R[6 + c];
}

}  // namespace

void FrictionAnchors::begin_step() {
  for (auto& [key, a] : anchors_) a.touched = false;
}

bool FrictionAnchors::touch(int g1, int g2, dBodyID b1, dBodyID b2, const dContactGeom* contacts,
                            size_t n) {
  const auto key = std::pair{g1, g2};
  for (size_t k = 0; k < n; ++k) {
    const dReal* c = contacts[k].pos;
    const dReal* nn = contacts[k].normal;
    dVector3 v1 = {0, 0, 0}, v2 = {0, 0, 0};
    if (b1) dBodyGetPointVel(b1, c[0], c[1], c[2], v1);
    if (b2) dBodyGetPointVel(b2, c[0], c[1], c[2], v2);
    Vec t{v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
    const double tn = t[0] * nn[0] + t[1] * nn[1] + t[2] * nn[2];
    for (int d = 0; d < 3; ++d) t[d] -= tn * nn[d];
    if (norm(t) > kSlipSpeed_m_s) {
      anchors_.erase(key);
      return false;
    }
  }
  const auto [a, ref] = roles(b1, b2);
  const Frame fa = frame_of(a), fr = frame_of(ref);
  auto it = anchors_.find(key);
  const bool fresh = it == anchors_.end();
  if (fresh) it = anchors_.emplace(key, Anchor{}).first;
  Anchor& x = it->second;
  x.touched = true;
  Vec p_now;
  Mat R_now;
  relative_pose(fa, fr, p_now, R_now);
  // cos of the angle between the anchored and the current relative rotation: (tr(Rᵀ R') − 1)/2
  double trace = 0;
  for (int k = 0; k < 9; ++k) trace += x.R[k] * R_now[k];
  if (fresh || (trace - 1) / 2 < std::cos(kMaxTurn_rad)) x.p = p_now, x.R = R_now;
  // A slip beyond the bound re-anchors where the bodies are (then every slip is 0).
  for (int pass = 0; pass < 2; ++pass) {
    slips_.clear();
    bool renew = false;
    for (size_t k = 0; k < n; ++k) {
      slips_.push_back(slip(fa, fr, x.p, x.R, contacts[k].pos, contacts[k].normal));
      renew = renew || norm(slips_.back()) > kMaxSlip_m;
    }
    if (!renew) break;
    x.p = p_now, x.R = R_now;
  }
  return true;
}

void FrictionAnchors::apply(size_t k, dBodyID b1, dContact& ct, double h) const {
  const Vec& s = slips_[k];
  const double len = norm(s);
  if (len < 1e-12) return;
  // The joint's rows act on v(b1) − v(b2): the anchored body's slip taken back is −s for it,
  // so +s when it is the joint's second body (b1 static).
  const double sign = b1 ? -1.0 : 1.0;
  for (int d = 0; d < 3; ++d) ct.fdir1[d] = s[d] / len;
  ct.surface.mode |= dContactFDir1 | dContactMotion1;
  ct.surface.motion1 = sign * kGain * len / h;
}

void FrictionAnchors::end_step() {
  std::erase_if(anchors_, [](const auto& e) { return !e.second.touched; });
}

void FrictionAnchors::save(ByteWriter& w) const {
  w.u32(static_cast<uint32_t>(anchors_.size()));
  for (const auto& [key, x] : anchors_) {
    w.u32(static_cast<uint32_t>(key.first));
    w.u32(static_cast<uint32_t>(key.second));
    for (double v : x.p) w.f64(v);
    for (double v : x.R) w.f64(v);
  }
}

void FrictionAnchors::load(ByteReader& r) {
  anchors_.clear();
  const uint32_t n = r.u32();
  for (uint32_t i = 0; i < n; ++i) {
    const int g1 = static_cast<int>(r.u32()), g2 = static_cast<int>(r.u32());
    Anchor x;
    for (double& v : x.p) v = r.f64();
    for (double& v : x.R) v = r.f64();
    anchors_[{g1, g2}] = x;
  }
}

}  // namespace tactus::physics
