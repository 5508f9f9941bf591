// Aerodynamic loads on the wing elements (paper 4.1, 4.4, eqs. 1-4).
//
// For element i with centre of pressure p (body frame, about the centre of mass):
//   v = omega x p + v_center + w(p) Y                      (eq. 2, relative to the air)
// where w(p) = v0 + g . p_disk / R is the rotor's wake moving the air down the stick (bamboo/
// inflow.h; zero gives the paper's still air) and p_disk is p in the disk plane, from the axis.
//   alpha = atan2(-v.n, |v - (v.n) n|)                     signed: > 0 when the air strikes
//                                                          the lower face (-n side)
//   Re = rho |v| chord / mu
//   f_l = 1/2 rho |v|^2 A c_l  (v x n) x v / |(v x n) x v| (eq. 3, normalised)
//   f_d = -1/2 rho |v| v A c_d                             (eq. 4, against v)
// c_l is odd in alpha, so the lift pushes away from the face the air strikes.
// The force acts at the quarter chord behind the leading edge; which edge leads follows the
// sign of the flow along the element's tangent at its centroid. Torques are summed about the centre
// of mass.
//
// The loop runs over batches of elements in passes: the flow and tan(alpha / 2) at each element
// (the table's angle coordinate; no branches, so the compiler vectorises it), the coefficient
// lookups, the forces (vectorised again), then the sums, two elements at a time in a fixed
// order (see Sums), so the result does not depend on the vector width.
#include "bamboo/forces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "numerics/pair.h"
#include "numerics/vectorize.h"

namespace bamboo {
namespace {

constexpr int kBatch = 64;  // elements per pass: six wings of 10 in one, and its arrays in L1
constexpr double kHalfRho = 0.5 * kAirDensity_kg_m3;
constexpr double kReynoldsPerSpeedChord = kAirDensity_kg_m3 / kAirViscosity_Pa_s;
constexpr double kStill_m2_s2 = 1e-18;  // below this the element sees no air

// tan(alpha / 2) for alpha = atan2(-normal_speed, tangential_speed), tangential_speed >= 0,
// speed = |v|: sin(alpha) / (1 + cos(alpha)) = -v_n / (|v| + v_t), in [-1, 1]; the coordinate
// of the coefficient table's angle nodes (bamboo/aero.h), with one division and no arctangent
// (which took a quarter of a flight's time). Still air gives 0
inline double half_angle_tan(double normal_speed, double speed, double tangential_speed) {
  const double den = speed + tangential_speed;
  return -normal_speed / (den > 0.0 ? den : 1.0);
}

// d force / dw of one element when the air through it moves down the stick faster by dw
// (dv = Y dw), from f = -q |v| c_d v + q c_l (|v| / v_t) (|v|^2 n - (v.n) v), q = rho A / 2;
// selects instead of branches (an element in still air, or with the flow normal to it, has
// no lift term)
inline void force_per_inflow(double vx, double vy, double vz, double nx, double ny, double nz,
                             double speed, double tangential, bool still, bool lifts, double cd,
                             double cl, const AeroCoefficients& per_rad,
                             const AeroCoefficients& per_reynolds, double q_area, double chord_m,
                             double* dfx, double* dfy, double* dfz) {
  // two divisions by safe denominators every time, then selects: no branch
  const double per_speed = 1.0 / (still ? 1.0 : speed);
  const double per_tangential = 1.0 / (lifts ? tangential : 1.0);
  const double speed2 = speed * speed, vn = vx * nx + vy * ny + vz * nz;
  const double d_speed = vy * per_speed;
  const double tangential_rate = (vy - vn * ny) * per_tangential;
  const double d_tangential = lifts ? tangential_rate : 0.0;
  // alpha = atan2(-v.n, v_t)
  const double alpha_rate = (vn * d_tangential - tangential * ny) * (per_speed * per_speed);
  const double d_alpha = lifts ? alpha_rate : 0.0;
  const double d_reynolds = kReynoldsPerSpeedChord * chord_m * d_speed;
  const double d_cd = per_rad.cd * d_alpha + per_reynolds.cd * d_reynolds;
  const double d_cl = per_rad.cl * d_alpha + per_reynolds.cl * d_reynolds;
  // drag: -q (d_cd |v| + c_d d|v|) v - q c_d |v| Y
  const double drag_rate = still ? 0.0 : q_area * (d_cd * speed + cd * d_speed);
  const double drag = still ? 0.0 : q_area * cd * speed;
  // lift: q (d_cl r + c_l d_r) N + q c_l r dN, r = |v| / v_t, N = |v|^2 n - vn v
  const double ratio = speed * per_tangential;
  const double d_ratio =
      (d_speed * tangential - speed * d_tangential) * (per_tangential * per_tangential);
  const double lift_rate = lifts ? q_area * (d_cl * ratio + cl * d_ratio) : 0.0;
  const double lift = lifts ? q_area * cl * ratio : 0.0;
  const double two_vy = 2.0 * vy;
  *dfx = lift_rate * (speed2 * nx - vn * vx) + lift * (two_vy * nx - ny * vx) - drag_rate * vx;
  *dfy = lift_rate * (speed2 * ny - vn * vy) + lift * (two_vy * ny - ny * vy - vn) -
         drag_rate * vy - drag;
  *dfz = lift_rate * (speed2 * nz - vn * vz) + lift * (two_vy * nz - ny * vz) - drag_rate * vz;
}

// one batch's per-element values, coordinate by coordinate
struct Batch {
  double px[kBatch], py[kBatch], pz[kBatch];  // centre of pressure
  double vx[kBatch], vy[kBatch], vz[kBatch];  // air velocity relative to the element
  double w[kBatch];                           // the wake's inflow there
  double speed2[kBatch], speed[kBatch], vn[kBatch], tangential[kBatch];
  double fx[kBatch], fy[kBatch], fz[kBatch];
  double dfx[kBatch], dfy[kBatch], dfz[kBatch];  // only for the gradient response: d force / dw
};

// the table lookup's side of a batch, apart from Batch: its address goes to the table, and a
// Batch whose address had escaped could, to the compiler, alias the element arrays, which
// stops it vectorising the passes that write to the batch
struct Coefficients {
  double half_tan[kBatch], reynolds[kBatch], cd[kBatch], cl[kBatch];
  // only for the gradient response: the table's slopes
  double cd_per_rad[kBatch], cl_per_rad[kBatch], cd_per_reynolds[kBatch], cl_per_reynolds[kBatch];
};

// The sums below run over the batch's elements two at a time, as pairs: lane 0 adds up the
// even elements, lane 1 the odd ones, and the lanes are added at the end. That order is the
// source's, so both builds give the same sums whatever their vector widths; in pairs the
// additions cost half (they were a tenth of a flight).

// a running sum of forces f at points p, of their torques p x f and of the thrust's first
// moment over the disk (the points measured from the stick, d)
class Sums {
 public:
  void add(Pair px, Pair py, Pair pz, Pair fx, Pair fy, Pair fz, Pair dx, Pair dz) {
    f_[0] += fx;
    f_[1] += fy;
    f_[2] += fz;
    t_[0] += py * fz - pz * fy;
    t_[1] += pz * fx - px * fz;
    t_[2] += px * fy - py * fx;
    moment_[0] += fy * dx;
    moment_[1] += fy * dz;
  }
  Eigen::Vector3d force() const {
    return Eigen::Vector3d(lane_sum(f_[0]), lane_sum(f_[1]), lane_sum(f_[2]));
  }
  Eigen::Vector3d torque() const {
    return Eigen::Vector3d(lane_sum(t_[0]), lane_sum(t_[1]), lane_sum(t_[2]));
  }
  Eigen::Vector3d thrust_moment() const {
    return Eigen::Vector3d(lane_sum(moment_[0]), 0.0, lane_sum(moment_[1]));
  }

 private:
  Pair f_[3] = {}, t_[3] = {}, moment_[2] = {};
};

// the same for the wake's response: d force / dw and d torque / dw, unweighted for the uniform
// part and weighted by w = g . p_disk / R for g along X (wx) and along Z (wz), and d thrust
// moment / dv0 and / dg
class GradientSums {
 public:
  void add(Pair wx, Pair wz, Pair fx, Pair fy, Pair fz, Pair tx, Pair ty, Pair tz, Pair dx,
           Pair dz) {
    const Pair f[3] = {fx, fy, fz}, t[3] = {tx, ty, tz};
    for (int i = 0; i < 3; ++i) {
      force_[i] += f[i];
      torque_[i] += t[i];
      force_x_[i] += wx * f[i];
      force_z_[i] += wz * f[i];
      torque_x_[i] += wx * t[i];
      torque_z_[i] += wz * t[i];
    }
    uniform_moment_[0] += fy * dx;
    uniform_moment_[1] += fy * dz;
    moment_[0] += fy * dx * wx;
    moment_[1] += fy * dx * wz;
    moment_[2] += fy * dz * wx;
    moment_[3] += fy * dz * wz;
  }
  // every entry of *r; g has no Y part, so the Y columns (and the thrust moment's Y row) are 0
  void write(GradientResponse* r) const {
    const auto vector = [](const Pair* v) {
      return Eigen::Vector3d(lane_sum(v[0]), lane_sum(v[1]), lane_sum(v[2]));
    };
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    r->force_per_uniform = vector(force_);
    r->torque_per_uniform = vector(torque_);
    r->thrust_moment_per_uniform =
        Eigen::Vector3d(lane_sum(uniform_moment_[0]), 0.0, lane_sum(uniform_moment_[1]));
    r->force_per_gradient << vector(force_x_), zero, vector(force_z_);
    r->torque_per_gradient << vector(torque_x_), zero, vector(torque_z_);
    r->thrust_moment_per_gradient << lane_sum(moment_[0]), 0.0, lane_sum(moment_[1]), 0.0, 0.0, 0.0,
        lane_sum(moment_[2]), 0.0, lane_sum(moment_[3]);
  }

 private:
  Pair force_[3] = {}, torque_[3] = {};
  Pair uniform_moment_[2] = {};  // along X and Z
  Pair force_x_[3] = {}, force_z_[3] = {}, torque_x_[3] = {}, torque_z_[3] = {};
  Pair moment_[4] = {};  // (0, 0), (0, 2), (2, 0), (2, 2)
};

// a batch of odd length gets a zero element after its last, so the pairs come out even: no
// force at the centre of mass adds nothing to any sum
void pad_to_pairs(int m, double* px, double* py, double* pz, double* fx, double* fy, double* fz) {
  if (m % 2 == 0) return;
  px[m] = py[m] = pz[m] = 0.0;
  fx[m] = fy[m] = fz[m] = 0.0;
}

}  // namespace

double half_angle_tangent(double normal_speed, double tangential_speed) {
  const double speed = std::sqrt(normal_speed * normal_speed + tangential_speed * tangential_speed);
  return half_angle_tan(normal_speed, speed, tangential_speed);
}

ElementSet make_element_set(const std::vector<WingElement>& elements,
                            const Eigen::Vector3d& center_of_mass_m) {
  ElementSet set;
  const Eigen::Index n = static_cast<Eigen::Index>(elements.size());
  set.wing.reserve(elements.size());
  set.area_m2.reserve(elements.size());
  set.chord_m.reserve(elements.size());
  for (ElementSet::Vectors* m : {&set.cp_forward_m, &set.cp_backward_m, &set.normal, &set.leading,
                                 &set.centroid_cross_leading})
    m->resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const WingElement& e = elements[static_cast<std::size_t>(i)];
    set.wing.push_back(e.wing);
    set.area_m2.push_back(e.area_m2);
    set.chord_m.push_back(e.chord_m);
    set.cp_forward_m.row(i) = (e.cp_forward_m - center_of_mass_m).transpose();
    set.cp_backward_m.row(i) = (e.cp_backward_m - center_of_mass_m).transpose();
    set.normal.row(i) = e.normal.transpose();
    set.leading.row(i) = e.leading.transpose();
    const Eigen::Vector3d centroid = 0.5 * (e.cp_forward_m + e.cp_backward_m) - center_of_mass_m;
    set.centroid_cross_leading.row(i) = centroid.cross(e.leading).transpose();
  }
  set.axis_to_com_m = Eigen::Vector3d(center_of_mass_m.x(), 0.0, center_of_mass_m.z());
  return set;
}

namespace {

// the element arrays' columns as the batch passes read them
struct Columns {
  explicit Columns(const ElementSet& e)
      : fwx(e.cp_forward_m.col(0).data()),
        fwy(e.cp_forward_m.col(1).data()),
        fwz(e.cp_forward_m.col(2).data()),
        bkx(e.cp_backward_m.col(0).data()),
        bky(e.cp_backward_m.col(1).data()),
        bkz(e.cp_backward_m.col(2).data()),
        nx(e.normal.col(0).data()),
        ny(e.normal.col(1).data()),
        nz(e.normal.col(2).data()),
        lx(e.leading.col(0).data()),
        ly(e.leading.col(1).data()),
        lz(e.leading.col(2).data()),
        kx(e.centroid_cross_leading.col(0).data()),
        ky(e.centroid_cross_leading.col(1).data()),
        kz(e.centroid_cross_leading.col(2).data()),
        area(e.area_m2.data()),
        chord(e.chord_m.data()) {}
  const double *fwx, *fwy, *fwz, *bkx, *bky, *bkz, *nx, *ny, *nz, *lx, *ly, *lz, *kx, *ky, *kz;
  const double *area, *chord;
};

// the body's spin and velocity, and the wake over the disk plane: w(p) = w_com + gx px + gz pz
struct Motion {
  double ox, oy, oz, cx, cy, cz, gx, gz, w_com;
};

// the flow at each element of the batch starting at s: the quarter chord behind whichever
// edge leads (judged at the centroid), eq. 2 with the wake, and the table's inputs (tan(alpha /
// 2) and the Reynolds number) written straight into c; __restrict tells g++ that b and c do not
// overlap, without which it leaves the loop scalar (a copy between them cost 5 % of the loads
// in wasm, where memcpy is a loop)
void flow_pass(const Columns& e, const Motion& u, std::size_t s, int m, Batch& __restrict b,
               Coefficients& __restrict c) {
  BAMBOO_VECTORIZE
  for (int k = 0; k < m; ++k) {
    const bool forward = (u.ox * e.kx[s + k] + u.oy * e.ky[s + k] + u.oz * e.kz[s + k]) +
                             (u.cx * e.lx[s + k] + u.cy * e.ly[s + k] + u.cz * e.lz[s + k]) >=
                         0.0;
    // both loaded, then selected: a select, not a branch
    const double fx = e.fwx[s + k], fy = e.fwy[s + k], fz = e.fwz[s + k];
    const double bx = e.bkx[s + k], by = e.bky[s + k], bz = e.bkz[s + k];
    const double px = forward ? fx : bx, py = forward ? fy : by, pz = forward ? fz : bz;
    const double w = u.w_com + (u.gx * px + u.gz * pz);
    const double vx = (u.oy * pz - u.oz * py) + u.cx;
    const double vy = (u.oz * px - u.ox * pz) + u.cy + w;
    const double vz = (u.ox * py - u.oy * px) + u.cz;
    const double speed2 = vx * vx + vy * vy + vz * vz;
    const double vn = vx * e.nx[s + k] + vy * e.ny[s + k] + vz * e.nz[s + k];
    const double across2 = speed2 - vn * vn;
    const double tangential = std::sqrt(across2 > 0.0 ? across2 : 0.0);
    const double speed = std::sqrt(speed2);
    b.px[k] = px;
    b.py[k] = py;
    b.pz[k] = pz;
    b.w[k] = w;
    b.vx[k] = vx;
    b.vy[k] = vy;
    b.vz[k] = vz;
    b.speed2[k] = speed2;
    b.speed[k] = speed;
    b.vn[k] = vn;
    b.tangential[k] = tangential;
    c.half_tan[k] = half_angle_tan(vn, speed, tangential);
    c.reynolds[k] = kReynoldsPerSpeedChord * speed * e.chord[s + k];
  }
}

// the forces, eqs. 3-4 ((v x n) x v = n |v|^2 - v (v.n), of length |v| |v_t|); an element in
// still air feels none
void force_pass(const Columns& e, const Coefficients& c, std::size_t s, int m, Batch& b) {
  BAMBOO_VECTORIZE
  for (int k = 0; k < m; ++k) {
    const double speed2 = b.speed2[k], speed = b.speed[k], vn = b.vn[k];
    const bool still = speed2 < kStill_m2_s2;
    const bool lifts = (speed2 >= kStill_m2_s2) & (b.tangential[k] > 1e-12 * speed);
    const double q_area = kHalfRho * e.area[s + k];
    const double drag = still ? 0.0 : q_area * c.cd[k] * speed;
    const double lift = lifts ? q_area * c.cl[k] * speed2 : 0.0;
    const double across = lifts ? speed * b.tangential[k] : 1.0;
    const double lift_per_across = lift / across;  // one division, not three
    b.fx[k] = lift_per_across * (speed2 * e.nx[s + k] - vn * b.vx[k]) - drag * b.vx[k];
    b.fy[k] = lift_per_across * (speed2 * e.ny[s + k] - vn * b.vy[k]) - drag * b.vy[k];
    b.fz[k] = lift_per_across * (speed2 * e.nz[s + k] - vn * b.vz[k]) - drag * b.vz[k];
  }
}

// d force / dw at each element of the batch, summed with w = g . disk_point / R for the
// gradient's response (the disk point measured from the stick: the element plus `to_axis`)
void response_pass(const Columns& e, const Coefficients& c, std::size_t s, int m, double ax,
                   double az, double per_radius_m, Batch& b, GradientSums& gradient) {
  BAMBOO_VECTORIZE
  for (int k = 0; k < m; ++k) {
    const double speed = b.speed[k];
    const bool still = b.speed2[k] < kStill_m2_s2;
    const bool lifts = (b.speed2[k] >= kStill_m2_s2) & (b.tangential[k] > 1e-12 * speed);
    force_per_inflow(b.vx[k], b.vy[k], b.vz[k], e.nx[s + k], e.ny[s + k], e.nz[s + k], speed,
                     b.tangential[k], still, lifts, c.cd[k], c.cl[k],
                     AeroCoefficients{c.cd_per_rad[k], c.cl_per_rad[k]},
                     AeroCoefficients{c.cd_per_reynolds[k], c.cl_per_reynolds[k]},
                     kHalfRho * e.area[s + k], e.chord[s + k], &b.dfx[k], &b.dfy[k], &b.dfz[k]);
  }
  pad_to_pairs(m, b.px, b.py, b.pz, b.dfx, b.dfy, b.dfz);
  for (int k = 0; k < m; k += 2) {
    const Pair px = load_pair(b.px + k), py = load_pair(b.py + k), pz = load_pair(b.pz + k);
    const Pair fx = load_pair(b.dfx + k), fy = load_pair(b.dfy + k), fz = load_pair(b.dfz + k);
    const Pair dx = px + ax, dz = pz + az;  // the disk point
    const Pair wx = dx * per_radius_m, wz = dz * per_radius_m;
    const Pair tx = py * fz - pz * fy, ty = pz * fx - px * fz, tz = px * fy - py * fx;
    gradient.add(wx, wz, fx, fy, fz, tx, ty, tz, dx, dz);
  }
}

// each element's flow and force, for `bamboo forces` and the tests
void record_states(const Batch& b, const Coefficients& c, std::size_t s, int m,
                   std::vector<ElementState>& states) {
  for (int k = 0; k < m; ++k) {
    ElementState& e = states[s + k];
    e.center_of_pressure_m = Eigen::Vector3d(b.px[k], b.py[k], b.pz[k]);
    e.induced_m_s = b.w[k];
    if (b.speed2[k] < kStill_m2_s2) continue;
    e.alpha_rad = std::atan2(-b.vn[k], b.tangential[k]);
    e.reynolds = c.reynolds[k];
    e.coefficients = AeroCoefficients{c.cd[k], c.cl[k]};
    e.force_N = Eigen::Vector3d(b.fx[k], b.fy[k], b.fz[k]);
  }
}

}  // namespace

AeroLoads aerodynamic_loads(const ElementSet& elements, const CoefficientTable& coefficients,
                            const Eigen::Vector3d& velocity_m_s, const Eigen::Vector3d& omega_rad_s,
                            const BodyInflow& inflow, std::vector<ElementState>* states,
                            GradientResponse* response) {
  const std::size_t n = elements.area_m2.size();
  if (states) states->assign(n, ElementState{});
  const Columns columns(elements);
  // the gradient's Y part is left out: w varies over the disk plane only
  const double per_radius = 1.0 / inflow.radius_m;  // one division, not one per element
  const double gx = inflow.gradient_m_s.x() * per_radius;
  const double gz = inflow.gradient_m_s.z() * per_radius;
  const double ax = elements.axis_to_com_m.x(), az = elements.axis_to_com_m.z();
  const Motion motion{omega_rad_s.x(),
                      omega_rad_s.y(),
                      omega_rad_s.z(),
                      velocity_m_s.x(),
                      velocity_m_s.y(),
                      velocity_m_s.z(),
                      gx,
                      gz,
                      inflow.uniform_m_s + (gx * ax + gz * az)};

  Sums sums;
  std::optional<GradientSums> gradient;  // zeroed only when asked for: a memset in wasm
  if (response) gradient.emplace();
  Batch b;
  Coefficients c;
  const CoefficientTable::SlopeArrays slopes{c.cd_per_rad, c.cl_per_rad, c.cd_per_reynolds,
                                             c.cl_per_reynolds};
  for (std::size_t start = 0; start < n; start += kBatch) {
    const int m = static_cast<int>(std::min<std::size_t>(kBatch, n - start));
    flow_pass(columns, motion, start, m, b, c);
    // the coefficients: one table lookup each (with the cell's slopes for the response)
    coefficients.lookup(m, c.half_tan, c.reynolds, c.cd, c.cl, response ? &slopes : nullptr);
    force_pass(columns, c, start, m, b);
    pad_to_pairs(m, b.px, b.py, b.pz, b.fx, b.fy, b.fz);
    for (int k = 0; k < m; k += 2) {
      const Pair px = load_pair(b.px + k), py = load_pair(b.py + k), pz = load_pair(b.pz + k);
      sums.add(px, py, pz, load_pair(b.fx + k), load_pair(b.fy + k), load_pair(b.fz + k), px + ax,
               pz + az);
    }
    if (response) response_pass(columns, c, start, m, ax, az, per_radius, b, *gradient);
    if (states) record_states(b, c, start, m, *states);
  }
  if (response) gradient->write(response);
  return AeroLoads{sums.force(), sums.torque(), sums.thrust_moment()};
}

}  // namespace bamboo
