// SPDX-License-Identifier: MIT
// The hemosph command: run, check, validate, schema. Exit status (app/errors.hpp): 0 success; 1 a
// validation row failed; 2 bad input (case file, options, a referenced file); 3 the run stopped
// early (blow-up, step limit); 4 an output could not be written (or a checkpoint read); 5
// interrupted by SIGINT/SIGTERM (checkpoint written: continue with --restart); 6 an internal error.
#include <omp.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/build_info.hpp"
#include "app/case/reader.hpp"
#include "app/case/schema.hpp"
#include "app/errors.hpp"
#include "app/experiment.hpp"
#include "app/output/hdf5_errors.hpp"
#include "app/output/output_folder.hpp"
#include "app/ranks/rank_group.hpp"
#include "app/validate.hpp"

#ifndef HEMOSPH_SOURCE_DIR
#define HEMOSPH_SOURCE_DIR "."
#endif

namespace {

using namespace hemosph::app;

// What the command line asked for.
struct Command {
  CLI::App* run = nullptr;
  CLI::App* check = nullptr;
  CLI::App* validate = nullptr;
  CLI::App* schema = nullptr;
  int threads = 0;
  std::string case_file, out_dir, restart, schema_key;
  std::vector<std::string> sets, folders;
  std::vector<int> ranks;
  bool full = false, overwrite = false, verbose = false;
};

void add_case_options(CLI::App* sub, Command& c) {
  sub->add_option("case", c.case_file, "Case file (YAML)")->required();
  sub->add_option("--set", c.sets, "Override a key: --set key.path=value (repeatable)")->expected(1)->take_all();
  sub->add_option("--threads", c.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  sub->add_flag("--verbose", c.verbose, "Print the HDF5 library's own error stack with an output error");
}

void define_cli(CLI::App& cli, Command& c) {
  cli.require_subcommand(1);
  const BuildInfo& b = build_info();
  cli.set_version_flag("--version",
                       fmt::format("hemosph {} (commit {}, {}; {})", b.version, b.commit, b.commit_date, b.compiler));
  cli.add_option("--threads", c.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  cli.add_flag("--verbose", c.verbose, "Print the HDF5 library's own error stack with an output error");
  c.run = cli.add_subcommand("run", "Run a case");
  add_case_options(c.run, c);
  c.run->add_option("--out", c.out_dir, "Output folder (default: runs/<case name>)");
  c.run->add_option(
      "--restart", c.restart,
      "Continue from a checkpoint (DIR/checkpoint.h5 of this case's run; its folder is the default --out)");
  c.run
      ->add_flag("--overwrite", c.overwrite,
                 "Replace the earlier run in the output folder (its output files are removed)")
      ->excludes("--restart");
  c.check = cli.add_subcommand("check", "Validate a case and estimate its cost without running it");
  add_case_options(c.check, c);
  c.check
      ->add_option("--ranks", c.ranks,
                   "Also plan a domain decomposition for these rank counts (comma-separated): particles and halo "
                   "per rank, estimated time")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  c.validate = cli.add_subcommand("validate", "Run the validation cases and print the table");
  c.validate->add_flag("--full", c.full, "Full-resolution variants (long); default: the quick variants");
  c.validate->add_option(
      "--cases", c.folders,
      "Folder of validation cases, repeatable (default: cases/validation, cases/cells, cases/porous)");
  c.validate->add_option("--out", c.out_dir, "Output folder (default: runs/validate)");
  c.validate->add_flag("--overwrite", c.overwrite, "Replace the earlier validation in the output folder");
  c.validate->add_option("--threads", c.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  c.schema = cli.add_subcommand("schema", "Print the case-file reference (docs/cases.md), or one key's entry");
  c.schema->add_option("key", c.schema_key, "A key such as fluid.dynamic_viscosity or walls[].side");
}

std::vector<std::string> default_validation_folders() {
  const std::string root = std::filesystem::is_directory("cases/validation") ? "." : HEMOSPH_SOURCE_DIR;
  return {root + "/cases/validation", root + "/cases/cells", root + "/cases/porous"};
}

ExitStatus run_case(const Command& c, const MpiSession& mpi) {
  // Across ranks every rank reads the case and builds the scene; a bad case is every rank's error.
  std::unique_ptr<CaseReader> read;
  std::unique_ptr<Experiment> made;
  const auto build = [&] {
    read = std::make_unique<CaseReader>(c.case_file, c.sets);
    made = make_experiment(*read);
  };
  on_every_rank_if(mpi.size() > 1, build);
  const auto& experiment = made;
  RunOptions opt;
  opt.rank = mpi.rank();
  opt.ranks = mpi.size();
  std::ostringstream quiet;  // the other ranks' log: rank 0 speaks for the run
  if (opt.rank != 0) {
    opt.log = &quiet;
    opt.progress = false;
  }
  opt.case_file = c.case_file;
  opt.out_dir = !c.out_dir.empty()   ? c.out_dir
                : !c.restart.empty() ? std::filesystem::path(c.restart).parent_path().string()
                                     : "runs/" + experiment->name();
  if (opt.out_dir.empty()) opt.out_dir = ".";
  opt.restart = c.restart;
  opt.handle_signals = true;
  const FolderUse use = !c.restart.empty() ? FolderUse::resume : c.overwrite ? FolderUse::overwrite : FolderUse::fresh;
  std::optional<OutputFolder> folder;  // rank 0 prepares it, the others wait for it
  on_every_rank_if(mpi.size() > 1, [&] {
    if (opt.rank == 0) folder.emplace(opt.out_dir, use, "case " + c.case_file);
  });
  const RunOutcome o = experiment->run(opt);
  return o.exit_status();
}

ExitStatus dispatch(const Command& c, const MpiSession& mpi) {
  if (mpi.size() > 1 && !*c.run)
    throw InputError(
        "only `hemosph run` runs across ranks (mpirun -np N); start check, validate and schema "
        "without mpirun");
  if (*c.schema) {
    if (c.schema_key.empty()) {
      std::cout << schema_markdown();
    } else if (const auto entry = schema_entry(c.schema_key)) {
      std::cout << *entry;
    } else {
      std::vector<std::string> near;
      for (const auto& k : case_schema())
        if (k.path.find(c.schema_key) != std::string::npos) near.push_back(k.path);
      throw InputError(fmt::format("schema: no key '{}'{}", c.schema_key,
                                   near.empty() ? std::string("; `hemosph schema` lists every key")
                                                : fmt::format("; keys containing it: {}", fmt::join(near, ", "))));
    }
    return ExitStatus::success;
  }
  if (*c.check) {  // warnings are printed, not failures
    const CaseReader reader(c.case_file, c.sets);
    make_experiment(reader)->check(std::cout, CheckOptions{c.ranks});
    return ExitStatus::success;
  }
  if (*c.validate) {
    const std::string out = c.out_dir.empty() ? "runs/validate" : c.out_dir;
    const OutputFolder folder(out, c.overwrite ? FolderUse::overwrite : FolderUse::fresh, "validate");
    const bool ok =
        validate_folder(c.folders.empty() ? default_validation_folders() : c.folders, c.full, out, std::cout);
    return ok ? ExitStatus::success : ExitStatus::validation_failed;
  }
  return run_case(c, mpi);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"hemosph: SPH blood flow at the scale of cells"};
  Command command;
  define_cli(cli, command);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : code(ExitStatus::bad_input);
  }
  if (command.threads > 0) omp_set_num_threads(command.threads);
  set_hdf5_error_printing(command.verbose);
  const MpiSession mpi;  // started only under mpirun
  try {
    return code(dispatch(command, mpi));
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (hemosph check CASE.yaml estimates the memory a case needs)"
              << (mpi.size() > 1 ? fmt::format(" on rank {}", mpi.rank()) : std::string()) << "\n";
    if (mpi.size() > 1) abort_every_rank(code(ExitStatus::internal));
    return code(ExitStatus::internal);
  } catch (const std::exception& e) {
    const ExitStatus status = exit_status_of(e);
    const bool alone = mpi.size() > 1 && !error_shared_by_every_rank();    // the others may wait for this one
    if (mpi.size() > 1 && !alone && mpi.rank() != 0) return code(status);  // rank 0 says it for all
    if (alone) std::cerr << "rank " << mpi.rank() << " of " << mpi.size() << ": ";
    std::cerr << "error: "
              << (status == ExitStatus::internal ? "internal error (please report it with the case file): " : "")
              << e.what() << "\n";
    if (alone) abort_every_rank(code(status));
    return code(status);
  }
}
