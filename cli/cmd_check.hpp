// `tsep check FILE [--query ...] [--json] ...`: separability queries on an assembly (CONTRACT.md
// section 3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace tsep::cli {

struct CheckCommandOptions {
  std::string file;
  std::string query = "disassemble";  // CONTRACT.md: the default query
  bool json = false;
  double tolerance = -1.0;  // < 0: the file's own
  double time_limit = 0.0;  // 0: none
  int64_t max_cells = 0;    // 0: none
  double max_memory = 0.0;  // MB of resident memory; 0: none
  std::string target;
  bool has_target = false;  // --target "" names a part too (and fails): "given" is kept apart
  std::vector<std::string> fixed;
  std::vector<std::string> before;
  std::string plan_out;
  std::string svg;
  bool min_hands = false;
  bool no_reduction = false;
  std::string order = "depth_first";        // sequence search: expansion order (docs/sequence.md)
  std::string dnode_reduction = "auto";     // auto, none, triples
  bool no_decouple = false;                 // one search over all parts
  bool no_grid_search = false;              // 3D integer boxes: the exact search only
  int32_t max_groups = 0;                   // moving groups per plan step; 0: no bound
  double max_overlap = -1.0;                // overlap: the bound; < 0: the default
  std::vector<std::string> pair_tolerance;  // "A:B=T": the pair's own contact tolerance
  std::vector<std::string> no_overlap;      // "A:B": the overlap query keeps it within tolerance
  std::vector<std::string> clearance;       // "A:B=C": the pair must keep clearance C
  // BurrTools puzzles: the problem and its stored solution to read (docs/puzzles.md). "Given" is
  // kept apart: either option with any other kind of file is a usage error.
  int32_t problem = 0;
  int32_t solution = 0;
  bool has_problem = false;
  bool has_solution = false;
  // STEP and BREP files (docs/step.md): tessellation, parts, exploded output.
  double deflection = 0.0;  // mm; 0: derived from the model size
  bool has_deflection = false;
  bool rigid_subassemblies = false;
  std::string explode;  // write the exploded STEP file here
};

// Registers the subcommand on app; the parsed values land in options.
CLI::App* setup_check(CLI::App& app, CheckCommandOptions& options);

// Runs the query and prints the answer; returns the exit code (exit_codes.hpp).
int run_check(const CheckCommandOptions& options);

}  // namespace tsep::cli
