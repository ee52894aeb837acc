// locoid_order_rules: the table of docs/identification.md ("Which rule when"). For each record
// (the five DaISy records when ../shared/data/daisy is given, and simulated records of known
// order), every order rule identifies a model on the first two thirds of the record and the model
// is scored on the last third (held out: x0 by least squares on it, then simulation; the
// operating point of the training part removed, the default stability step). Also printed: the
// order n with the best held-out fit (every n = 1 .. s - 1 tried) and each rule's wall time
// (the best of three runs, one BLAS thread), so that validation's cost reads as a multiple of the
// default's. Usage: locoid_order_rules [DAISY_DIR]
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/ident/identify.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/io/daisy.hpp"
#include "synthetic/random_system.hpp"

namespace {

using namespace locoid;

struct Record {
  std::string name;
  Experiment data;
  std::string truth;  ///< the true order, or "-" for a real record
};

// The held-out fit of a model identified on the training part (its operating point removed).
double held_out_fit(const IdentifyResult& r, const Experiment& test) {
  Experiment centered = test;
  centered.u.colwise() -= r.operating_point.u_mean;
  centered.y.colwise() -= r.operating_point.y_mean;
  const std::vector<Eigen::VectorXd> x0{initial_state_least_squares(r.model, centered).x0};
  const std::vector<Experiment> held_out{test};
  const double fit =
      metrics::simulation_fit(r.model, held_out, x0, r.operating_point).fit_percent_mean;
  return std::isfinite(fit) ? fit : -std::numeric_limits<double>::infinity();
}

struct Timed {
  IdentifyResult result;
  double seconds = std::numeric_limits<double>::infinity();
};

Timed identify_timed(const std::vector<Experiment>& train, const IdentifyOptions& options) {
  Timed best;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    IdentifyResult r = identify(train, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds < best.seconds) best = {std::move(r), seconds};
  }
  return best;
}

void print_row(const Record& record) {
  const Eigen::Index N = record.data.samples(), train_samples = 2 * N / 3;
  const std::vector<Experiment> train{
      {record.data.u.leftCols(train_samples), record.data.y.leftCols(train_samples)}};
  const Experiment test{record.data.u.rightCols(N - train_samples),
                        record.data.y.rightCols(N - train_samples)};
  IdentifyOptions options;
  options.remove_operating_point = true;
  std::string cells;
  double default_seconds = 0;
  Eigen::Index s = 0;
  for (const OrderRule rule :
       {OrderRule::kNoiseFloor, OrderRule::kLargestGap, OrderRule::kValidation}) {
    options.order_rule = rule;
    const Timed t = identify_timed(train, options);
    if (rule == OrderRule::kNoiseFloor) {
      default_seconds = t.seconds;
      s = t.result.block_rows;
    }
    char cell[96];
    std::snprintf(cell,
                  sizeof cell,
                  " %ld: %.1f |",
                  static_cast<long>(t.result.order),
                  held_out_fit(t.result, test));
    cells += cell;
    if (rule == OrderRule::kValidation) {
      std::snprintf(cell, sizeof cell, " %.1fx |", t.seconds / default_seconds);
      cells += cell;
    }
  }
  IdentifyOptions fixed = options;
  fixed.block_rows = s;
  Eigen::Index best_n = 1;
  double best_fit = -std::numeric_limits<double>::infinity();
  for (Eigen::Index n = 1; n < s; ++n) {
    fixed.order = n;
    const double fit = held_out_fit(identify(train, fixed), test);
    if (fit > best_fit) {
      best_fit = fit;
      best_n = n;
    }
  }
  std::printf("| %s | %ld | %s | %ld |%s %ld: %.1f |\n",
              record.name.c_str(),
              static_cast<long>(N),
              record.truth.c_str(),
              static_cast<long>(s),
              cells.c_str(),
              static_cast<long>(best_n),
              best_fit);
  std::fflush(stdout);
}

std::vector<Record> daisy_records(const std::filesystem::path& dir) {
  struct Columns {
    const char* file;
    Eigen::Index first_input, inputs, first_output, outputs;
  };
  const Columns columns[] = {{"CD_player_arm.dat", 0, 2, 2, 2},
                             {"powerplant.dat", 1, 5, 6, 3},
                             {"ballbeam.dat", 0, 1, 1, 1},
                             {"dryer.dat", 0, 1, 1, 1},
                             {"exchanger.dat", 1, 1, 2, 1}};
  std::vector<Record> out;
  for (const Columns& c : columns) {
    if (!std::filesystem::exists(dir / c.file)) continue;
    const Eigen::MatrixXd table = io::read_numeric_table(dir / c.file);
    out.push_back({c.file,
                   {table.middleCols(c.first_input, c.inputs).transpose(),
                    table.middleCols(c.first_output, c.outputs).transpose()},
                   "-"});
  }
  return out;
}

// Single records of known order: (n, m, p, samples, SNR dB).
std::vector<Record> simulated_records() {
  struct Spec {
    Eigen::Index n, m, p, samples;
    double snr_db;
  };
  const Spec specs[] = {{2, 1, 1, 600, 20},
                        {4, 1, 1, 1000, 20},
                        {6, 2, 2, 2000, 10},
                        {8, 2, 3, 3000, 30},
                        {4, 3, 2, 300, 10}};
  std::vector<Record> out;
  std::uint64_t seed = 280;
  for (const Spec& s : specs) {
    synthetic::SystemSpec system;
    system.n = s.n;
    system.m = s.m;
    system.p = s.p;
    synthetic::ExperimentSpec spec;
    spec.experiments = 1;
    spec.samples_min = spec.samples_max = s.samples;
    spec.snr_db = s.snr_db;
    const synthetic::SyntheticData d = synthetic::random_problem(seed++, system, spec);
    char name[96];
    std::snprintf(name,
                  sizeof name,
                  "simulated m %ld, p %ld, %.0f dB",
                  static_cast<long>(s.m),
                  static_cast<long>(s.p),
                  s.snr_db);
    out.push_back({name, d.experiments.front(), std::to_string(s.n)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::printf(
      "| record | N | true n | s | noise-floor n: fit | largest-gap n: fit | validation n: fit | "
      "validation time / noise-floor's | best n: fit |\n|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Record> records;
  if (argc > 1) records = daisy_records(argv[1]);
  for (Record& r : simulated_records()) records.push_back(std::move(r));
  for (const Record& r : records) print_row(r);
  return 0;
}
