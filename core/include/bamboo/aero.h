// Aerodynamic coefficients c(alpha, Re) = (c_d, c_l) (paper 4.1, 5.1).
//
// Two models share one interface:
//  - "revolving-plate": the shipped default, from published revolving/flapping flat-plate
//    measurements (see data/aero/README.md and data/aero/default.aero.json for the sources):
//      c_l = cl_max sin(2 alpha),   c_d = cd_normal sin^2(alpha) + friction / sqrt(Re)
//    with cd_normal = 2 cl_max the pressure force is normal to the plate:
//      c_d - friction / sqrt(Re) = c_l tan(alpha).
//  - "rbf": the paper's Gaussian RBF, phi(r) = exp(-r^2), with ghost centres at -alpha that
//    make c_d even and c_l odd, and the weighted distance
//      r_k^2 = (alpha_weight_per_rad (alpha - alpha_k))^2 + (reynolds_weight (Re - Re_k))^2,
//      c_d = sum_k cd_weight_k (phi(r_k) + phi(r_k')),  c_l = sum_k cl_weight_k (phi(r_k) -
//      phi(r_k'))
//    where r_k' is the distance to the ghost centre (-alpha_k, Re_k); optionally the RBF is a
//    correction added to a revolving-plate prior (rbf_on_plate; c_d kept >= 0).
// Both are defined for alpha in [-pi/2, pi/2] (the simulator's signed angle of attack); any
// other angle is folded by half turns (a flat plate looks the same after turning by pi), and
// Re is clamped to [reynolds_min, reynolds_max], so Re -> 0 at rest stays finite.
// The simulator reads a CoefficientTable built once from either model.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bamboo/design.h"

namespace bamboo {

constexpr int kMaxRbfCenters = 256;
/// Max |table - evaluate| of c_d and of c_l over the valid range, for any model whose table
/// fits in kMaxTableNodes (the default needs about 40 000 nodes).
constexpr double kCoefficientTableTol = 1e-3;
constexpr int kMaxTableNodes = 1 << 20;

struct AeroCoefficients {
  double cd = 0.0;
  double cl = 0.0;
};

/// Parameters of the revolving flat-plate model.
struct RevolvingPlateModel {
  double cl_max = 1.7;      // peak lift coefficient, at 45 degrees
  double cd_normal = 3.4;   // pressure drag at 90 degrees; = 2 cl_max keeps the force normal
  double friction = 2.656;  // Blasius skin friction of both faces: c_f = friction / sqrt(Re)
};

/// One RBF centre k (paper 5.1, 5.3): its position (alpha_k, Re_k) and its weights. Its ghost
/// at (-alpha_k, Re_k) carries +cd_weight and -cl_weight implicitly; do not add it yourself.
struct RbfCenter {
  double alpha_rad = 0.0;  // in [-pi/2, pi/2]
  double reynolds = 0.0;   // > 0
  double cd_weight = 0.0;
  double cl_weight = 0.0;
};

/// The paper's RBF model: at most kMaxRbfCenters centres and the distance weights of 5.1.
struct RbfModel {
  std::vector<RbfCenter> centers;
  double alpha_weight_per_rad = 2.0;  // distance weights of paper 5.1
  double reynolds_weight = 1.0e-4;
};

/// A coefficient model as read from a *.aero.json file.
struct AeroModel {
  enum class Kind { RevolvingPlate, Rbf };
  Kind kind = Kind::RevolvingPlate;
  RevolvingPlateModel plate;
  RbfModel rbf;
  /// rbf only: when true the RBF is a correction on top of the revolving plate `plate` (the
  /// prior), c_d = max(0, plate c_d + RBF c_d), c_l = plate c_l + RBF c_l; the file's optional
  /// "prior" field. False (older files): the RBF alone.
  bool rbf_on_plate = false;
  std::string name = "revolving flat plate (default)";
  std::string source;           // citation or provenance text
  double reynolds_min = 1.0e3;  // range the model is valid for; inputs are clamped to it
  double reynolds_max = 3.0e4;
};

/// The shipped default (the same numbers as data/aero/default.aero.json).
AeroModel default_aero_model();

/// Direct evaluation of the model at angle of attack alpha (rad, any sign) and Reynolds number.
/// A NaN alpha gives NaN coefficients; Re is clamped (a NaN Re counts as reynolds_min).
AeroCoefficients evaluate(const AeroModel& model, double alpha_rad, double reynolds);

/// The angle folded by half turns into [-pi/2, pi/2]; angles already there are unchanged.
double fold_alpha_rad(double alpha_rad);

/// Precomputed grid over |alpha| in [0, pi/2] (c_d even, c_l odd give the other half exactly)
/// and Re uniform over the clamp range, with bilinear lookup. Its angle nodes are uniform in
/// tan(|alpha| / 2) over [0, 1] (cells of 1.15 degrees at alpha 0 shrinking to 0.57 at 90 for
/// 100 intervals): that is the coordinate the simulator's flow gives with one division, from
/// the element's normal and tangential speeds, tan(alpha / 2) = -v_n / (|v| + v_t), so its inner
/// loop needs no arctangent (docs/model.md, "What a flight costs"). No allocation, finite for
/// any input (NaN counts as alpha 0 or Re_min). The grid is refined at construction until its
/// estimated error is a quarter of kCoefficientTableTol; the test checks the bound against
/// `evaluate`.
class CoefficientTable {
 public:
  explicit CoefficientTable(const AeroModel& model);
  /// A table on a fixed grid of alpha_intervals x reynolds_intervals (each at least 2, even;
  /// no refinement), so that nearby models get the same grid: the fit's cost then changes
  /// smoothly with the coefficients instead of jumping where the adaptive grid would change.
  CoefficientTable(const AeroModel& model, int alpha_intervals, int reynolds_intervals);
  AeroCoefficients operator()(double alpha_rad, double reynolds) const;
  /// The value and the slopes of the bilinear cell it comes from: d/d alpha (per rad) and
  /// d/d Re (zero outside the clamp range), for the wake's first-order response.
  struct Slopes {
    AeroCoefficients value, per_rad, per_reynolds;
  };
  Slopes slopes(double alpha_rad, double reynolds) const;
  /// Where `lookup` writes the slopes, one array of n each.
  struct SlopeArrays {
    double *cd_per_rad, *cl_per_rad, *cd_per_reynolds, *cl_per_reynolds;
  };
  /// operator() (and slopes() when `slopes` is given) at n points at once, each given by
  /// tan(alpha / 2) in [-1, 1] (|alpha| <= pi/2; beyond, the 90 degree end) instead of alpha:
  /// the same numbers, without branches. The cells found for all points in a pass the
  /// compiler vectorises, then each cell's (c_d, c_l) blended as one two-lane pair. The
  /// simulator's element batches.
  void lookup(int n, const double* half_angle_tangent, const double* reynolds, double* cd,
              double* cl, const SlopeArrays* slopes = nullptr) const;
  const AeroModel& model() const { return model_; }
  int alpha_count() const { return alpha_count_; }           // nodes over [0, pi/2], see above
  int reynolds_count() const { return reynolds_count_; }     // nodes over the clamp range
  double error_estimate() const { return error_estimate_; }  // of c_d and c_l, from the build

 private:
  void set_grid(int na, int nr, double error_estimate);  // lookup constants for na x nr intervals
  // the grid cell (alpha, Re) falls in: its lower corner, the shares across it, sign(alpha),
  // and the grid's angle nodes per radian there (d/d|alpha| of the grid coordinate)
  struct Cell {
    const AeroCoefficients* c00;
    double fa, fr, sign, nodes_per_rad;
    bool reynolds_inside;
  };
  Cell cell(double alpha_rad, double reynolds) const;
  // |tan(alpha / 2)| clamped to the grid's [0, 1] (a NaN becomes 0), and the grid's angle nodes
  // per radian at it: d(alpha_last * t) / d alpha = alpha_last (1 + t^2) / 2; shared by cell()
  // and the batch lookup so both find the same cells
  static double clamped_half_tan(double t) { return t > 0.0 ? (t < 1.0 ? t : 1.0) : 0.0; }
  static double nodes_per_rad(double half_tan, double alpha_last) {
    return alpha_last * (0.5 * (1.0 + half_tan * half_tan));
  }

  AeroModel model_;
  int alpha_count_ = 0;
  int reynolds_count_ = 0;
  double alpha_last_ = 0.0;  // alpha_count_ - 1, also the nodes per unit of tan(alpha / 2)
  double reynolds_min_ = 0.0;
  double reynolds_step_inv_ = 0.0;  // nodes per unit Re
  double reynolds_last_ = 0.0;      // reynolds_count_ - 1
  double error_estimate_ = 0.0;
  std::vector<AeroCoefficients> grid_;  // alpha-major: grid_[ia * reynolds_count_ + ir]
};

inline CoefficientTable::Cell CoefficientTable::cell(double alpha_rad, double reynolds) const {
  // half turns are rare (the simulator passes [-pi/2, pi/2]): the branch predicts well
  if (!(std::fabs(alpha_rad) <= 0.5 * kPi)) alpha_rad = fold_alpha_rad(alpha_rad);
  // grid coordinates, clamped without branches (maxsd/minsd); a NaN becomes 0
  const double half_tan = clamped_half_tan(std::tan(0.5 * std::fabs(alpha_rad)));
  const double ta = half_tan * alpha_last_;
  double tr = (reynolds - reynolds_min_) * reynolds_step_inv_;
  const bool reynolds_inside = tr > 0.0 && tr < reynolds_last_;
  tr = tr > 0.0 ? tr : 0.0;
  tr = tr < reynolds_last_ ? tr : reynolds_last_;
  // the cell below; the top node uses the last cell with weight 1
  const int ia = std::min(int(ta), alpha_count_ - 2);
  const int ir = std::min(int(tr), reynolds_count_ - 2);
  return Cell{&grid_[std::size_t(ia) * reynolds_count_ + ir],
              ta - ia,
              tr - ir,
              std::copysign(1.0, alpha_rad),
              nodes_per_rad(half_tan, alpha_last_),
              reynolds_inside};
}

inline AeroCoefficients CoefficientTable::operator()(double alpha_rad, double reynolds) const {
  const Cell k = cell(alpha_rad, reynolds);
  const AeroCoefficients* c00 = k.c00;
  const AeroCoefficients* c10 = c00 + reynolds_count_;
  const double w00 = (1.0 - k.fa) * (1.0 - k.fr), w01 = (1.0 - k.fa) * k.fr;
  const double w10 = k.fa * (1.0 - k.fr), w11 = k.fa * k.fr;
  AeroCoefficients c;
  c.cd = w00 * c00[0].cd + w01 * c00[1].cd + w10 * c10[0].cd + w11 * c10[1].cd;
  c.cl = k.sign * (w00 * c00[0].cl + w01 * c00[1].cl + w10 * c10[0].cl + w11 * c10[1].cl);
  return c;
}

inline CoefficientTable::Slopes CoefficientTable::slopes(double alpha_rad, double reynolds) const {
  const Cell k = cell(alpha_rad, reynolds);
  const AeroCoefficients* c00 = k.c00;
  const AeroCoefficients* c10 = c00 + reynolds_count_;
  Slopes s;
  s.value = (*this)(alpha_rad, reynolds);
  // c_d is even in alpha and c_l odd: d|alpha|/d alpha = sign, and c_l carries the sign too
  const double da = k.nodes_per_rad;
  s.per_rad.cd =
      k.sign * da * ((1.0 - k.fr) * (c10[0].cd - c00[0].cd) + k.fr * (c10[1].cd - c00[1].cd));
  s.per_rad.cl = da * ((1.0 - k.fr) * (c10[0].cl - c00[0].cl) + k.fr * (c10[1].cl - c00[1].cl));
  const double dr = k.reynolds_inside ? reynolds_step_inv_ : 0.0;
  s.per_reynolds.cd =
      dr * ((1.0 - k.fa) * (c00[1].cd - c00[0].cd) + k.fa * (c10[1].cd - c10[0].cd));
  s.per_reynolds.cl =
      k.sign * dr * ((1.0 - k.fa) * (c00[1].cl - c00[0].cl) + k.fa * (c10[1].cl - c10[0].cl));
  return s;
}

}  // namespace bamboo
