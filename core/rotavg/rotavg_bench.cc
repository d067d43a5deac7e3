// Rotation averaging on synthetic view graphs: ours (Chatterjee-Govindu L1 +
// IRLS-GM) against chordal L2, a Ceres robust solve and the least-squares
// optimum on the inlier edges alone (the noise floor), on the same graphs in
// one run. Prints a markdown table (scripts/bench/rotavg.sh,
// docs/benchmarks.md "Rotation averaging").
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/timing.h"
#include "core/rotavg/rotation_averaging.h"
#include "core/rotavg/rotation_averaging_baselines.h"

namespace {

using ego::RelativeRotation;
using ego::RotationErrorStats;
using ego::SO3d;

void PrintRow(int cameras, size_t edges, double outliers, const char* method,
              const RotationErrorStats& errors, double time_s, const std::string& note) {
  std::printf("| %d | %zu | %.0f%% | %s | %.3f | %.3f | %.3f | %.1f | %s |\n", cameras, edges,
              100.0 * outliers, method, errors.median_deg, errors.mean_deg, errors.max_deg,
              1e3 * time_s, note.c_str());
}

int Fail(const ego::Status& status) {
  std::fprintf(stderr, "rotavg_bench: %s\n", status.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Rotation averaging on synthetic view graphs: ours vs chordal L2 vs Ceres (Cauchy)");
  std::vector<int> sizes = {100, 500, 2000};
  std::vector<double> outlier_fractions = {0.0, 0.1, 0.3};
  double noise_deg = 2.0;
  unsigned seed = 1;
  app.add_option("--sizes", sizes, "Numbers of cameras")->check(CLI::PositiveNumber);
  app.add_option("--outliers", outlier_fractions, "Fractions of edges replaced by random rotations")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--noise", noise_deg, "RMS noise angle of the edges [deg]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "Seed of the view graphs");
  ego::RotationAveragingOptions ours_options;
  app.add_option("--max-l1-iterations", ours_options.max_l1_iterations, "Ours: L1 steps at most");
  app.add_option("--max-irls-iterations", ours_options.max_irls_iterations,
                 "Ours: IRLS steps at most");
  CLI11_PARSE(app, argc, argv);

  std::printf(
      "| cameras | edges | outliers | method | median deg | mean deg | max deg | time ms | notes "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int cameras : sizes) {
    for (double fraction : outlier_fractions) {
      ego::SyntheticViewGraphOptions graph_options;
      graph_options.num_cameras = cameras;
      graph_options.noise_deg = noise_deg;
      graph_options.outlier_fraction = fraction;
      graph_options.seed = seed;
      ego::StatusOr<ego::SyntheticViewGraph> graph = ego::MakeSyntheticViewGraph(graph_options);
      if (!graph.ok()) return Fail(graph.status());
      const std::vector<RelativeRotation>& edges = graph->edges;
      const std::vector<SO3d>& truth = graph->cam_from_world;

      // Ours, from no guess (the spanning tree inside).
      ego::StatusOr<ego::RotationAveragingResult> ours =
          ego::AverageRotations(edges, {}, ours_options);
      if (!ours.ok()) return Fail(ours.status());
      char note[128];
      std::snprintf(note, sizeof(note), "L1 %d + IRLS %d it, %d re-seated, %d edges flagged%s",
                    ours->summary.l1_iterations, ours->summary.irls_iterations,
                    ours->summary.reseated_cameras, ours->summary.outlier_edges,
                    ours->summary.converged ? "" : ", not converged");
      PrintRow(cameras, edges.size(), fraction, "ours (L1 + IRLS-GM)",
               ego::AlignedRotationErrors(ours->cam_from_world, truth), ours->summary.time_s, note);

      auto start = std::chrono::steady_clock::now();
      ego::StatusOr<std::vector<SO3d>> chordal = ego::ChordalL2Rotations(edges, cameras, 0);
      const double chordal_s = ego::SecondsSince(start);
      if (!chordal.ok()) return Fail(chordal.status());
      PrintRow(cameras, edges.size(), fraction, "chordal L2",
               ego::AlignedRotationErrors(*chordal, truth), chordal_s, "");

      // Ceres from the same start as ours (the spanning tree), time included.
      start = std::chrono::steady_clock::now();
      ego::StatusOr<std::vector<SO3d>> tree = ego::SpanningTreeRotations(edges, cameras, 0);
      if (!tree.ok()) return Fail(tree.status());
      ego::StatusOr<ego::CeresRotationAveragingResult> ceres =
          ego::CeresRobustRotations(edges, *tree, ego::CeresRotationAveragingOptions());
      const double ceres_s = ego::SecondsSince(start);
      if (!ceres.ok()) return Fail(ceres.status());
      std::snprintf(note, sizeof(note), "%d it%s", ceres->iterations,
                    ceres->converged ? "" : ", not converged");
      PrintRow(cameras, edges.size(), fraction, "Ceres, Cauchy 5 deg",
               ego::AlignedRotationErrors(ceres->cam_from_world, truth), ceres_s, note);

      // The floor: least squares on the inlier edges only (the outliers known).
      if (fraction > 0.0) {
        std::vector<RelativeRotation> inliers;
        for (size_t e = 0; e < edges.size(); ++e) {
          if (!graph->is_outlier[e]) inliers.push_back(edges[e]);
        }
        ego::RotationAveragingOptions l2;
        l2.loss = ego::RotationLoss::kL2;
        ego::StatusOr<ego::RotationAveragingResult> oracle = ego::AverageRotations(inliers, {}, l2);
        if (oracle.ok()) {
          PrintRow(cameras, inliers.size(), 0.0, "floor: L2 on the inliers only",
                   ego::AlignedRotationErrors(oracle->cam_from_world, truth),
                   oracle->summary.time_s, "outliers removed by hand");
        } else {
          std::printf("| %d | %zu | - | floor | %s |\n", cameras, inliers.size(),
                      oracle.status().message().c_str());
        }
      }
    }
  }
  return 0;
}
