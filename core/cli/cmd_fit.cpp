// `bamboo fit FLIGHTS -o OUT.aero.json [--centers K]` (paper 5.3): fits the RBF coefficients to
// the training flights of a *.flights.json or CSV file and writes them as a *.aero.json file.
// On stdout: the misfit of every flight (eq. 8) under the comparison model (--aero F, default
// the shipped one) and under the fit, held-out flights apart, and the misfit after each centre.
// A progress line goes to stderr; Ctrl-C stops the fit and writes the best model so far.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "bamboo/io.h"
#include "command.h"
#include "inputs.h"
#include "json_out.h"
#include "output_file.h"

namespace bamboo::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;  // set by Ctrl-C, read by the progress sink
void on_interrupt(int) { g_interrupted = 1; }

class StderrProgress final : public ProgressSink {
 public:
  bool report(const Progress& p) override {
    const auto now = std::chrono::steady_clock::now();
    const bool new_stage = p.stage != stage_;
    if (new_stage || now - last_ > std::chrono::milliseconds(tty_ ? 100 : 5000)) {
      if (new_stage && !stage_.empty() && tty_) std::fputc('\n', stderr);
      std::fprintf(stderr, "%sfit: %s  evaluation %d  misfit %.6g  %3.0f%%%s", tty_ ? "\r" : "",
                   p.stage.c_str(), p.evaluations, p.cost, 100.0 * p.fraction, tty_ ? "  " : "\n");
      std::fflush(stderr);
      stage_ = p.stage;
      last_ = now;
    }
    return g_interrupted == 0;
  }
  ~StderrProgress() override {
    if (tty_ && !stage_.empty()) std::fputc('\n', stderr);
  }

 private:
  bool tty_ = isatty(2) != 0;
  std::string stage_;
  std::chrono::steady_clock::time_point last_;
};

Json misfit_table(const RoleComparison& role) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < role.flights.size(); ++i) {
    Json row;
    row["name"] = role.flights[i].name;
    row["before"] = role.before[i].misfit;
    row["after"] = role.after[i].misfit;
    if (role.flights[i].uncertainty.given) row["noise_level"] = role.after[i].noise_level;
    rows.push_back(row);
  }
  return rows;
}

int run(const Args& args) {
  args.allow_only(
      {"centers", "aero", "threads", "prior", "from-zero", "allow-outside-paths", "no-inflow"});
  const std::string path = args.input("FLIGHTS");
  const std::string out_path = output_path(args);
  if (out_path.empty()) throw InputError("-o: missing (the *.aero.json file to write)");
  FitOptions options;
  options.centers = integer_within(args, "centers", options.centers, 1, 64);
  options.threads = integer_within(args, "threads", 0, 0, 256);
  options.correct_prior = !args.has("from-zero");
  options.replay.inflow = !args.has("no-inflow");  // the paper's still air in every replay
  if (args.has("prior")) {
    if (!options.correct_prior) throw InputError("--prior: not with --from-zero");
    // load_aero reads --aero; the prior is read the same way, errors naming its file
    options.prior = load_aero(Args({}, {{"aero", args.text("prior")}}));
    if (options.prior.kind != AeroModel::Kind::RevolvingPlate) {
      throw InputError(args.text("prior") + ": model: the prior must be \"revolving-plate\"");
    }
  }
  const AeroModel before_model = load_aero(args);
  const FlightSet set = read_flights_file(path, args.has("allow-outside-paths"));
  const FitProvenance provenance{"by `bamboo fit`", set.name.empty() ? path : set.name, path, path};

  std::signal(SIGINT, on_interrupt);
  const auto start = std::chrono::steady_clock::now();
  FitReport report;
  {
    StderrProgress progress;
    report = fit_report(set, options, before_model, provenance, progress);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::signal(SIGINT, SIG_DFL);
  const FitResult& result = report.result;
  const AeroModel& model = result.model;
  write_file_atomically(out_path, write_aero_json(model) + '\n');

  Json out;
  out["flights_file"] = path;
  out["synthetic"] = set.synthetic;
  out["output"] = out_path;
  out["centers"] = model.rbf.centers.size();
  out["evaluations"] = result.evaluations;
  out["cancelled"] = result.cancelled;
  out["seconds"] = seconds;
  out["before_model"] = before_model.name;
  Json convergence = Json::array();
  for (const FitStage& s : result.stages) {
    Json row;
    row["centers"] = s.centers;
    row["training_misfit"] = s.training_misfit;
    row["validation_misfit"] =
        s.validation_misfit >= 0.0 ? Json(s.validation_misfit) : Json(nullptr);
    row["evaluations"] = s.evaluations;
    convergence.push_back(row);
  }
  out["convergence"] = convergence;
  Json totals;
  for (const RoleComparison& role : report.roles) {
    const std::string name = role_name(role.role);
    out[name] = misfit_table(role);
    totals[name + "_before"] = role.total_before;
    totals[name + "_after"] = role.total_after;
  }
  out["total"] = totals;
  std::cout << to_text(out) << '\n';
  return 0;
}

const Registration kFit{{"fit",
                         "fit FLIGHTS -o OUT.aero.json [--centers 8] [--aero F] [--prior F | "
                         "--from-zero] [--threads N] "
                         "[--allow-outside-paths] [--no-inflow]",
                         "Fits the aerodynamic coefficients (paper 5.3: greedy RBF centres, "
                         "COBYLA) to the training flights "
                         "of a *.flights.json or .csv file, as a correction on a revolving-plate "
                         "prior (--prior F, default: "
                         "the shipped model) or from zero as the paper does (--from-zero); prints "
                         "each flight's misfit under "
                         "--aero F (default: the shipped model) and under the fit. Design paths in "
                         "FLIGHTS are relative to its folder and must stay "
                         "inside it unless --allow-outside-paths. --no-inflow replays in the "
                         "paper's still air (no wake). "
                         "Ctrl-C writes the best fit so far.",
                         {"from-zero", "allow-outside-paths", "no-inflow"},
                         run}};

}  // namespace
}  // namespace bamboo::cli
