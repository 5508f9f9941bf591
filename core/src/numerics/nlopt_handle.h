// An owned nlopt_opt whose callbacks are C++ functions. NLopt is C: an exception must never
// unwind through it. Every callback runs inside a guard that catches, records the first
// exception, asks NLopt to stop (nlopt_force_stop) and returns a harmless value; optimize()
// rethrows it once NLopt has returned, so the caller sees the error and no frame is skipped.
#pragma once

#include <nlopt.h>

#include <cmath>
#include <deque>
#include <exception>
#include <functional>
#include <utility>
#include <vector>

namespace bamboo {

class NloptHandle {
 public:
  using Objective = std::function<double(const double* x)>;
  using Constraints = std::function<void(double* result, const double* x)>;

  NloptHandle(nlopt_algorithm algorithm, unsigned dimension)
      : opt_(nlopt_create(algorithm, dimension)) {}
  ~NloptHandle() { nlopt_destroy(opt_); }
  NloptHandle(const NloptHandle&) = delete;
  NloptHandle& operator=(const NloptHandle&) = delete;

  nlopt_opt get() const { return opt_; }

  void set_min_objective(Objective f) {
    objective_ = std::move(f);
    nlopt_set_min_objective(opt_, &NloptHandle::objective_trampoline, this);
  }

  /// m equality constraints c_i(x) = 0 within tol[i].
  void add_equality_constraints(unsigned m, Constraints c, const double* tol) {
    constraints_.push_back({this, std::move(c)});  // a deque: the slot's address stays put
    nlopt_add_equality_mconstraint(opt_, m, &NloptHandle::constraint_trampoline,
                                   &constraints_.back(), tol);
  }

  void set_bounds(const std::vector<double>& lower, const std::vector<double>& upper) {
    nlopt_set_lower_bounds(opt_, lower.data());
    nlopt_set_upper_bounds(opt_, upper.data());
  }

  /// Asks a running optimisation to return (a cancel from a progress report).
  void stop() { nlopt_force_stop(opt_); }

  /// Runs from x (replaced by NLopt's final point); rethrows a callback's exception.
  nlopt_result optimize(std::vector<double>& x, double* final_cost) {
    double f = HUGE_VAL;
    const nlopt_result r = nlopt_optimize(opt_, x.data(), &f);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    if (final_cost) *final_cost = f;
    return r;
  }

 private:
  struct ConstraintSlot {
    NloptHandle* owner;
    Constraints f;
  };

  // the guard: record the first exception and stop NLopt instead of unwinding through it
  template <typename Work>
  void guard(Work&& work) {
    try {
      work();
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      nlopt_force_stop(opt_);
    }
  }

  static double objective_trampoline(unsigned, const double* x, double*, void* data) {
    auto& self = *static_cast<NloptHandle*>(data);
    double cost = HUGE_VAL;
    self.guard([&] { cost = self.objective_(x); });
    return cost;
  }

  static void constraint_trampoline(unsigned m, double* result, unsigned, const double* x, double*,
                                    void* data) {
    auto& slot = *static_cast<ConstraintSlot*>(data);
    for (unsigned i = 0; i < m; ++i) result[i] = 0.0;
    slot.owner->guard([&] { slot.f(result, x); });
  }

  nlopt_opt opt_;
  Objective objective_;
  std::deque<ConstraintSlot> constraints_;
  std::exception_ptr error_;
};

}  // namespace bamboo
