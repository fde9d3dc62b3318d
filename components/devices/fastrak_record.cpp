#include "components/devices/fastrak_record.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "components/devices/fastrak_fields.h"
#include "components/geometry/spatial.h"

namespace tactus::devices::fastrak {

using namespace detail;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

}  // namespace

bool is_item(int item) {
  return describe(item).has_value();
}

size_t record_size(const Format& f) {
  size_t n = 3;
  for (int item : f.items)
    if (const auto d = describe(item)) n += item_size(*d, f.binary);
  return n;
}

void encode_record(const Format& f, const Record& r, std::vector<uint8_t>& out) {
  out.push_back('0');
  out.push_back(static_cast<uint8_t>('0' + r.station));
  out.push_back(r.error);
  bool first16 = true;
  for (int item : f.items) {
    const auto d = describe(item);
    if (!d) continue;
    std::array<double, 4> v{};
    switch (d->field) {
      case Field::kSpace:
        out.push_back(' ');
        continue;
      case Field::kCrLf:
        out.insert(out.end(), {'\r', '\n'});
        continue;
      case Field::kStylus:
        out.push_back(' ');
        out.push_back(r.stylus.value_or(0) ? '1' : '0');
        continue;
      case Field::kPosition:
        if (r.position) std::copy_n(r.position->begin(), 3, v.begin());
        break;
      case Field::kRelPosition:
        if (r.rel_position) std::copy_n(r.rel_position->begin(), 3, v.begin());
        break;
      case Field::kEuler:
        if (r.euler_deg) std::copy_n(r.euler_deg->begin(), 3, v.begin());
        break;
      case Field::kCos:
        if (r.cosines) std::copy_n((*r.cosines)[d->cos_row].begin(), 3, v.begin());
        break;
      case Field::kQuaternion:
        if (r.quaternion) v = *r.quaternion;
        break;
    }
    const Enc e = encoding(*d, f.binary);
    for (int i = 0; i < d->values; ++i) put_value(e, d->field, f.centimetres, v[i], first16, out);
  }
}

std::array<uint8_t, 2> encode14(int counts, bool first) {
  const int v = std::clamp(counts, -8192, 8191) & 0x3FFF;
  return {static_cast<uint8_t>((v & 0x7F) | (first ? 0x80 : 0)),
          static_cast<uint8_t>((v >> 7) & 0x7F)};
}

int decode14(uint8_t lo, uint8_t hi) {
  const int v = (lo & 0x7F) | ((hi & 0x7F) << 7);
  return (v & 0x2000) ? v - 0x4000 : v;
}

TrackerSample to_sample(const Record& r, bool centimetres) {
  TrackerSample s;
  const double m = centimetres ? kMetresPerCentimetre : kMetresPerInch;
  if (r.position)
    for (int i = 0; i < 3; ++i) s.p_m[i] = (*r.position)[i] * m;
  std::optional<Vec3> euler_rad;
  if (r.euler_deg)
    euler_rad = Vec3{(*r.euler_deg)[0] / kDeg, (*r.euler_deg)[1] / kDeg, (*r.euler_deg)[2] / kDeg};
  const Eigen::Quaterniond q = to_eigen(r.quaternion.value_or(Quat{0, 0, 0, 0}));
  if (q.norm() > 1e-9)
    s.q = to_quat(q.normalized());
  else if (euler_rad)
    s.q = to_quat(quat_from_euler(*euler_rad, kTrackerEuler));
  s.euler_rad = euler_rad ? *euler_rad : euler_from_quat(s.q, kTrackerEuler);
  s.error = r.error;
  return s;
}

Record from_pose(const Pose& pose, uint8_t error, const Format& f) {
  Record r;
  r.error = error;
  Eigen::Quaterniond q = to_eigen(pose.q);
  const double n = q.norm();
  if (n > 1e-12 && std::isfinite(n))
    q.coeffs() /= q.w() < 0 ? -n : n;
  else
    q = Eigen::Quaterniond::Identity();
  const double unit = f.centimetres ? kMetresPerCentimetre : kMetresPerInch;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  for (int item : f.items) {
    const auto d = describe(item);
    if (!d) continue;
    switch (d->field) {
      case Field::kPosition:
        r.position = {pose.p_m[0] / unit, pose.p_m[1] / unit, pose.p_m[2] / unit};
        break;
      case Field::kRelPosition:
        r.rel_position = std::array<double, 3>{};
        break;
      case Field::kEuler: {
        const Vec3 e = euler_from_rotation(R, kTrackerEuler);
        r.euler_deg = {e[0] * kDeg, e[1] * kDeg, e[2] * kDeg};
        break;
      }
      case Field::kCos:
        if (!r.cosines) r.cosines.emplace();
        for (int i = 0; i < 3; ++i) (*r.cosines)[d->cos_row][i] = R(i, d->cos_row);
        break;
      case Field::kQuaternion:
        r.quaternion = to_quat(q);
        break;
      case Field::kStylus:
        r.stylus = 0;
        break;
      case Field::kSpace:
      case Field::kCrLf:
        break;
    }
  }
  return r;
}

}  // namespace tactus::devices::fastrak
