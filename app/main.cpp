// SPDX-License-Identifier: MIT
// The hemosph command: run, check, validate, schema. Exit status: 0 success; 1 a validation row
// failed; 2 bad input (case file, options); 3 the run stopped early (blow-up, step limit); 4 an
// output could not be written (or a checkpoint could not be read); 5 interrupted by SIGINT/SIGTERM
// (checkpoint written: continue with --restart).
#include <CLI/CLI.hpp>
#include <omp.h>

#include <filesystem>
#include <iostream>

#include "app/case/reader.hpp"
#include "app/cells/stretch_experiment.hpp"
#include "app/check.hpp"
#include "app/porous/drug_walk.hpp"
#include "app/run_loop.hpp"
#include "app/scene.hpp"
#include "app/validate.hpp"

#ifndef HEMOSPH_SOURCE_DIR
#define HEMOSPH_SOURCE_DIR "."
#endif

namespace {

constexpr int kValidationFailed = 1, kBadInput = 2, kStopped = 3, kOutputError = 4, kInterrupted = 5;

std::vector<std::string> default_validation_folders() {
  const std::string root = std::filesystem::is_directory("cases/validation") ? "." : HEMOSPH_SOURCE_DIR;
  return {root + "/cases/validation", root + "/cases/cells", root + "/cases/porous"};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hemosph::app;
  CLI::App cli{"hemosph: SPH blood flow at the scale of cells"};
  cli.require_subcommand(1);
  int threads = 0;
  cli.add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);

  std::string case_file, out_dir, restart;
  std::vector<std::string> sets;
  auto* run = cli.add_subcommand("run", "Run a case");
  run->add_option("case", case_file, "Case file (YAML)")->required();
  run->add_option("--out", out_dir, "Output folder (default: runs/<case name>)");
  run->add_option("--set", sets, "Override a key: --set key.path=value (repeatable)")->expected(1)->take_all();
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_option("--restart", restart,
                  "Continue from a checkpoint (DIR/checkpoint.h5 of this case's run; its folder is the default --out)");

  auto* check = cli.add_subcommand("check", "Validate a case and estimate its cost without running it");
  check->add_option("case", case_file, "Case file (YAML)")->required();
  check->add_option("--set", sets, "Override a key: --set key.path=value (repeatable)")->expected(1)->take_all();
  check->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);

  bool full = false;
  std::vector<std::string> folders;
  auto* validate = cli.add_subcommand("validate", "Run the validation cases and print the table");
  validate->add_flag("--full", full, "Full-resolution variants (long); default: the quick variants");
  validate->add_option("--cases", folders, "Folder of validation cases, repeatable (default: cases/validation, cases/cells, cases/porous)");
  validate->add_option("--out", out_dir, "Output folder (default: runs/validate)");
  validate->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);

  auto* schema = cli.add_subcommand("schema", "Print the case-file reference (docs/cases.md)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  if (threads > 0) omp_set_num_threads(threads);

  try {
    if (*schema) {
      std::cout << schema_markdown();
      return 0;
    }
    if (*check) {
      const CaseReader reader(case_file, sets);
      if (reader.has("stretch")) return check_stretch_experiment(reader, std::cout);
      if (reader.has("drug_particles")) return check_drug_walk(reader, std::cout);
      check_case(reader, std::cout);
      return 0;
    }
    if (*validate) {
      const bool ok = validate_folder(folders.empty() ? default_validation_folders() : folders, full,
                                      out_dir.empty() ? "runs/validate" : out_dir, std::cout);
      return ok ? 0 : kValidationFailed;
    }
    const CaseReader reader(case_file, sets);
    if (reader.has("stretch") || reader.has("drug_particles")) {
      const std::string name = reader.optional_text("name").value_or(std::filesystem::path(case_file).stem().string());
      const std::string dir = out_dir.empty() ? "runs/" + name : out_dir;
      const RunOutcome o = reader.has("stretch") ? run_stretch_experiment(reader, dir, std::cout) : run_drug_walk(reader, dir, std::cerr);
      if (!o.completed) {
        std::cerr << "error: " << o.error << "\n";
        return kStopped;
      }
      return !o.metrics.empty() && !o.validation_passed() ? kValidationFailed : 0;
    }
    return with_dimension(reader.dimension(), [&]<int D>() {
      auto scene = build_scene<D>(reader);
      RunOptions opt;
      opt.case_file = case_file;
      opt.out_dir = !out_dir.empty()   ? out_dir
                    : !restart.empty() ? std::filesystem::path(restart).parent_path().string()
                                       : "runs/" + scene->run.name;
      if (opt.out_dir.empty()) opt.out_dir = ".";
      opt.restart = restart;
      opt.handle_signals = true;
      const RunOutcome o = run_scene<D>(*scene, opt);
      if (o.interrupted) return kInterrupted;
      if (o.output_failed) return kOutputError;
      if (!o.completed) return kStopped;
      if (!o.metrics.empty() && !o.validation_passed()) return kValidationFailed;
      return 0;
    });
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kOutputError;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kOutputError;
  }
}
