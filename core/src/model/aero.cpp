// Aerodynamic coefficients c(alpha, Re) = (c_d, c_l) (paper 4.1, 5.1).
//
// revolving plate:  c_l = cl_max sin(2a),  c_d = cd_normal sin^2(a) + friction / sqrt(Re)
// rbf (paper 5.1):  c_d = sum_k wd_k (phi(r_k) + phi(r_k')),  c_l = sum_k wl_k (phi(r_k) -
// phi(r_k'))
//                   phi(r) = exp(-r^2),  r_k^2 = (A (a - a_k))^2 + (B (Re - Re_k))^2,
//                   r_k' the same with -a_k (the ghost centre)
// rbf on a plate prior: c = plate(a, Re) + rbf(a, Re), with c_d = max(0, .): drag never pushes
//                   a wing forward, whatever the correction
// Both are evaluated at |a| and the sign is put on c_l afterwards, so c_d is exactly even
// and c_l exactly odd in floating point, in `evaluate` and in the table alike.
#include "bamboo/aero.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "numerics/pair.h"

namespace bamboo {
namespace {

constexpr double kHalfPi = 0.5 * kPi;

// a node's (c_d, c_l) as one pair
inline Pair pair(const AeroCoefficients& c) {
  static_assert(sizeof(AeroCoefficients) == sizeof(Pair), "c_d and c_l side by side");
  Pair p;
  std::memcpy(&p, &c, sizeof p);
  return p;
}
constexpr int kMaxRefinements = 3;  // grid sizes tried after the first

// both models at a = |alpha| in [0, pi/2] and an already clamped Re
AeroCoefficients plate_at(const RevolvingPlateModel& p, double a, double reynolds) {
  const double s = std::sin(a);
  const double c = std::cos(a);
  return {p.cd_normal * s * s + p.friction / std::sqrt(reynolds), 2.0 * p.cl_max * s * c};
}

AeroCoefficients rbf_at(const RbfModel& m, double a, double reynolds) {
  AeroCoefficients sum;
  for (const RbfCenter& k : m.centers) {
    const double dr = m.reynolds_weight * (reynolds - k.reynolds);
    const double da = m.alpha_weight_per_rad * (a - k.alpha_rad);
    const double dg = m.alpha_weight_per_rad * (a + k.alpha_rad);  // to the ghost (-a_k, Re_k)
    const double phi = std::exp(-(da * da + dr * dr));
    const double ghost = std::exp(-(dg * dg + dr * dr));
    sum.cd += k.cd_weight * (phi + ghost);
    sum.cl += k.cl_weight * (phi - ghost);
  }
  return sum;
}

// clamp that sends NaN to the lower end
double clamp_reynolds(const AeroModel& model, double reynolds) {
  return std::min(std::max(model.reynolds_min, reynolds), model.reynolds_max);
}

}  // namespace

AeroModel default_aero_model() {
  AeroModel model;
  model.kind = AeroModel::Kind::RevolvingPlate;
  model.plate = RevolvingPlateModel{1.7, 3.4, 2.656};
  model.name = "revolving flat plate (default)";
  model.source =
      "Quasi-steady flat plate revolving like a propeller blade. Revolving model and real "
      "wings at Re 1100-26000 carry a leading-edge vortex and the pressure force is close to "
      "normal to the wing, so c_d = c_l tan(alpha) for the pressure part (Usherwood & "
      "Ellington 2002, J. Exp. Biol. 205:1547-1564 and 205:1565-1576). Form c_l = A sin(2 "
      "alpha), c_d = B - C cos(2 alpha) as in Wang, Birch & Dickinson 2004, J. Exp. Biol. "
      "207:449-460. Numbers from the Drosophila robot wing (Re about 200) of Dickinson, "
      "Lehmann & Sane 1999, Science 284:1954-1960: C_L = 0.225 + 1.58 sin(2.13 alpha - 7.20 "
      "deg), peak 1.81 at 45.6 deg; C_D = 1.92 - 1.55 cos(2.04 alpha - 9.82 deg), 3.46 at 90 "
      "deg. Here cl_max = 1.7 (the published peaks span 1.6-1.8) and cd_normal = 2 cl_max = "
      "3.4, so the pressure force is exactly normal. Skin friction: Blasius laminar plate, "
      "c_f = 1.328/sqrt(Re) per face, 2.656/sqrt(Re) for both faces. The coefficients are "
      "those of the first revolution, before the wing's own wake has built up ('early' "
      "values), at the geometric angle of attack: the simulator applies them at the angle the "
      "rotor's wake leaves (docs/model.md), so the downwash is counted once. Small-angle lift "
      "slope 3.4/rad, within the finite-wing flat-plate slopes at Re 1e4-1e5 (docs/model.md). "
      "Flat-plate coefficients hardly change with Re between 1e4 and 1e5 (Pelletier & Mueller "
      "2000, J. Aircraft 37:825-832; Winslow, Otsuka, Govindarajan & Chopra 2018, J. Aircraft, "
      "doi:10.2514/1.C034415), so the "
      "same curve is used to Re 1e5 with the friction term following Re. Valid for Re 1e3-1e5 "
      "and |alpha| <= 90 deg; Re outside is clamped.";
  model.reynolds_min = 1.0e3;
  model.reynolds_max = 1.0e5;
  return model;
}

double fold_alpha_rad(double alpha_rad) {
  if (std::fabs(alpha_rad) <= kHalfPi) return alpha_rad;
  // remainder rounds the half turns to nearest, so the result lies in [-pi/2, pi/2]
  return std::remainder(alpha_rad, kPi);
}

AeroCoefficients evaluate(const AeroModel& model, double alpha_rad, double reynolds) {
  const double alpha = fold_alpha_rad(alpha_rad);
  const double a = std::fabs(alpha);
  const double re = clamp_reynolds(model, reynolds);
  AeroCoefficients c =
      model.kind == AeroModel::Kind::Rbf ? rbf_at(model.rbf, a, re) : plate_at(model.plate, a, re);
  if (model.kind == AeroModel::Kind::Rbf && model.rbf_on_plate) {
    const AeroCoefficients prior = plate_at(model.plate, a, re);
    c.cd = std::max(0.0, c.cd + prior.cd);
    c.cl += prior.cl;
  }
  c.cl = std::copysign(1.0, alpha) * c.cl;
  return c;
}

namespace {

// Node positions of a grid with na x nr intervals: alpha uniform in tan(alpha / 2) (bamboo/
// aero.h, CoefficientTable); the last Re node is exactly reynolds_max.
double alpha_node(int i, int na) { return i == na ? kHalfPi : 2.0 * std::atan(double(i) / na); }
double reynolds_node(const AeroModel& model, int j, int nr) {
  return j == nr ? model.reynolds_max
                 : model.reynolds_min + (model.reynolds_max - model.reynolds_min) * j / nr;
}

// The RBF on a grid. phi is separable, exp(-(da^2 + dr^2)) = exp(-da^2) exp(-dr^2), so the
// grid costs one exp per grid line and centre instead of one per node and centre.
std::vector<AeroCoefficients> sample_rbf(const AeroModel& model, int na, int nr) {
  const RbfModel& m = model.rbf;
  const std::size_t count = m.centers.size();
  std::vector<double> cd_alpha(std::size_t(na + 1) * count), cl_alpha(cd_alpha.size());
  for (int i = 0; i <= na; ++i) {
    const double a = alpha_node(i, na);
    for (std::size_t k = 0; k < count; ++k) {
      const double da = m.alpha_weight_per_rad * (a - m.centers[k].alpha_rad);
      const double dg = m.alpha_weight_per_rad * (a + m.centers[k].alpha_rad);
      const double phi = std::exp(-da * da), ghost = std::exp(-dg * dg);
      cd_alpha[i * count + k] = m.centers[k].cd_weight * (phi + ghost);
      cl_alpha[i * count + k] = m.centers[k].cl_weight * (phi - ghost);
    }
  }
  std::vector<double> factor_re(std::size_t(nr + 1) * count);
  for (int j = 0; j <= nr; ++j) {
    const double re = reynolds_node(model, j, nr);
    for (std::size_t k = 0; k < count; ++k) {
      const double dr = m.reynolds_weight * (re - m.centers[k].reynolds);
      factor_re[j * count + k] = std::exp(-dr * dr);
    }
  }
  std::vector<AeroCoefficients> grid(std::size_t(na + 1) * (nr + 1));
  for (int i = 0; i <= na; ++i) {
    for (int j = 0; j <= nr; ++j) {
      AeroCoefficients& c = grid[std::size_t(i) * (nr + 1) + j];
      for (std::size_t k = 0; k < count; ++k) {
        c.cd += cd_alpha[i * count + k] * factor_re[j * count + k];
        c.cl += cl_alpha[i * count + k] * factor_re[j * count + k];
      }
      if (model.rbf_on_plate) {
        const AeroCoefficients prior =
            plate_at(model.plate, alpha_node(i, na), reynolds_node(model, j, nr));
        c.cd = std::max(0.0, c.cd + prior.cd);
        c.cl += prior.cl;
      }
    }
  }
  return grid;
}

// The model on a uniform grid of (na + 1) x (nr + 1) nodes, alpha-major.
std::vector<AeroCoefficients> sample(const AeroModel& model, int na, int nr) {
  if (model.kind == AeroModel::Kind::Rbf) return sample_rbf(model, na, nr);
  std::vector<AeroCoefficients> grid(std::size_t(na + 1) * (nr + 1));
  for (int i = 0; i <= na; ++i) {
    for (int j = 0; j <= nr; ++j) {
      grid[std::size_t(i) * (nr + 1) + j] =
          plate_at(model.plate, alpha_node(i, na), reynolds_node(model, j, nr));
    }
  }
  return grid;
}

double deviation(const AeroCoefficients& mid, const AeroCoefficients& a,
                 const AeroCoefficients& b) {
  return std::max(std::fabs(mid.cd - 0.5 * (a.cd + b.cd)), std::fabs(mid.cl - 0.5 * (a.cl + b.cl)));
}

struct Errors {
  double alpha = 0.0;
  double reynolds = 0.0;
};

// On a grid of 2n intervals, the error of linear interpolation across every other node is
// the error of the grid of n intervals; the fine grid's own error is about a quarter of it.
Errors coarse_errors(const std::vector<AeroCoefficients>& fine, int na, int nr) {
  const int stride = nr + 1;
  auto at = [&](int i, int j) -> const AeroCoefficients& {
    return fine[std::size_t(i) * stride + j];
  };
  Errors e;
  for (int i = 0; i <= na; ++i) {
    for (int j = 0; j <= nr; ++j) {
      if (i % 2 == 1 && j % 2 == 0)
        e.alpha = std::max(e.alpha, deviation(at(i, j), at(i - 1, j), at(i + 1, j)));
      if (j % 2 == 1 && i % 2 == 0)
        e.reynolds = std::max(e.reynolds, deviation(at(i, j), at(i, j - 1), at(i, j + 1)));
    }
  }
  return e;
}

}  // namespace

CoefficientTable::CoefficientTable(const AeroModel& model, int alpha_intervals,
                                   int reynolds_intervals)
    : model_(model) {
  constexpr int kMaxIntervals = 1022;  // (1022 + 1)^2 nodes stay within kMaxTableNodes
  const int na = std::clamp(2 * ((alpha_intervals + 1) / 2), 2, kMaxIntervals);
  const int nr = std::clamp(2 * ((reynolds_intervals + 1) / 2), 2, kMaxIntervals);
  grid_ = sample(model_, na, nr);
  const Errors coarse = coarse_errors(grid_, na, nr);
  set_grid(na, nr, 0.25 * (coarse.alpha + coarse.reynolds));
}

CoefficientTable::CoefficientTable(const AeroModel& model) : model_(model) {
  // each direction gets an eighth of the tolerance; interpolation error scales as step^2
  const double budget = 0.125 * kCoefficientTableTol;
  auto grown = [budget](int n, double error) {  // even, with 20% to spare; NaN keeps n
    if (!(error > budget)) return n;
    return 2 *
           int(std::ceil(std::min(0.6 * n * std::sqrt(error / budget), double(kMaxTableNodes))));
  };
  int na = 100;  // intervals: 1.15 degrees at alpha 0, 0.57 at 90
  int nr = 64;
  Errors error;
  for (int round = 0;; ++round) {
    grid_ = sample(model_, na, nr);
    const Errors coarse = coarse_errors(grid_, na, nr);
    error = {0.25 * coarse.alpha, 0.25 * coarse.reynolds};
    if (!(error.alpha > budget || error.reynolds > budget) || round == kMaxRefinements) break;
    int na_next = grown(na, error.alpha);
    int nr_next = grown(nr, error.reynolds);
    // keep within kMaxTableNodes, shrinking both directions alike
    const double shrink = std::sqrt(kMaxTableNodes / ((na_next + 1.0) * (nr_next + 1.0)));
    if (shrink < 1.0) {
      na_next = std::max(na, 2 * int(0.5 * na_next * shrink));
      nr_next = std::max(nr, 2 * int(0.5 * nr_next * shrink));
    }
    if (na_next == na && nr_next == nr) break;
    na = na_next;
    nr = nr_next;
  }
  set_grid(na, nr, error.alpha + error.reynolds);
}

void CoefficientTable::lookup(int n, const double* half_angle_tangent, const double* reynolds,
                              double* cd, double* cl, const SlopeArrays* slopes) const {
  constexpr int kChunk = 16;  // the scratch arrays below stay in L1
  // the grid's constants in locals: stores through the output pointers cannot change them
  const double alpha_last = alpha_last_;
  const double reynolds_min = reynolds_min_, reynolds_step_inv = reynolds_step_inv_;
  const double reynolds_last = reynolds_last_;
  const int alpha_top = alpha_count_ - 2, reynolds_top = reynolds_count_ - 2;
  const int stride = reynolds_count_;
  const AeroCoefficients* grid = grid_.data();
  for (int start = 0; start < n; start += kChunk) {
    const int m = std::min(kChunk, n - start);
    const double* tangent = half_angle_tangent + start;
    const double* re = reynolds + start;
    // the cells, as cell() finds them: grid coordinates clamped by selects, a NaN becomes 0
    int corner[kChunk];
    double fa[kChunk], fr[kChunk], sign[kChunk], inside[kChunk], per_rad[kChunk];
    for (int k = 0; k < m; ++k) {
      const double half_tan = clamped_half_tan(std::fabs(tangent[k]));
      const double ta = half_tan * alpha_last;
      double tr = (re[k] - reynolds_min) * reynolds_step_inv;
      inside[k] = ((tr > 0.0) & (tr < reynolds_last)) ? 1.0 : 0.0;
      tr = tr > 0.0 ? tr : 0.0;
      tr = tr < reynolds_last ? tr : reynolds_last;
      const int ia = std::min(int(ta), alpha_top);
      const int ir = std::min(int(tr), reynolds_top);
      corner[k] = ia * stride + ir;
      fa[k] = ta - ia;
      fr[k] = tr - ir;
      sign[k] = std::copysign(1.0, tangent[k]);
      per_rad[k] = nodes_per_rad(half_tan, alpha_last);
    }
    // each cell's four nodes, a node's (c_d, c_l) as one pair: both blended at once, lane by
    // lane in operator()'s and slopes()' order of operations
    for (int k = 0; k < m; ++k) {
      const AeroCoefficients* c00 = grid + corner[k];
      const AeroCoefficients* c10 = c00 + stride;
      const Pair n00 = pair(c00[0]), n01 = pair(c00[1]), n10 = pair(c10[0]), n11 = pair(c10[1]);
      const double a = fa[k], r = fr[k];
      const double w00 = (1.0 - a) * (1.0 - r), w01 = (1.0 - a) * r;
      const double w10 = a * (1.0 - r), w11 = a * r;
      const Pair blend = w00 * n00 + w01 * n01 + w10 * n10 + w11 * n11;
      cd[start + k] = blend[0];
      cl[start + k] = sign[k] * blend[1];
      if (!slopes) continue;
      const double da = per_rad[k];
      const double dr = inside[k] * reynolds_step_inv;
      const Pair along_alpha = (1.0 - r) * (n10 - n00) + r * (n11 - n01);
      const Pair along_reynolds = (1.0 - a) * (n01 - n00) + a * (n11 - n10);
      slopes->cd_per_rad[start + k] = sign[k] * da * along_alpha[0];
      slopes->cl_per_rad[start + k] = da * along_alpha[1];
      slopes->cd_per_reynolds[start + k] = dr * along_reynolds[0];
      slopes->cl_per_reynolds[start + k] = sign[k] * dr * along_reynolds[1];
    }
  }
}

void CoefficientTable::set_grid(int na, int nr, double error_estimate) {
  alpha_count_ = na + 1;
  reynolds_count_ = nr + 1;
  alpha_last_ = na;
  reynolds_min_ = model_.reynolds_min;
  reynolds_step_inv_ = nr / (model_.reynolds_max - model_.reynolds_min);
  reynolds_last_ = nr;
  error_estimate_ = error_estimate;
}

}  // namespace bamboo
